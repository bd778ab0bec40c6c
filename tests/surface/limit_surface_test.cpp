// LimitSurface: the exact limit surface at any parameter of OpenSubdiv's ptex faces.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernel/core/error.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/surface/subdivision.h"
#include "tests/surface/subdivision_support.h"

namespace gestalt {
namespace {

double B(int k, double t) {  // the uniform cubic B-spline basis
  switch (k) {
    case 0: return (1 - t) * (1 - t) * (1 - t) / 6;
    case 1: return (3 * t * t * t - 6 * t * t + 4) / 6;
    case 2: return (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6;
    default: return t * t * t / 6;
  }
}

TEST(LimitSurface, RegularGridIsTheBicubicBSplineAtAnyParameter) {
  // Given an 8 x 8 grid of heights (interior faces regular), when the limit is evaluated at
  // random (u, v) of an interior face, then it is the uniform bicubic B-spline of the face's
  // 4 x 4 points (u along the face's first edge), to rounding.
  const int n = 8;
  const PolygonMesh g = test::Grid(n, [](int i, int j) { return 0.3 * std::sin(0.8 * i) + 0.2 * std::cos(1.1 * j) + 0.05 * i * j; });
  const LimitSurface s(g);
  ASSERT_EQ(s.FaceCount(), (n - 1) * (n - 1));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = 0.0;
  for (int i = 1; i + 2 < n; ++i)
    for (int j = 1; j + 2 < n; ++j)
      for (int k = 0; k < 20; ++k) {
        const double u = U(rng), v = U(rng);
        Vec3 ref = Vec3::Zero();
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b) ref += B(a, u) * B(b, v) * g.positions[static_cast<std::size_t>((i - 1 + a) * n + (j - 1 + b))];
        worst = std::max(worst, (s.Evaluate(i * (n - 1) + j, u, v).position - ref).norm());
      }
  EXPECT_LT(worst, 1e-14);
}

TEST(LimitSurface, CornersAreTheLimitMasksAndSharedEdgesAgree) {
  // Given the cube (valence-3 corners) and the pentagonal prism (pentagons: five ptex faces
  // each), when evaluated at face corners and along shared edges from both sides, then the
  // corners are OpenSubdiv's limit points of the cage vertices and both sides agree to rounding.
  for (const PolygonMesh& cage : {test::Cube(), test::PentagonalPrism()}) {
    const LimitSurface s(cage);
    // The cage vertices' limits from level 1 (OpenSubdiv's limit masks assume quads around a
    // vertex; the prism's vertices touch pentagons): level 1 lists the vertices' children first,
    // in the cage's order.
    const std::vector<LimitPoint> level1 = LimitPoints(cage, 1);
    const std::vector<LimitPoint> lim(level1.begin(), level1.begin() + static_cast<std::ptrdiff_t>(cage.positions.size()));
    const std::vector<LimitPoint> level0 = LimitPoints(cage, 0);  // the same (it refines once itself)
    for (std::size_t v = 0; v < lim.size(); ++v) EXPECT_LT((level0[v].position - lim[v].position).norm(), 1e-14);
    int face = 0;
    std::vector<std::array<Vec3, 2>> edges;  // points at t = 0.3 along every ptex face's first side, from both ends
    for (const auto& f : cage.faces) {
      const int sub = f.size() == 4 ? 1 : static_cast<int>(f.size());
      for (int k = 0; k < sub; ++k, ++face) {
        const std::uint32_t corner = f.size() == 4 ? f[0] : f[static_cast<std::size_t>(k)];
        EXPECT_LT((s.Evaluate(face, 0, 0).position - lim[corner].position).norm(), 1e-14) << face;
        EXPECT_GT(s.Evaluate(face, 0, 0).normal.dot(lim[corner].normal), 1 - 1e-12);
      }
    }
    EXPECT_EQ(face, s.FaceCount());
    // Cube: face 0 = {0, 2, 3, 1}, face 2 = {0, 1, 5, 4} share edge 0-1: face 0's side 3 (u = 0,
    // from vertex 1 to 0) and face 2's side 0 (v = 0, from 0 to 1).
    if (cage.faces.size() == 6) {
      for (double t : {0.1, 0.37, 0.5, 0.9}) {
        EXPECT_LT((s.Evaluate(0, 0, 1 - t).position - s.Evaluate(2, 1 - t, 0).position).norm(), 1e-14);
      }
    }
  }
}

TEST(LimitSurface, ApproachesAnExtraordinaryVertexContinuously) {
  // Given the cube, when (u, v) approaches a valence-3 corner, then the limit tends to the
  // corner's limit point: the distance falls with the parameter distance (no jump, no NaN).
  const LimitSurface s(test::Cube());
  const Vec3 corner = s.Evaluate(0, 0, 0).position;
  double last = 1e300;
  for (double t = 0.25; t > 1e-12; t /= 7) {
    const LimitPoint p = s.Evaluate(0, t, 0.6 * t);
    ASSERT_TRUE(p.position.allFinite() && p.normal.allFinite());
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    const double d = (p.position - corner).norm();
    if (d > 1e-14) EXPECT_LT(d, last);  // until it reaches rounding
    last = d;
  }
  EXPECT_LT(last, 1e-9);
}

TEST(LimitSurface, LiesOnTheTessellationWithinItsBound) {
  // Given cages with extraordinary vertices, creases and Loop triangles, when the limit is
  // tessellated to 3e-3 and evaluated at random parameters, then every evaluated point is
  // within the tessellation's proven bound of its mesh (two independent pieces agree).
  SubdivisionOptions creased;
  creased.creases = {{4, 5, 10.0}, {5, 7, 10.0}, {7, 6, 10.0}, {6, 4, 10.0}, {0, 1, 1.5}};
  const SubdivisionOptions loop{.scheme = SubdivisionScheme::kLoop};
  const std::vector<std::pair<PolygonMesh, SubdivisionOptions>> cases = {
      {test::Cube(), {}}, {test::PentagonalPrism(), {}}, {test::Cube(), creased}, {test::Octahedron(), loop}, {test::Sheet(true), loop}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (const auto& [cage, o] : cases) {
    const Tessellated t = SubdivisionLimit(cage, Tolerance::Chordal(3e-3), o);
    const LimitSurface s(cage, o);
    std::vector<Vec3> pts;
    for (int f = 0; f < s.FaceCount(); ++f)
      for (int k = 0; k < 50; ++k) {
        double u = U(rng), v = U(rng);
        if (o.scheme == SubdivisionScheme::kLoop && u + v > 1) u = 1 - u, v = 1 - v;
        pts.push_back(s.Evaluate(f, u, v).position);
      }
    double worst = 0.0;
    for (double d : PointDistances(pts, t.mesh)) worst = std::max(worst, d);
    EXPECT_LE(worst, t.chordalError);
    EXPECT_GT(worst, 0.05 * t.chordalError);  // the points are not all mesh vertices
  }
}

TEST(LimitSurface, LoopReproducesAPlane) {
  // Given a planar triangle lattice (all points on z = 0.2 x - 0.1 y + 1), the interior
  // triangles are regular and the box spline reproduces linear functions: every limit point
  // of an interior face lies on the plane.
  const PolygonMesh g = test::Grid(8, [](int i, int j) { return 0.2 * i - 0.1 * j + 1; }, true);
  const LimitSurface s(g, {.scheme = SubdivisionScheme::kLoop});
  double worst = 0.0;
  for (int f = 0; f < s.FaceCount(); ++f)
    for (double u : {0.1, 0.3, 0.6})
      for (double v : {0.05, 0.2, 0.35}) {
        const Vec3 p = s.Evaluate(f, u, v).position;
        worst = std::max(worst, std::abs(p.z() - (0.2 * p.x() - 0.1 * p.y() + 1)));
      }
  EXPECT_LT(worst, 1e-13);
}

TEST(LimitSurface, BadInputIsRefused) {
  const LimitSurface s(test::Cube());
  EXPECT_THROW(s.Evaluate(6, 0.5, 0.5), InvalidInput);
  EXPECT_THROW(s.Evaluate(-1, 0.5, 0.5), InvalidInput);
  EXPECT_THROW(s.Evaluate(0, 1.5, 0.5), InvalidInput);
  EXPECT_THROW(s.Evaluate(0, std::nan(""), 0.5), InvalidInput);
  const LimitSurface l(test::Octahedron(), {.scheme = SubdivisionScheme::kLoop});
  EXPECT_THROW(l.Evaluate(0, 0.7, 0.7), InvalidInput);
  PolygonMesh bad = test::Cube();
  bad.faces[0][0] = 99;
  EXPECT_THROW(LimitSurface{bad}, InvalidInput);
}

}  // namespace
}  // namespace gestalt
