// Sweeps: closed results with the analytic volume, scaling, self-intersection refused; the
// proven RMF turn (internal/rmf_turn.h) and curvature test (internal/path_curvature.h) against
// analytic references.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/conic.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/internal/path_curvature.h"
#include "kernel/surface/internal/rmf_turn.h"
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
  // The curvature guard catches the tight loop (its radius of curvature is below 0.3 somewhere)
  const Nurbs<3> loop = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(
      3, {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(2, 4, 0), Vec3(2, -2, 0.0)}));
  EXPECT_THROW(Sweep(Circle(Vec2(0, 0), 0.3), loop, {.tolerance = Tolerance::Chordal(1e-2)}), GeometryError);
  // The same loop 10 times larger is gently curved everywhere but still comes back through
  // itself (the path crosses its first leg near (20, 0)): only the global test catches that.
  const Nurbs<3> wide = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(
      3, {Vec3(0, 0, 0), Vec3(40, 0, 0), Vec3(40, 40, 0), Vec3(20, 40, 0), Vec3(20, -20, 0.0)}));
  try {
    Sweep(Circle(Vec2(0, 0), 0.3), wide, {.tolerance = Tolerance::Chordal(1e-2)});
    ADD_FAILURE() << "the self-crossing tube was not refused";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("Sweep: the result self-intersects ("), std::string::npos) << e.what();
  }
  EXPECT_THROW(Sweep(CircularArc(Vec2(0, 0), 1.0, 0.0, 1.0), loop), InvalidInput);  // open profile
}

TEST(RmfTurn, HelixAgainstAnalyticRmf) {
  // Given the helix (cos t, sin t, c t), whose RMF is the Frenet frame turned by −τ σ t (τ the
  // torsion, σ the speed), when the RMF is transported from the Frenet normal at 0 to t = h and
  // compared with the Frenet frame at h turned by β, then the exact angle is β + τ σ h and the
  // computed one is within the proven error, which is at most 6x the actual one (ratio σ / c
  // expected: the indicatrix is a small circle of geodesic curvature c).
  const double c = 0.25, sigma = std::hypot(1.0, c), tau = c / (1 + c * c), beta = 0.3;
  auto tangent = [&](double t) { return Vec3(Vec3(-std::sin(t), std::cos(t), c) / sigma); };
  auto frenetN = [](double t) { return Vec3(-std::cos(t), -std::sin(t), 0); };
  const double k = 1 / sigma;  // |T'| = |T''| = 1 / σ
  for (double h : {0.02, 0.1, 0.5, 1.0}) {
    const Vec3 nB = std::cos(beta) * frenetN(h) + std::sin(beta) * tangent(h).cross(frenetN(h));
    const internal::RmfTurn r = internal::TransportedTurn(tangent, 0.0, h, frenetN(0), nB, k, k);
    const double actual = std::abs(r.gamma - (beta + tau * sigma * h));
    std::printf("helix RMF turn over h %.2f: computed error %.3e, proven bound %.3e\n", h, actual, r.error);
    EXPECT_LE(actual, r.error) << h;
    EXPECT_LE(r.error, 6 * actual) << h;
  }
  // A sub-step over which the tangent may turn by π or more proves nothing.
  EXPECT_TRUE(std::isinf(internal::TransportedTurn(tangent, 0.0, 30.0, frenetN(0), frenetN(30), k, k).error));
  // A planar circle: the RMF keeps the plane's normal exactly.
  auto flat = [](double t) { return Vec3(-std::sin(t), std::cos(t), 0); };
  const internal::RmfTurn p = internal::TransportedTurn(flat, 0.0, 1.0, Vec3::UnitZ(), Vec3::UnitZ(), 1.0, 1.0);
  EXPECT_LE(std::abs(p.gamma), p.error);
  const double delta = 1.0 / 8;  // 8 sub-steps: 8 (δ³ / (6 (1 + cos δ)) + 1e-14)
  EXPECT_NEAR(p.error, 8 * (std::pow(delta, 3) / (6 * (1 + std::cos(delta))) + 1e-14), 1e-15);
}

