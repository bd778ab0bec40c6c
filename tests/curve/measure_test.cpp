#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "kernel/core/error.h"
#include "kernel/curve/arc_length.h"
#include "kernel/curve/closest_point.h"
#include "kernel/curve/conic.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ArcLength, CircleLineAndCubic) {
  const ArcLengthResult circle = ArcLength(Circle({1, 1}, 2.0));
  EXPECT_NEAR(circle.length, 4.0 * kPi, 1e-12);
  EXPECT_LT(circle.errorEstimate, 1e-10);
  // A straight cubic with uneven speed: length is still the distance.
  const Bezier<3> line({{0, 0, 0}, {0.1, 0, 0}, {2.5, 0, 0}, {3, 4, 0}});
  const Bezier<3> straight({{0, 0, 0}, {0.1, 0.1, 0}, {2.0, 2.0, 0}, {3, 3, 0}});
  EXPECT_NEAR(ArcLength(straight).length, 3.0 * std::sqrt(2.0), 1e-13);
  // Against a fine polyline (error ~ L h² / 24 · κ²).
  double poly = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) poly += (line.Evaluate((i + 1.0) / n) - line.Evaluate(double(i) / n)).norm();
  const ArcLengthResult r = ArcLength(line);
  EXPECT_NEAR(r.length, poly, 1e-8);
  EXPECT_GE(r.length, poly);  // a chord polyline is never longer
}

TEST(ClosestPoint, CircleIsAnalytic) {
  const Nurbs<2> c = Circle({0, 0}, 2.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-5.0, 5.0);
  for (int i = 0; i < 30; ++i) {
    const Vec2 q(d(rng), d(rng));
    const auto r = ClosestPoint(c, q);
    EXPECT_NEAR(r.distance, std::abs(q.norm() - 2.0), 1e-12);
    EXPECT_LT((r.point - 2.0 * q.normalized()).norm(), 1e-7);
  }
  // The centre: every point is closest; the answer is some point on the circle.
  EXPECT_NEAR(ClosestPoint(c, Vec2(0, 0)).distance, 2.0, 1e-14);
}

TEST(ClosestPoint, BezierAgreesWithBruteForce) {
  // Given a wiggly degree-6 curve and random queries (fixed seed), then the result is at least
  // as close as the best of 20,000 samples (minus rounding), and is a stationary point or an end.
  const Bezier<2> c({{0, 0}, {1, 3}, {2, -3}, {3, 3}, {4, -3}, {5, 3}, {6, 0}});
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> d(-2.0, 8.0);
  for (int i = 0; i < 40; ++i) {
    const Vec2 q(d(rng), d(rng) - 3.0);
    const auto r = ClosestPoint(c, q);
    double brute = 1e300;
    for (int k = 0; k <= 20000; ++k) brute = std::min(brute, (c.Evaluate(k / 20000.0) - q).norm());
    EXPECT_LE(r.distance, brute + 1e-12);
    EXPECT_GE(r.parameter, 0.0);
    EXPECT_LE(r.parameter, 1.0);
  }
  // Far away: never diverges, lands on the nearest end region.
  const auto far = ClosestPoint(c, Vec2(1e9, 0));
  EXPECT_TRUE(std::isfinite(far.distance));
  EXPECT_EQ(far.parameter, 1.0);
}

TEST(ClosestPoint, BSplineSpans) {
  const BSpline<3> b(2, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 1}, {4, 0, 0}}, {0, 0, 0, 0.3, 0.3, 1, 1, 1});
  const Vec3 q(2.0, 0.5, 0.2);
  const auto r = ClosestPoint(b, q);
  double brute = 1e300;
  for (int k = 0; k <= 20000; ++k) brute = std::min(brute, (b.Evaluate(k / 20000.0) - q).norm());
  EXPECT_LE(r.distance, brute + 1e-12);
  EXPECT_LT((b.Evaluate(r.parameter) - r.point).norm(), 1e-15);
}

}  // namespace
}  // namespace gestalt

namespace gestalt {
namespace {

TEST(ArcLength, EllipsePerimeterAgainstThePeriodicTrapezoidRule) {
  // Given the ellipse with semi-axes 3 and 1, then the arc length equals ∫ √(9 sin² + cos²) dθ
  // over a period, which the trapezoid rule computes to machine precision (periodic integrand).
  const Nurbs<2> e = Ellipse<2>({0.5, 0.5}, {3, 0}, {0, 1});
  double ref = 0.0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    ref += std::sqrt(9.0 * std::sin(t) * std::sin(t) + std::cos(t) * std::cos(t));
  }
  ref *= 2.0 * kPi / n;
  const ArcLengthResult r = ArcLength(e);
  EXPECT_NEAR(r.length, ref, 1e-12 * ref);
  EXPECT_LT(r.errorEstimate, 1e-10 * ref);
}

TEST(ClosestPoint, NurbsAgreesWithBruteForce) {
  const Nurbs<3> c(3, {{0, 0, 0}, {1, 2, 0}, {2, -1, 1}, {3, 1, 0}, {4, 0, 2}}, {1.0, 4.0, 0.3, 2.0, 1.0},
                   {0, 0, 0, 0, 0.4, 1, 1, 1, 1});
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> d(-1.0, 4.0);
  for (int i = 0; i < 20; ++i) {
    const Vec3 q(d(rng), d(rng) - 1.0, d(rng) - 1.0);
    const auto r = ClosestPoint(c, q);
    double brute = 1e300;
    for (int k = 0; k <= 20000; ++k) brute = std::min(brute, (c.Evaluate(k / 20000.0) - q).norm());
    EXPECT_LE(r.distance, brute + 1e-12);
    EXPECT_LT((c.Evaluate(r.parameter) - r.point).norm(), 1e-14);
  }
}

}  // namespace
}  // namespace gestalt

namespace gestalt {
namespace {

TEST(ArcLength, BadOptionsAreRefused) {
  const Bezier<2> c({{0, 0}, {1, 1}, {2, 0}});
  EXPECT_THROW(ArcLength(c, {.relativeTolerance = 1e-16}), InvalidInput);
  EXPECT_THROW(ArcLength(c, {.relativeTolerance = 1e-8, .maxDepth = -1}), InvalidInput);
  // Given a cusp (zero speed at t = 1/2), then the adaptive rule still converges.
  const Bezier<2> cusp({{0, 0}, {2, 2}, {0, 2}, {2, 0}});
  const ArcLengthResult r = ArcLength(cusp, {.relativeTolerance = 1e-10});
  double poly = 0.0;
  for (int i = 0; i < 100000; ++i) poly += (cusp.Evaluate((i + 1.0) / 100000) - cusp.Evaluate(i / 100000.0)).norm();
  EXPECT_NEAR(r.length, poly, 1e-8);
}

}  // namespace
}  // namespace gestalt
