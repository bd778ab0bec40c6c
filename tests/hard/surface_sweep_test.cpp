// Hard case: sweeps along paths with inflection points and torsion. Rotation-minimizing frames
// show no flip (the frame twist between samples stays small); Frenet frames flip by ~π at the
// inflection of the same path.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/curve/conic.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/sweep.h"

namespace gestalt {
namespace {

std::vector<double> Params(int n) {
  std::vector<double> u;
  for (int i = 0; i <= n; ++i) u.push_back(static_cast<double>(i) / n);
  return u;
}

TEST(SurfaceSweep, InflectionRmfDoesNotFlipFrenetDoes) {
  // A planar S: curvature changes sign in the middle (an inflection).
  const Nurbs<3> s = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(3, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, -1, 0), Vec3(3, 0, 0)}));
  const auto rmf = RotationMinimizingFrames(s, Params(400));
  const auto frenet = FrenetFrames(s, Params(401));
  EXPECT_LT(MaxFrameTwist(rmf), 1e-3);
  EXPECT_GT(MaxFrameTwist(frenet), 3.0);  // the flip
  // The RMF of a planar curve keeps its normal perpendicular to the plane if it starts so.
  const auto up = RotationMinimizingFrames(s, Params(400), Vec3(0, 0, 1));
  for (const Frame& f : up) ASSERT_NEAR(std::abs(f.normal.z()), 1.0, 1e-9);
  const Tessellated t = Sweep(Circle(Vec2(0, 0), 0.1), s, {.tolerance = Tolerance::Chordal(2e-3)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
}

TEST(SurfaceSweep, TorsionRmfTwistIsSmall) {
  // A space curve with inflection and torsion (non-planar S), and a helix-like spring.
  const Nurbs<3> c = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(
      3, {Vec3(0, 0, 0), Vec3(1, 1, 0.5), Vec3(2, -1, 1.0), Vec3(3, 0, 0.2), Vec3(4, 1, 1.5)}));
  const auto rmf = RotationMinimizingFrames(c, Params(500));
  EXPECT_LT(MaxFrameTwist(rmf), 2e-3);
  for (const Frame& f : rmf) {
    ASSERT_NEAR(f.normal.norm(), 1.0, 1e-12);
    ASSERT_NEAR(f.normal.dot(f.tangent), 0.0, 1e-12);
  }
  const Tessellated t = Sweep(Circle(Vec2(0, 0), 0.15), c, {.tolerance = Tolerance::Chordal(2e-3)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
}

}  // namespace
}  // namespace gestalt
