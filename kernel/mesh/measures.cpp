#include "kernel/mesh/measures.h"

#include <algorithm>
#include <cmath>

#include "kernel/mesh/internal/scaled_measures.h"
#include "kernel/mesh/internal/topology.h"

namespace gestalt {

namespace internal {

ScaledMeasures MeasureScaled(const Mesh& mesh) {
  ScaledMeasures m;
  if (mesh.triangles.empty()) return m;
  const BBox box = mesh.Bounds();
  const Vec3 sum = box.min + box.max;  // the centre, also where min + max overflows
  const Vec3 c = sum.allFinite() ? Vec3(0.5 * sum) : Vec3(box.min / 2 + box.max / 2);
  // The largest |p - c| per axis is half the box's side, computed without overflow at 1e308.
  const double extent = std::max({box.max.x() / 2 - box.min.x() / 2, box.max.y() / 2 - box.min.y() / 2, box.max.z() / 2 - box.min.z() / 2});
  if (extent > 0.0) std::frexp(extent, &m.exponent);  // extent < 2^e
  const double scale = std::ldexp(1.0, -m.exponent);
  auto scaled = [&](std::uint32_t v) { return Vec3((mesh.positions[v] - c) * scale); };
  double six = 0.0, twice = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = scaled(t[0]), b = scaled(t[1]), d = scaled(t[2]);
    six += a.dot(b.cross(d));
    twice += (b - a).cross(d - a).norm();
  }
  m.volume = six / 6.0;
  m.area = twice / 2.0;
  return m;
}

}  // namespace internal

double Area(const Mesh& mesh) {
  const internal::ScaledMeasures m = internal::MeasureScaled(mesh);
  return std::ldexp(m.area, 2 * m.exponent);
}

double SignedVolume(const Mesh& mesh) {
  // Tetrahedra to the bbox centre: far from the origin this keeps the digits that the
  // origin-based sum of large, cancelling terms would lose; scaled to unit size, so the sum
  // neither underflows (a 1e-150 cube) nor overflows (1e300).
  const internal::ScaledMeasures m = internal::MeasureScaled(mesh);
  return std::ldexp(m.volume, 3 * m.exponent);
}

Vec3 Centroid(const Mesh& mesh) {
  const Vec3 c = mesh.Bounds().Center();
  double six = 0.0, area = 0.0;
  Vec3 volumeMoment = Vec3::Zero(), areaMoment = Vec3::Zero();
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]] - c, b = mesh.positions[t[1]] - c, d = mesh.positions[t[2]] - c;
    const double v = a.dot(b.cross(d));
    six += v;
    volumeMoment += v * (a + b + d) / 4.0;  // centroid of the tetrahedron (0, a, b, d)
    const double ta = 0.5 * (b - a).cross(d - a).norm();
    area += ta;
    areaMoment += ta * (a + b + d) / 3.0;
  }
  const double scale = mesh.Bounds().Diagonal();
  if (std::abs(six) > 1e-12 * scale * scale * scale) return c + volumeMoment / six;
  if (area > 0.0) return c + areaMoment / area;
  return c;
}

Topology ComputeTopology(const Mesh& mesh) {
  Topology topo;
  const internal::EdgeTable edges = internal::BuildEdgeTable(mesh);
  std::vector<char> used(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) used[v] = 1;
  for (char u : used) topo.vertices += u;
  topo.edges = edges.EdgeCount();
  topo.faces = mesh.triangles.size();
  topo.components = internal::TriangleComponents(mesh).count;
  topo.euler = static_cast<long>(topo.vertices) - static_cast<long>(topo.edges) + static_cast<long>(topo.faces);

  // The genus is defined for a closed, orientable 2-manifold: every edge used twice, in
  // opposite directions, and every vertex a single fan.
  bool closedManifold = topo.faces > 0;
  for (std::size_t e = 0; e < edges.EdgeCount() && closedManifold; ++e) {
    closedManifold = edges.Uses(e) == 2 &&
                     edges.uses[edges.start[e]].forward != edges.uses[edges.start[e] + 1].forward;
  }
  for (const Triangle& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) closedManifold = false;
  }
  if (closedManifold && internal::NonManifoldVertices(mesh).empty()) {
    topo.genus = (2 * static_cast<long>(topo.components) - topo.euler) / 2;
  }
  return topo;
}

}  // namespace gestalt
