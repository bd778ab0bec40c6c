// Vertex normals split at creases (kernel/mesh/crease_normals.h): a capped surface of
// revolution, a smooth sphere, a cube without normals, against the exact normals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/curve/conic.h"
#include "kernel/mesh/crease_normals.h"
#include "kernel/mesh/primitives.h"
#include "kernel/surface/revolve.h"

namespace gestalt {
namespace {

// A cylinder r = 1 from z = 0 to 2 as revolve(caps = True) makes it (rims shared by wall and cap).
Mesh CappedCylinder() {
  const Nurbs<2> seg = Nurbs<2>::FromBSpline(BSpline<2>::Clamped(1, {Vec2(1, 0), Vec2(1, 2)}));
  return Revolve(seg, {.caps = true, .tolerance = Tolerance::Chordal(1e-3)}).mesh;
}

bool OnCap(const Mesh& m, const Triangle& t, double z) {
  for (std::uint32_t v : t)
    if (m.positions[v].z() != z) return false;
  return true;
}

TEST(CreaseNormals, CapsGetTheirPlanesNormalAndWallsTheExactOne) {
  // Given the capped cylinder, whose rim vertices carry one normal for wall and cap, when split
  // at creases, then every cap corner has the cap's normal (0, 0, +-1), every wall corner the
  // exact radial normal (the generator's) or, at a rim that stored the cap's, the average of
  // the wall's faces there (within half the angular step, pi / n, of radial); only the rim
  // vertices are doubled, and positions are unchanged.
  const Mesh m = CappedCylinder();
  ASSERT_EQ(m.normals.size(), m.positions.size());
  int rimWithWallNormal = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    rimWithWallNormal += (m.positions[v].z() == 0 || m.positions[v].z() == 2) && std::abs(m.normals[v].z()) < 0.5 &&
                         m.positions[v].head<2>().norm() > 0.5;
  EXPECT_GT(rimWithWallNormal, 0) << "the generator's rim normals are no longer one side's: revisit this test";
  const Mesh s = SplitAtCreases(m);
  ASSERT_EQ(s.triangles.size(), m.triangles.size());
  ASSERT_EQ(s.normals.size(), s.positions.size());
  int rim = 0;
  for (const Vec3& p : m.positions) rim += (p.z() == 0 || p.z() == 2) && p.head<2>().norm() > 0.5;
  EXPECT_EQ(s.positions.size(), m.positions.size() + rim);
  const double step = std::numbers::pi / (rim / 2);  // n vertices per rim
  for (std::size_t f = 0; f < s.triangles.size(); ++f) {
    const Triangle& t = s.triangles[f];
    for (int k = 0; k < 3; ++k) ASSERT_EQ(s.positions[t[k]], m.positions[m.triangles[f][k]]);
    for (double z : {0.0, 2.0}) {
      if (!OnCap(s, t, z)) continue;
      for (std::uint32_t v : t) EXPECT_NEAR((s.normals[v] - Vec3(0, 0, z == 0 ? -1 : 1)).norm(), 0.0, 1e-12);
    }
    if (OnCap(s, t, 0.0) || OnCap(s, t, 2.0)) continue;
    for (std::uint32_t v : t) {  // the wall: radial
      const Vec3 radial = Vec3(s.positions[v].x(), s.positions[v].y(), 0).normalized();
      const bool rimVertex = s.positions[v].z() == 0 || s.positions[v].z() == 2;
      EXPECT_NEAR((s.normals[v] - radial).norm(), 0.0, rimVertex ? step : 1e-9) << s.positions[v].transpose();
    }
  }
}

TEST(CreaseNormals, SmoothMeshIsUnchanged) {
  // Given a sphere with exact normals (a revolved semicircle), when split, then nothing changes.
  const Nurbs<2> half = CircularArc(Vec2(0, 0), 1.0, -std::numbers::pi / 2, std::numbers::pi / 2);
  const Mesh m = Revolve(half, {.tolerance = Tolerance::Chordal(1e-3)}).mesh;
  ASSERT_FALSE(m.normals.empty());
  const Mesh s = SplitAtCreases(m);
  EXPECT_EQ(s.positions, m.positions);
  EXPECT_EQ(s.triangles, m.triangles);
  for (std::size_t v = 0; v < m.normals.size(); ++v) EXPECT_NEAR((s.normals[v] - m.normals[v].normalized()).norm(), 0.0, 1e-15);
}

TEST(CreaseNormals, CubeWithoutNormalsGetsOneVertexPerCornerAndFace) {
  // Given a cube of 8 shared vertices and no normals, when split, then each corner becomes 3
  // vertices, one per face, with the face's axis normal.
  const Mesh cube = Box(Vec3(1, 1, 1));
  ASSERT_EQ(cube.positions.size(), 8u);
  const Mesh s = SplitAtCreases(cube);
  EXPECT_EQ(s.positions.size(), 24u);
  for (const Triangle& t : s.triangles) {
    const Vec3 n = (s.positions[t[1]] - s.positions[t[0]]).cross(s.positions[t[2]] - s.positions[t[0]]).normalized();
    for (std::uint32_t v : t) EXPECT_NEAR((s.normals[v] - n).norm(), 0.0, 1e-15);
  }
}

}  // namespace
}  // namespace gestalt
