#include "kernel/mesh/measures.h"

#include <cmath>

#include "kernel/mesh/internal/topology.h"

namespace gestalt {

double Area(const Mesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    area += 0.5 * (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a).norm();
  }
  return area;
}

double SignedVolume(const Mesh& mesh) {
  // Tetrahedra to the bbox centre: far from the origin this keeps the digits that the
  // origin-based sum of large, cancelling terms would lose.
  const Vec3 c = mesh.Bounds().Center();
  double six = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.positions[t[0]] - c, b = mesh.positions[t[1]] - c, d = mesh.positions[t[2]] - c;
    six += a.dot(b.cross(d));
  }
  return six / 6.0;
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
