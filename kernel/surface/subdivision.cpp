#include "kernel/surface/subdivision.h"

#include <algorithm>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/surface/internal/subdivision_adaptive.h"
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
  // Catmull–Clark's limit masks hold for vertices among quads only: a cage with other polygons
  // is refined once more and its vertices' children (listed first, in order) are taken.
  const bool quads = std::all_of(cage.faces.begin(), cage.faces.end(), [](const auto& f) { return f.size() == 4; });
  if (level > 0 || quads || options.scheme == SubdivisionScheme::kLoop) {
    return internal::LimitOfLastLevel(internal::BuildRefined(cage, level, options));
  }
  std::vector<LimitPoint> l = internal::LimitOfLastLevel(internal::BuildRefined(cage, 1, options));
  l.resize(cage.positions.size());
  return l;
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
  return internal::AdaptiveLimit(cage, tol, options);
}

}  // namespace gestalt
