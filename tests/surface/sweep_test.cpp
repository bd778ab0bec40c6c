// Sweeps: closed results with the analytic volume, scaling, self-intersection refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "kernel/curve/conic.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/sweep.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

Nurbs<3> Line(const Vec3& a, const Vec3& b) { return Nurbs<3>::FromBSpline(BSpline<3>::Clamped(1, {a, b})); }

TEST(Sweep, CircleAlongLineIsCylinder) {
  const double r = 0.3, L = 2.0;
  const Tessellated t = Sweep(Circle(Vec2(0, 0), r), Line(Vec3(0, 0, 0), Vec3(0, 0, L)), {.tolerance = Tolerance::Chordal(1e-3)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  EXPECT_LE(t.chordalError, 1e-3);
  // Inscribed polygon: volume and area within the bound-implied margin.
  EXPECT_NEAR(SignedVolume(t.mesh), kPi * r * r * L, 2 * kPi * r * L * t.chordalError + 2 * kPi * r * r * 1e-3);
}

TEST(Sweep, ScaledIsFrustum) {
  const Tessellated t = Sweep(Circle(Vec2(0, 0), 1.0), Line(Vec3(0, 0, 0), Vec3(0, 0, 1)),
                              {.tolerance = Tolerance::Chordal(1e-3), .startScale = 1.0, .endScale = 0.5});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  EXPECT_NEAR(SignedVolume(t.mesh), kPi / 3.0 * (1 + 0.5 + 0.25), 0.01);
}

TEST(Sweep, MorphSquareToCircle) {
  // A square as a degree-1 closed NURBS on [0, 1], morphed into a circle on the same domain.
  const Nurbs<2> sq = Nurbs<2>::FromBSpline(BSpline<2>(1, {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1), Vec2(1, 0)},
                                                        {0, 0, 0.25, 0.5, 0.75, 1, 1}));
  const Tessellated t = Sweep(sq, Line(Vec3(0, 0, 0), Vec3(0, 0, 1)),
                              {.tolerance = Tolerance::Chordal(1e-3), .endProfile = Circle(Vec2(0, 0), 1.0)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  EXPECT_GT(SignedVolume(t.mesh), 2.0);
  EXPECT_LT(SignedVolume(t.mesh), kPi);
}

TEST(Sweep, SelfIntersectionIsReported) {
  // A tube of radius 0.6 around a circle of radius 0.5: the inside folds over.
  const Nurbs<3> ring = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(2, {Vec3(0.5, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0, 0.5, 0)}));
  EXPECT_THROW(Sweep(Circle(Vec2(0, 0), 2.0), ring, {.tolerance = Tolerance::Chordal(1e-2)}), GeometryError);
  // A path that comes back through itself: the global test catches it.
  const Nurbs<3> loop = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(
      3, {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(2, 4, 0), Vec3(2, -2, 0.0)}));
  EXPECT_THROW(Sweep(Circle(Vec2(0, 0), 0.3), loop, {.tolerance = Tolerance::Chordal(1e-2)}), GeometryError);
  EXPECT_THROW(Sweep(CircularArc(Vec2(0, 0), 1.0, 0.0, 1.0), loop), InvalidInput);  // open profile
}

}  // namespace
}  // namespace gestalt
