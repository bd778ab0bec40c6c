#include "io/internal/csg_polyhedron.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "io/internal/polygons.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

// The angle at b of the triangle a, b, c (in space).
double Angle(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = a - b, v = c - b;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// The diagonal OpenSCAD 2021.01 splits a convex quad along (which matters where it is not
// planar): the one from its first listed corner, unless the two angles opposite that diagonal
// sum to more than pi + 0.01, i.e. Delaunay with a tolerance, as its tessellation's
// refinement flips edges. Measured against openscad's output on OpenSCAD's twisted polyhedron
// test (issue1061: 24 non-planar quads, all alike; the tolerance decides one of them). 0: the
// diagonal 0-2 of `face` (counter-clockwise, OpenSCAD's reversed), 1: 1-3, -1: not convex
// (its one inner diagonal is taken then).
int QuadDiagonal(const std::vector<Vec3>& p, const std::vector<std::uint32_t>& face, const Vec3& normal) {
  for (int k = 0; k < 4; ++k) {
    const Vec3 &a = p[face[std::size_t(k)]], &b = p[face[std::size_t((k + 1) % 4)]], &c = p[face[std::size_t((k + 2) % 4)]];
    if (!((b - a).cross(c - b).dot(normal) > 0.0)) return -1;
  }
  // OpenSCAD's corners 0, 1, 2, 3 are ours 3, 2, 1, 0: its diagonal 0-2 is our 1-3.
  const Vec3 &o0 = p[face[3]], &o1 = p[face[2]], &o2 = p[face[1]], &o3 = p[face[0]];
  return Angle(o0, o1, o2) + Angle(o2, o3, o0) > std::numbers::pi + 0.01 ? 0 : 1;
}

// A counter-clockwise polygon (about `normal`) as triangles: in its plane with the
// constrained triangulation, or as a fan where that fails (a face far from planar whose
// projection crosses itself).
void Triangulate(const std::vector<Vec3>& p, const std::vector<std::uint32_t>& face, const Vec3& normal,
                 std::vector<Triangle>& out) {
  if (face.size() == 3) {
    out.push_back({face[0], face[1], face[2]});
    return;
  }
  const int diagonal = face.size() == 4 ? QuadDiagonal(p, face, normal) : -1;
  if (diagonal >= 0) {
    const std::uint32_t a = face[std::size_t(diagonal)], b = face[std::size_t(diagonal + 1)], c = face[std::size_t(diagonal + 2)],
                        d = face[std::size_t((diagonal + 3) % 4)];
    out.push_back({a, b, c});
    out.push_back({a, c, d});
    return;
  }
  std::optional<std::vector<Triangle>> tris = TriangulatePolygon(p, face.data(), face.size(), normal, /*fanWhenConvex=*/false);
  if (!tris) {
    tris.emplace();
    for (std::uint32_t i = 1; i + 1 < face.size(); ++i) tris->push_back({0, i, i + 1});
  }
  for (const auto& t : *tris) out.push_back({face[t[0]], face[t[1]], face[t[2]]});
}

using Edge = std::pair<std::uint32_t, std::uint32_t>;

struct Topology {
  std::map<Edge, std::vector<std::size_t>> edgeTriangles;  // undirected edge -> triangles
  bool manifold = true;                                    // every edge in exactly two triangles
};

Topology Build(const std::vector<Triangle>& tris) {
  Topology t;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = tris[i][k], b = tris[i][(k + 1) % 3];
      t.edgeTriangles[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  }
  for (const auto& [e, list] : t.edgeTriangles) t.manifold &= list.size() == 2;
  return t;
}

bool HasDirectedEdge(const Triangle& t, std::uint32_t a, std::uint32_t b) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == a && t[(k + 1) % 3] == b) return true;
  return false;
}

