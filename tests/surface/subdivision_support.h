// Helpers of the subdivision tests: the cages they share, the finest level present in a limit
// mesh (uniform or adaptive), and the two-way check of a tessellation's bound against the
// exact limit (MeasureLimitMesh a couple of levels finer than the mesh's finest cells).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/surface/subdivision.h"

namespace gestalt::test {

inline PolygonMesh Cube() {
  PolygonMesh c;
  for (int i = 0; i < 8; ++i) c.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  c.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return c;
}

// A pentagonal prism: its two pentagons give valence-5 vertices after one step.
inline PolygonMesh PentagonalPrism() {
  PolygonMesh c;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 5; ++k) c.positions.emplace_back(std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 1.2 * z);
  c.faces = {{4, 3, 2, 1, 0}, {5, 6, 7, 8, 9}};
  for (std::uint32_t k = 0; k < 5; ++k) c.faces.push_back({k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k});
  return c;
}

// An n x n grid of vertices (i, j, height(i, j)), its (n-1)^2 quads counter-clockwise seen
// from +z; split along the diagonal (i, j)-(i+1, j+1) into triangles when `triangles`.
template <class Height>
PolygonMesh Grid(int n, Height height, bool triangles = false) {
  PolygonMesh c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) c.positions.emplace_back(i, j, height(i, j));
  const auto m = static_cast<std::uint32_t>(n);
  for (std::uint32_t i = 0; i + 1 < m; ++i)
    for (std::uint32_t j = 0; j + 1 < m; ++j) {
      const std::uint32_t a = m * i + j, b = m * (i + 1) + j, c2 = m * (i + 1) + j + 1, d = m * i + j + 1;
      if (triangles) {
        c.faces.push_back({a, b, c2});
        c.faces.push_back({a, c2, d});
      } else {
        c.faces.push_back({a, b, c2, d});
      }
    }
  return c;
}

// A 4 x 4 grid of heights: an open sheet with boundary (valence-2 corners, valence-3 sides).
inline PolygonMesh Sheet(bool triangles = false) {
  return Grid(4, [](int i, int j) { return 0.4 * std::sin(1.3 * i) * std::cos(0.9 * j); }, triangles);
}

inline PolygonMesh Octahedron() {
  PolygonMesh c;
  c.positions = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  c.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return c;
}

inline PolygonMesh Tetrahedron() {
  PolygonMesh c;
  c.positions = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  c.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  return c;
}

// The finest refinement level present in a limit mesh whose vertices are limit points of the
// cage's levels (the corners of SubdivisionLimit's cells, uniform or adaptive): over the
// vertices triangles use, the largest of the first level among whose limit points the vertex
// is (within 1e-9 of the mesh's size; levels nest, so a vertex of level k is one of every
// finer level). Vertices of no level up to maxLevel are left out (a point added inside a cell,
// were there one), but at least half of them must be found, or the helper does not apply.
inline int FinestLevel(const PolygonMesh& cage, const Mesh& mesh, const SubdivisionOptions& options = {}, int maxLevel = 8) {
  std::vector<char> used(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) used[v] = 1;
  std::vector<std::uint32_t> pending;
  for (std::uint32_t v = 0; v < used.size(); ++v)
    if (used[v]) pending.push_back(v);
  const std::size_t total = pending.size();
  const double eps = 1e-9 * std::max(1.0, mesh.Bounds().Diagonal());
  int finest = 0;
  for (int level = 0; level <= maxLevel && !pending.empty(); ++level) {
    std::vector<Vec3> points;
    for (const LimitPoint& p : LimitPoints(cage, level, options)) points.push_back(p.position);
    std::sort(points.begin(), points.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
    std::vector<std::uint32_t> still;
    for (std::uint32_t v : pending) {
      const Vec3& q = mesh.positions[v];
      auto it = std::lower_bound(points.begin(), points.end(), q.x() - eps, [](const Vec3& a, double x) { return a.x() < x; });
      bool found = false;
      for (; it != points.end() && it->x() <= q.x() + eps && !found; ++it) found = (*it - q).norm() <= eps;
      if (found) {
        finest = level;
      } else {
        still.push_back(v);
      }
    }
    pending = std::move(still);
  }
  EXPECT_LE(2 * pending.size(), total) << "most vertices are no limit point of a level up to " << maxLevel;
  return finest;
}

struct MeasuredLimit {
  Tessellated t;
  LimitDeviation d;
  int finest = 0;     // FinestLevel of t.mesh
  int reference = 0;  // MeasureLimitMesh's referenceLevel
};

// Given a cage, when its limit is tessellated to `tol`, then the exact limit (MeasureLimitMesh
// two levels finer than the mesh's finest cells, at most maxReference) is within the reported
// bound both ways, and the bound within the tolerance.
inline MeasuredLimit ExpectBoundHoldsBothWays(const char* name, const PolygonMesh& cage, const SubdivisionOptions& options,
                                              double tol, int maxReference = 8) {
  MeasuredLimit m;
  m.t = SubdivisionLimit(cage, Tolerance::Chordal(tol), options);
  m.finest = FinestLevel(cage, m.t.mesh, options);
  m.reference = std::min(m.finest + 2, maxReference);
  EXPECT_GT(m.reference, m.finest) << name << ": the reference would not be finer than the mesh";
  m.d = MeasureLimitMesh(cage, m.t.mesh, m.reference, options);
  std::printf("%-22s tol %.0e finest %d (reference %d) triangles %7zu bound %.3e mesh->surf %.3e surf->mesh %.3e\n", name,
              tol, m.finest, m.reference, m.t.mesh.TriangleCount(), m.t.chordalError, m.d.meshToSurface, m.d.surfaceToMesh);
  std::fflush(stdout);
  EXPECT_LE(m.t.chordalError, tol) << name;
  EXPECT_LE(m.d.meshToSurface, m.t.chordalError) << name;
  EXPECT_LE(m.d.surfaceToMesh, m.t.chordalError) << name;
  return m;
}

}  // namespace gestalt::test