// The quarter circle of radius r in the xy plane, exact (rational quadratic).
Nurbs<3> QuarterCircle(double r) {
  return Nurbs<3>(2, {Vec3(r, 0, 0), Vec3(r, r, 0), Vec3(0, r, 0)}, {1.0, std::sqrt(0.5), 1.0}, {0, 0, 0, 1, 1, 1});
}

TEST(PathCurvature, ProvenAgainstTheExactCurvature) {
  // Given paths of known curvature, when tested against limits just above and just below it,
  // then the first is proven and the second found (with the parameter and its curvature).
  const Nurbs<3> arc = QuarterCircle(2.0);  // curvature 1/2 everywhere, non-uniform speed
  EXPECT_FALSE(internal::FindCurvatureAtLeast(arc, arc.BezierPieces(), 0.5 * (1 + 1e-3)).has_value());
  const auto found = internal::FindCurvatureAtLeast(arc, arc.BezierPieces(), 0.5 * (1 - 1e-3));
  ASSERT_TRUE(found.has_value());
  EXPECT_NEAR(found->curvature, 0.5, 1e-12);
  EXPECT_GE(found->parameter, 0.0);
  EXPECT_LE(found->parameter, 1.0);
  const Nurbs<3> line = Line(Vec3(0, 0, 0), Vec3(1, 2, 3));
  EXPECT_FALSE(internal::FindCurvatureAtLeast(line, line.BezierPieces(), 1e-9).has_value());
  // Neither settled within the cap: refused, never accepted; a profile exactly at the radius of
  // curvature is refused either way (found by rounding, or undecided).
  EXPECT_THROW(internal::FindCurvatureAtLeast(arc, arc.BezierPieces(), 0.5 * (1 + 1e-3), false, 4), GeometryError);
  EXPECT_THROW(Sweep(Circle(Vec2(0, 0), 2.0), arc, {.tolerance = Tolerance::Chordal(1e-2), .checkSelfIntersection = false}),
               GeometryError);
}

TEST(PathCurvature, CornersAreUnboundedCurvature) {
  // Given an L of two lines (a right-angle corner at the knot 0.5, curvature 0 elsewhere), when
  // tested or swept, then the corner is found, with its angle, and the sweep refused.
  const Nurbs<3> el(1, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)}, {1, 1, 1}, {0, 0, 0.5, 1, 1});
  const auto corner = internal::FindCurvatureAtLeast(el, el.BezierPieces(), 1.0);
  ASSERT_TRUE(corner.has_value());
  EXPECT_EQ(corner->parameter, 0.5);
  EXPECT_NEAR(corner->corner, kPi / 2, 1e-15);
  try {
    Sweep(Circle(Vec2(0, 0), 0.1), el, {.tolerance = Tolerance::Chordal(1e-3), .checkSelfIntersection = false});
    ADD_FAILURE() << "the corner was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("corner at parameter 0.5"), std::string::npos) << e.what();
  }
  // A closed cubic whose ends meet at an angle (start tangent +x, end tangent −y): a corner at
  // its seam, which only a closed path has; its interior knots are smooth.
  const Nurbs<3> loop = Nurbs<3>::FromBSpline(
      BSpline<3>::Clamped(3, {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 1, 0), Vec3(1, 2, 0), Vec3(0, 1, 0), Vec3(0, 0, 0)}));
  EXPECT_FALSE(internal::FindCurvatureAtLeast(loop, loop.BezierPieces(), 1e3, false).has_value());
  const auto seam = internal::FindCurvatureAtLeast(loop, loop.BezierPieces(), 1e3, true);
  ASSERT_TRUE(seam.has_value());
  EXPECT_EQ(seam->parameter, 0.0);
  EXPECT_NEAR(seam->corner, kPi / 2, 1e-15);
}

}  // namespace
}  // namespace gestalt
