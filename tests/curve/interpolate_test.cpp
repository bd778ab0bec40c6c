#include <gtest/gtest.h>

#include "kernel/core/error.h"
#include "kernel/curve/interpolate.h"

namespace gestalt {
namespace {

const std::vector<Vec2> kPoints = {{0, 0}, {1, 2}, {3, 3}, {4, 1}, {6, 1.5}, {7, 4}};

TEST(InterpolateC1Bezier, PassesThroughThePointsAndIsC1) {
  const PiecewiseBezier<2> c = InterpolateC1Bezier<2>(kPoints);
  ASSERT_EQ(c.SegmentCount(), kPoints.size() - 1);
  for (std::size_t i = 0; i < kPoints.size(); ++i) EXPECT_EQ(c.Evaluate(static_cast<double>(i)), kPoints[i]);
  for (std::size_t i = 1; i + 1 < kPoints.size(); ++i) {
    EXPECT_LT((c.DerivativeAtBreak(i, -1, 1) - c.DerivativeAtBreak(i, +1, 1)).norm(), 1e-14);
    // The lecture's tangent: Q'(i) = 3 · (Q_{i+1} − Q_{i−1}) / 6.
    EXPECT_LT((c.DerivativeAtBreak(i, +1, 1) - 0.5 * (kPoints[i + 1] - kPoints[i - 1])).norm(), 1e-14);
  }
  // The free end points lie halfway (lecture 9.1.2: P_2 = (Q_1 + P_3)/2).
  const auto& s0 = c.Segments().front().ControlPoints();
  EXPECT_LT((s0[1] - 0.5 * (kPoints[0] + c.Segments()[0].ControlPoints()[2])).norm(), 1e-15);
  const PiecewiseBezier<2> line = InterpolateC1Bezier<2>({{0, 0}, {3, 3}});
  EXPECT_LT((line.Evaluate(0.5) - Vec2(1.5, 1.5)).norm(), 1e-15);
}

TEST(InterpolateCubicSpline, NaturalSplineIsC2AndPassesThroughThePoints) {
  for (auto param : {SplineParameters::kUniform, SplineParameters::kChordLength, SplineParameters::kCentripetal}) {
    const PiecewiseBezier<2> c = InterpolateCubicSpline<2>(kPoints, {.parameters = param});
    for (std::size_t i = 0; i < kPoints.size(); ++i) {
      EXPECT_LT((c.Evaluate(c.Breaks()[i]) - kPoints[i]).norm(), 1e-14);
    }
    for (std::size_t i = 1; i + 1 < kPoints.size(); ++i) {
      for (int k = 0; k <= 2; ++k) {
        const Vec2 l = c.DerivativeAtBreak(i, -1, k), r = c.DerivativeAtBreak(i, +1, k);
        EXPECT_LT((l - r).norm(), 1e-12 * (1.0 + l.norm())) << "break " << i << " order " << k;
      }
    }
    EXPECT_LT(c.DerivativeAtBreak(0, +1, 2).norm(), 1e-12);
    EXPECT_LT(c.DerivativeAtBreak(kPoints.size() - 1, -1, 2).norm(), 1e-12);
  }
}

TEST(InterpolateCubicSpline, ClampedSplineReproducesACubic) {
  // Given samples of a cubic polynomial at uniform parameters and its exact end derivatives,
  // then the clamped spline is that cubic (the interpolant is unique).
  auto f = [](double u) { return Vec3(u, u * u - 2 * u, 0.5 * u * u * u - u); };
  auto df = [](double u) { return Vec3(1, 2 * u - 2, 1.5 * u * u - 1); };
  std::vector<Vec3> pts;
  for (int i = 0; i <= 5; ++i) pts.push_back(f(i));
  CubicSplineOptions<3> o{.end = SplineEnd::kClamped, .parameters = SplineParameters::kUniform,
                          .startTangent = df(0), .endTangent = df(5)};
  const PiecewiseBezier<3> c = InterpolateCubicSpline<3>(pts, o);
  for (int k = 0; k <= 50; ++k) {
    const double u = 5.0 * k / 50.0;
    EXPECT_LT((c.Evaluate(u) - f(u)).norm(), 1e-13);
  }
  EXPECT_LT((c.Derivative(0.0) - df(0)).norm(), 1e-13);
  EXPECT_LT((c.Derivative(5.0) - df(5)).norm(), 1e-13);
}

TEST(PiecewiseBezier, ToBSplineIsTheSameCurve) {
  // Given a natural spline through the points, its B-spline form (breaks as knots of
  // multiplicity 3) evaluates to the same points everywhere.
  const PiecewiseBezier<2> c = InterpolateCubicSpline<2>(kPoints);
  const BSpline<2> b = c.ToBSpline();
  EXPECT_EQ(b.Degree(), 3);
  EXPECT_EQ(b.ControlPoints().size(), 3 * c.SegmentCount() + 1);
  for (int i = 0; i <= 1000; ++i) {
    const double u = c.Start() + (c.End() - c.Start()) * i / 1000.0;
    EXPECT_LT((b.Evaluate(u) - c.Evaluate(u)).norm(), 1e-13) << u;
  }
  // Mixed degrees cannot be one B-spline.
  const PiecewiseBezier<2> mixed({Bezier<2>({{0, 0}, {1, 1}}), Bezier<2>({{1, 1}, {2, 0}, {3, 1}})}, {0, 1, 2});
  EXPECT_THROW(mixed.ToBSpline(), InvalidInput);
}

TEST(Interpolate, BadInputIsRefused) {
  EXPECT_THROW(InterpolateC1Bezier<2>({{0, 0}}), InvalidInput);
  EXPECT_THROW(InterpolateCubicSpline<2>({}), InvalidInput);
  EXPECT_THROW(InterpolateCubicSpline<2>({{0, 0}, {0, 0}, {1, 1}}), InvalidInput);  // coincident, chord length
  EXPECT_THROW(InterpolateCubicSpline<2>({{0, 0}, {1, 1}}, {.end = SplineEnd::kClamped}), InvalidInput);
  EXPECT_THROW(PiecewiseBezier<2>({Bezier<2>({Vec2(0, 0)})}, {0.0, 0.0}), InvalidInput);
}

}  // namespace
}  // namespace gestalt
