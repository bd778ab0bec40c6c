#include "kernel/surface/internal/subdivision_refined.h"

#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <set>
#include <string>

#include "kernel/core/error.h"

namespace gestalt::internal {

using namespace OpenSubdiv;

Refined BuildRefined(const PolygonMesh& cage, int level, const SubdivisionOptions& o) {
  if (level < 0 || level > 20) throw InvalidInput("Subdivision: level must be in 0..20");
  if (cage.faces.empty()) throw InvalidInput("Subdivision: the cage has no faces");
  std::vector<int> counts;
  std::vector<Far::Index> idx;
  for (std::size_t f = 0; f < cage.faces.size(); ++f) {
    const auto& face = cage.faces[f];
    if (face.size() < 3) throw InvalidInput("Subdivision: face " + std::to_string(f) + " has fewer than 3 vertices");
    if (o.scheme == SubdivisionScheme::kLoop && face.size() != 3) {
      throw InvalidInput("Subdivision: Loop needs triangles; face " + std::to_string(f) + " has " + std::to_string(face.size()));
    }
    for (std::uint32_t v : face) {
      if (v >= cage.positions.size()) throw InvalidInput("Subdivision: face " + std::to_string(f) + " has an index out of range");
      idx.push_back(static_cast<Far::Index>(v));
    }
    counts.push_back(static_cast<int>(face.size()));
  }
  for (const Vec3& p : cage.positions) {
    if (!p.allFinite()) throw InvalidInput("Subdivision: a cage position is not finite");
  }
  // Creases must be edges of the cage: checked here, before OpenSubdiv, whose factory would
  // only print a warning to stderr for a crease that is not an edge and go on without it.
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& face : cage.faces) {
    for (std::size_t k = 0; k < face.size(); ++k) edges.insert(std::minmax(face[k], face[(k + 1) % face.size()]));
  }
  for (const Crease& c : o.creases) {
    if (!edges.count(std::minmax(c.a, c.b))) {
      throw InvalidInput("Subdivision: crease " + std::to_string(c.a) + "-" + std::to_string(c.b) + " is not an edge of the cage");
    }
  }
  std::vector<Far::Index> creasePairs;
  std::vector<float> creaseWeights;
  for (const Crease& c : o.creases) {
    creasePairs.push_back(static_cast<Far::Index>(c.a));
    creasePairs.push_back(static_cast<Far::Index>(c.b));
    creaseWeights.push_back(static_cast<float>(c.sharpness));
  }
  Far::TopologyDescriptor desc;
  desc.numVertices = static_cast<int>(cage.positions.size());
  desc.numFaces = static_cast<int>(counts.size());
  desc.numVertsPerFace = counts.data();
  desc.vertIndicesPerFace = idx.data();
  desc.numCreases = static_cast<int>(o.creases.size());
  desc.creaseVertexIndexPairs = creasePairs.empty() ? nullptr : creasePairs.data();
  desc.creaseWeights = creaseWeights.empty() ? nullptr : creaseWeights.data();
  Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  const Sdc::SchemeType type = o.scheme == SubdivisionScheme::kLoop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  Refined r;
  r.scheme = o.scheme;
  r.refiner.reset(Factory::Create(desc, Factory::Options(type, sdc)));
  if (!r.refiner) throw InvalidInput("Subdivision: OpenSubdiv refused the cage (non-manifold or inconsistent topology)");
  Far::TopologyRefiner::UniformOptions uo(level);
  uo.fullTopologyInLastLevel = true;  // needed for limit evaluation
  r.refiner->RefineUniform(uo);
  r.levels.resize(static_cast<std::size_t>(level) + 1);
  for (const Vec3& p : cage.positions) r.levels[0].push_back({p});
  Far::PrimvarRefinerReal<double> pr(*r.refiner);
  for (int l = 1; l <= level; ++l) {
    r.levels[static_cast<std::size_t>(l)].resize(static_cast<std::size_t>(r.refiner->GetLevel(l).GetNumVertices()));
    const OsdPoint* src = r.levels[static_cast<std::size_t>(l - 1)].data();
    OsdPoint* dst = r.levels[static_cast<std::size_t>(l)].data();
    pr.Interpolate(l, src, dst);
  }
  return r;
}

std::vector<LimitPoint> LimitOfLastLevel(const Refined& r) {
  const auto& last = r.levels.back();
  std::vector<OsdPoint> pos(last.size()), t1(last.size()), t2(last.size());
  Far::PrimvarRefinerReal<double> pr(*r.refiner);
  const OsdPoint* src = last.data();
  OsdPoint *dp = pos.data(), *d1 = t1.data(), *d2 = t2.data();
  pr.Limit(src, dp, d1, d2);
  std::vector<LimitPoint> out(last.size());
  for (std::size_t i = 0; i < last.size(); ++i) {
    const Vec3 n = t1[i].p.cross(t2[i].p);
    out[i].position = pos[i].p;
    out[i].normal = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::UnitZ();
  }
  return out;
}

void ChildVertexParameters(const Far::TopologyRefiner& refiner, int level, int f, const std::vector<Vec2>& cornerParams,
                           std::vector<std::pair<int, Vec2>>* out) {
  const Far::TopologyLevel& t = refiner.GetLevel(level);
  const Far::ConstIndexArray fv = t.GetFaceVertices(f);
  const Far::ConstIndexArray fe = t.GetFaceEdges(f);
  Vec2 centre = Vec2::Zero();
  for (int k = 0; k < fv.size(); ++k) {
    out->emplace_back(t.GetVertexChildVertex(fv[k]), cornerParams[static_cast<std::size_t>(k)]);
    centre += cornerParams[static_cast<std::size_t>(k)] / fv.size();
  }
  for (int k = 0; k < fe.size(); ++k) {
    // The edge's ends located among the face's corners (not assumed to be corners k, k+1).
    const Far::ConstIndexArray ev = t.GetEdgeVertices(fe[k]);
    Vec2 mid = Vec2::Zero();
    for (int c = 0; c < fv.size(); ++c) {
      if (fv[c] == ev[0] || fv[c] == ev[1]) mid += 0.5 * cornerParams[static_cast<std::size_t>(c)];
    }
    out->emplace_back(t.GetEdgeChildVertex(fe[k]), mid);
  }
  if (fv.size() != 3 || refiner.GetSchemeType() != Sdc::SCHEME_LOOP) out->emplace_back(t.GetFaceChildVertex(f), centre);
}

}  // namespace gestalt::internal
