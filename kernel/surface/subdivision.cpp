#include "kernel/surface/subdivision.h"

#include <algorithm>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/surface/internal/subdivision_bound.h"
#include "kernel/surface/internal/subdivision_refined.h"

namespace gestalt {
namespace {

void CheckLevel(int level) {
  if (level < 0 || level > 10) throw InvalidInput("Subdivision: level must be in 0..10");
}

using internal::OsdPoint;
using internal::Refined;
namespace Far = OpenSubdiv::Far;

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

// The edges of `level` on an infinitely sharp crease (OpenSubdiv keeps an infinite sharpness
// through refinement, and such an edge stays sharp in the limit), as sorted EdgeKeys.
std::vector<std::uint64_t> SharpEdges(const Refined& r, int level) {
  const Far::TopologyLevel& t = r.refiner->GetLevel(level);
  std::vector<std::uint64_t> keys;
  for (int e = 0; e < t.GetNumEdges(); ++e) {
    if (t.GetEdgeSharpness(e) < OpenSubdiv::Sdc::Crease::SHARPNESS_INFINITE) continue;
    const Far::ConstIndexArray ev = t.GetEdgeVertices(e);
    keys.push_back(internal::EdgeKey(static_cast<std::uint32_t>(ev[0]), static_cast<std::uint32_t>(ev[1])));
  }
  std::sort(keys.begin(), keys.end());
  return keys;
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
  CheckLevel(level);
  const Refined r = internal::BuildRefined(cage, level, options);
  std::vector<Vec3> p;
  for (const OsdPoint& v : r.levels.back()) p.push_back(v.p);
  return LevelMesh(r, level, p);
}

std::vector<LimitPoint> LimitPoints(const PolygonMesh& cage, int level, const SubdivisionOptions& options) {
  CheckLevel(level);
  return internal::LimitOfLastLevel(internal::BuildRefined(cage, level, options));
}

LimitDeviation MeasureLimitMesh(const PolygonMesh& cage, const Mesh& mesh, int referenceLevel, const SubdivisionOptions& options) {
  if (referenceLevel < 1 || referenceLevel > 10) throw InvalidInput("MeasureLimitMesh: referenceLevel must be in 1..10");
  mesh.CheckIndices("MeasureLimitMesh");
  if (mesh.Empty()) throw InvalidInput("MeasureLimitMesh: the mesh has no triangles");
  const Refined r = internal::BuildRefined(cage, referenceLevel, options);
  const std::vector<LimitPoint> limit = internal::LimitOfLastLevel(r);
  std::vector<Vec3> exact(limit.size());
  for (std::size_t v = 0; v < limit.size(); ++v) exact[v] = limit[v].position;
  const Mesh reference = LevelMesh(r, referenceLevel, exact).Triangulated();
  LimitDeviation d;
  for (double x : PointDistances(exact, mesh)) d.surfaceToMesh = std::max(d.surfaceToMesh, x);
  // Points on the mesh: a barycentric grid of 4 steps per edge on every triangle.
  std::vector<Vec3> onMesh;
  for (const Triangle& t : mesh.triangles)
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; i + j <= 4; ++j) {
        const double a = i / 4.0, b = j / 4.0;
        onMesh.push_back((1 - a - b) * mesh.positions[t[0]] + a * mesh.positions[t[1]] + b * mesh.positions[t[2]]);
      }
  for (double x : PointDistances(onMesh, reference)) d.meshToSurface = std::max(d.meshToSurface, x);
  return d;
}

Tessellated SubdivisionLimit(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options) {
  CheckTolerance(tol, "SubdivisionLimit");
  constexpr int kMaxLevel = 9;
  for (int level = 1; level <= kMaxLevel; ++level) {
    const Refined r = internal::BuildRefined(cage, level, options);
    const std::vector<LimitPoint> limit = internal::LimitOfLastLevel(r);
    std::vector<Vec3> pos(limit.size()), nrm(limit.size());
    for (std::size_t v = 0; v < limit.size(); ++v) {
      pos[v] = limit[v].position;
      nrm[v] = limit[v].normal;
    }
    // Irregular pieces are subdivided until their hull figure is below tol/8; a level that
    // misses the tolerance stops at its first face above it (the last level is measured whole).
    const double bound = internal::SubdivisionLimitBound(r, level, pos, tol.chordal / 8.0,
                                                         level == kMaxLevel ? 1e300 : tol.chordal);
    if (bound > tol.chordal && level < kMaxLevel) continue;
    Tessellated out;
    out.mesh = LevelMesh(r, level, pos).Triangulated();
    out.mesh.normals = nrm;
    out.chordalError = bound;
    // The angle, measured over the mesh with the sharp crease edges left out (features: no
    // level brings their facets closer). It is pursued to the next level while the bound is
    // above eps::kAngleRefineFloor of the tolerance; closer than that, a normal that still turns
    // by more than tol.angle is at a singular point, where refinement would not meet it. The
    // bound at tol/8 cannot tell (irregular pieces stop near tol/8), so the floor is tested with
    // a bound at the floor's own scale, itself proven (reported when it decides).
    out.angleError = internal::MaxNormalAngle(out.mesh, SharpEdges(r, level));
    if (tol.angle <= 0 || out.angleError <= tol.angle || level == kMaxLevel) return out;
    const double floor = eps::kAngleRefineFloor * tol.chordal;
    const double nearBound = internal::SubdivisionLimitBound(r, level, pos, floor / 8.0, floor);
    if (nearBound > floor) continue;
    out.chordalError = std::min(bound, nearBound);
    return out;
  }
  throw GeometryError("SubdivisionLimit: unreachable");
}

}  // namespace gestalt