// Orients each connected component consistently (breadth first from its first triangle);
// false when a component cannot be oriented (a Moebius-like surface).
bool OrientComponents(std::vector<Triangle>& tris, const Topology& topo, std::vector<int>& component) {
  component.assign(tris.size(), -1);
  int next = 0;
  for (std::size_t seed = 0; seed < tris.size(); ++seed) {
    if (component[seed] >= 0) continue;
    std::vector<std::size_t> queue{seed};
    component[seed] = next;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Triangle t = tris[queue[q]];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        for (std::size_t other : topo.edgeTriangles.at({std::min(a, b), std::max(a, b)})) {
          if (other == queue[q]) continue;
          const bool same = HasDirectedEdge(tris[other], a, b);  // consistent neighbours run b -> a
          if (component[other] < 0) {
            if (same) std::reverse(tris[other].begin(), tris[other].end());
            component[other] = next;
            queue.push_back(other);
          } else if (same) {
            return false;
          }
        }
      }
    }
    ++next;
  }
  return true;
}

}  // namespace

PolyhedronMesh BuildPolyhedron(const std::vector<Vec3>& points, const std::vector<std::vector<std::uint32_t>>& faces) {
  PolyhedronMesh out;
  // Corners at one position are one vertex (OpenSCAD indexes its polygon soup by position).
  std::map<std::array<double, 3>, std::uint32_t> byPosition;
  std::vector<std::uint32_t> vertexOf(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::array<double, 3> key{points[i].x() + 0.0, points[i].y() + 0.0, points[i].z() + 0.0};
    auto [it, added] = byPosition.emplace(key, std::uint32_t(out.mesh.positions.size()));
    if (added) out.mesh.positions.push_back(points[i]);
    vertexOf[i] = it->second;
  }
  std::size_t dropped = 0;
  for (const auto& given : faces) {
    std::vector<std::uint32_t> face;
    for (auto it = given.rbegin(); it != given.rend(); ++it) {  // reversed: counter-clockwise outside
      const std::uint32_t v = vertexOf[*it];
      if (face.empty() || face.back() != v) face.push_back(v);
    }
    while (face.size() > 1 && face.front() == face.back()) face.pop_back();
    const Vec3 normal = face.size() >= 3 ? NewellNormal(out.mesh.positions, face.data(), face.size()) : Vec3::Zero();
    if (face.size() < 3 || !(normal.norm() > 0.0)) {
      ++dropped;
      continue;
    }
    Triangulate(out.mesh.positions, face, normal, out.mesh.triangles);
  }
  if (dropped > 0) out.notes.push_back(std::to_string(dropped) + " face(s) without area dropped");
  std::vector<Triangle>& tris = out.mesh.triangles;
  const Topology topo = Build(tris);
  if (tris.empty() || !topo.manifold) {
    out.csgProblem = "the mesh is not closed (edges not shared by exactly two faces)";
    return out;
  }
  const std::vector<Triangle> given = tris;
  std::vector<int> component;
  if (!OrientComponents(tris, topo, component)) {
    out.csgProblem = "the faces cannot be oriented consistently";
    return out;
  }
  if (tris != given) {
    out.csgProblem = "the faces are not oriented consistently (OpenSCAD: the given mesh is not closed)";
    out.notes.push_back("faces re-oriented consistently");
  }
  // Each component outward: its signed volume positive.
  const int components = component.empty() ? 0 : *std::max_element(component.begin(), component.end()) + 1;
  std::vector<double> volume(std::size_t(components), 0.0);
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const Vec3 &a = out.mesh.positions[tris[i][0]], &b = out.mesh.positions[tris[i][1]], &c = out.mesh.positions[tris[i][2]];
    volume[std::size_t(component[i])] += a.dot(b.cross(c)) / 6.0;
  }
  bool flipped = false;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    if (volume[std::size_t(component[i])] < 0.0) {
      std::swap(tris[i][1], tris[i][2]);
      flipped = true;
    }
  }
  if (flipped) out.notes.push_back("faces oriented inward turned outward");
  out.closed = true;
  return out;
}

}  // namespace gestalt::internal
