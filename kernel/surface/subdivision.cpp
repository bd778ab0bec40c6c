// The one translation unit that includes OpenSubdiv.
#include "kernel/surface/subdivision.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <map>
#include <memory>
#include <set>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

using namespace OpenSubdiv;

struct V {
  Vec3 p = Vec3::Zero();
  void Clear(void* = nullptr) { p.setZero(); }
  void AddWithWeight(const V& s, float w) { p += static_cast<double>(w) * s.p; }
  void AddWithWeight(const V& s, double w) { p += w * s.p; }
};

struct Refined {
  std::unique_ptr<Far::TopologyRefiner> refiner;
  std::vector<std::vector<V>> levels;  // vertex data per level
};

Refined Build(const PolygonMesh& cage, int level, const SubdivisionOptions& o) {
  if (level < 0 || level > 10) throw InvalidInput("Subdivision: level must be in 0..10");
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
    V* dst = r.levels[static_cast<std::size_t>(l)].data();
    const V* src = r.levels[static_cast<std::size_t>(l - 1)].data();
    pr.Interpolate(l, src, dst);
  }
  return r;
}

PolygonMesh LevelMesh(const Refined& r, int level, const std::vector<Vec3>& positions) {
  PolygonMesh m;
  m.positions = positions;
  const Far::TopologyLevel& t = r.refiner->GetLevel(level);
  for (int f = 0; f < t.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = t.GetFaceVertices(f);
    std::vector<std::uint32_t> face;
    for (int k = 0; k < fv.size(); ++k) face.push_back(static_cast<std::uint32_t>(fv[k]));
    m.faces.push_back(std::move(face));
  }
  return m;
}

std::vector<LimitPoint> Limit(const Refined& r, int level) {
  const auto& last = r.levels[static_cast<std::size_t>(level)];
  std::vector<V> pos(last.size()), t1(last.size()), t2(last.size());
  Far::PrimvarRefinerReal<double> pr(*r.refiner);
  const V* src = last.data();
  V* dp = pos.data();
  V* d1 = t1.data();
  V* d2 = t2.data();
  pr.Limit(src, dp, d1, d2);
  std::vector<LimitPoint> out(last.size());
  for (std::size_t i = 0; i < last.size(); ++i) {
    Vec3 n = t1[i].p.cross(t2[i].p);
    out[i].position = pos[i].p;
    out[i].normal = n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::UnitZ();
  }
  return out;
}

}  // namespace

PolygonMesh PolygonMesh::FromMesh(const Mesh& mesh) {
  mesh.CheckIndices("PolygonMesh::FromMesh");
  PolygonMesh p;
  p.positions = mesh.positions;
  for (const Triangle& t : mesh.triangles) p.faces.push_back({t[0], t[1], t[2]});
  return p;
}

Mesh PolygonMesh::Triangulated() const {
  Mesh m;
  m.positions = positions;
  for (const auto& f : faces) {
    if (f.size() == 4 && (positions[f[0]] - positions[f[2]]).squaredNorm() > (positions[f[1]] - positions[f[3]]).squaredNorm()) {
      m.triangles.push_back({f[0], f[1], f[3]});
      m.triangles.push_back({f[1], f[2], f[3]});
      continue;
    }
    for (std::size_t k = 1; k + 1 < f.size(); ++k) m.triangles.push_back({f[0], f[k], f[k + 1]});
  }
  return m;
}

PolygonMesh Refine(const PolygonMesh& cage, int level, const SubdivisionOptions& options) {
  const Refined r = Build(cage, level, options);
  std::vector<Vec3> p;
  for (const V& v : r.levels.back()) p.push_back(v.p);
  return LevelMesh(r, level, p);
}

std::vector<LimitPoint> LimitPoints(const PolygonMesh& cage, int level, const SubdivisionOptions& options) {
  return Limit(Build(cage, level, options), level);
}

Tessellated SubdivisionLimit(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options) {
  CheckTolerance(tol, "SubdivisionLimit");
  for (int level = 1; level <= 9; ++level) {
    const Refined r = Build(cage, level + 1, options);
    const std::vector<LimitPoint> fine = Limit(r, level + 1);
    const Far::TopologyLevel& t = r.refiner->GetLevel(level);
    std::vector<Vec3> pos(static_cast<std::size_t>(t.GetNumVertices()));
    std::vector<Vec3> nrm(pos.size());
    for (int v = 0; v < t.GetNumVertices(); ++v) {
      const LimitPoint& lp = fine[static_cast<std::size_t>(t.GetVertexChildVertex(v))];
      pos[static_cast<std::size_t>(v)] = lp.position;
      nrm[static_cast<std::size_t>(v)] = lp.normal;
    }
    double err = 0.0;
    for (int e = 0; e < t.GetNumEdges(); ++e) {
      const Far::ConstIndexArray ev = t.GetEdgeVertices(e);
      const Vec3 mid = 0.5 * (pos[static_cast<std::size_t>(ev[0])] + pos[static_cast<std::size_t>(ev[1])]);
      err = std::max(err, (fine[static_cast<std::size_t>(t.GetEdgeChildVertex(e))].position - mid).norm());
    }
    if (options.scheme == SubdivisionScheme::kCatmullClark) {
      for (int f = 0; f < t.GetNumFaces(); ++f) {
        const Far::ConstIndexArray fv = t.GetFaceVertices(f);
        Vec3 c = Vec3::Zero();
        for (int k = 0; k < fv.size(); ++k) c += pos[static_cast<std::size_t>(fv[k])];
        c /= fv.size();
        err = std::max(err, (fine[static_cast<std::size_t>(t.GetFaceChildVertex(f))].position - c).norm());
      }
    }
    if (err <= tol.chordal || level == 9) {
      Tessellated out;
      out.mesh = LevelMesh(r, level, pos).Triangulated();
      out.mesh.normals = nrm;
      out.chordalError = err;
      return out;
    }
  }
  throw GeometryError("SubdivisionLimit: unreachable");
}

}  // namespace gestalt
