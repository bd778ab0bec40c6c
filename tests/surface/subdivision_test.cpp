// Subdivision surfaces: the cube to level 3 (386 vertices), limit points of a regular grid are
// the bicubic B-spline's, Loop, creases, tolerance.
#include <gtest/gtest.h>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/bicubic_patch.h"
#include "kernel/surface/subdivision.h"

namespace gestalt {
namespace {

PolygonMesh Cube() {
  PolygonMesh c;
  for (int i = 0; i < 8; ++i) c.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  c.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return c;
}

TEST(Subdivision, CubeLevel3Has386Vertices) {
  const PolygonMesh r = Refine(Cube(), 3);
  EXPECT_EQ(r.positions.size(), 386u);
  EXPECT_EQ(r.faces.size(), 6u * 64u);
  const Mesh m = r.Triangulated();
  EXPECT_TRUE(Validate(m).ValidSolid());
}

TEST(Subdivision, RegularGridLimitIsBicubicBSpline) {
  // Given an 8 x 8 grid of heights, when the limit of an interior vertex is evaluated, then it is
  // the uniform bicubic B-spline (the window around it) at its knot.
  const int n = 8;
  PolygonMesh g;
  auto h = [](int i, int j) { return 0.3 * std::sin(0.8 * i) + 0.2 * std::cos(1.1 * j) + 0.05 * i * j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.positions.emplace_back(i, j, h(i, j));
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const auto a = static_cast<std::uint32_t>(i * n + j);
      g.faces.push_back({a, a + static_cast<std::uint32_t>(n), a + static_cast<std::uint32_t>(n) + 1, a + 1});
    }
  const std::vector<LimitPoint> lim = LimitPoints(g, 0);
  for (int i = 2; i < n - 2; ++i)
    for (int j = 2; j < n - 2; ++j) {
      BicubicPatch p;
      p.basis = CubicBasis::kBSpline;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) p.g[a][b] = g.positions[static_cast<std::size_t>((i - 1 + b) * n + (j - 1 + a))];
      // The window's (s, t) = (0, 0) is the limit of vertex (i, j).
      EXPECT_LT((lim[static_cast<std::size_t>(i * n + j)].position - p.Evaluate(0, 0)).norm(), 1e-6);
      EXPECT_GT(std::abs(lim[static_cast<std::size_t>(i * n + j)].normal.dot(p.Derivatives(0, 0).normal)), 1.0 - 1e-6);
    }
}

TEST(Subdivision, LoopCreasesAndTolerance) {
  const Mesh ico = Sphere(1.0, Tolerance::Chordal(0.5)).mesh;
  const PolygonMesh cage = PolygonMesh::FromMesh(ico);
  const PolygonMesh loop = Refine(cage, 2, {.scheme = SubdivisionScheme::kLoop});
  EXPECT_EQ(loop.faces.size(), cage.faces.size() * 16);
  const Tessellated t = SubdivisionLimit(Cube(), Tolerance::Chordal(1e-3));
  EXPECT_LE(t.chordalError, 1e-3);
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  // A sharp crease keeps the edge's limit on the cage edge.
  SubdivisionOptions sharp;
  for (const auto& f : Cube().faces)
    for (std::size_t k = 0; k < 4; ++k) sharp.creases.push_back({f[k], f[(k + 1) % 4], 10.0});
  const std::vector<LimitPoint> lp = LimitPoints(Cube(), 2, sharp);
  // With all edges infinitely sharp the limit is the cube itself: corners stay.
  double maxDist = 0.0;
  for (const LimitPoint& p : lp) {
    const Vec3 q = p.position;
    const double d = std::min({q.x(), 1 - q.x(), q.y(), 1 - q.y(), q.z(), 1 - q.z()});
    maxDist = std::max(maxDist, std::abs(d));
  }
  EXPECT_LT(maxDist, 1e-6);
  EXPECT_THROW(Refine(Cube(), 1, {.scheme = SubdivisionScheme::kLoop}), InvalidInput);
  // A crease that is not an edge (0-7 is the cube's diagonal) is refused before OpenSubdiv sees
  // it: its factory would print "Warning: Edge 0 specified to be sharp does not exist" on stderr.
  testing::internal::CaptureStderr();
  EXPECT_THROW(Refine(Cube(), 1, {.creases = {{0, 7, 1.0}}}), InvalidInput);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace gestalt
