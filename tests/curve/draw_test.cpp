#include <gtest/gtest.h>

#include <random>

#include "kernel/core/error.h"
#include "kernel/curve/conic.h"
#include "kernel/curve/draw.h"
#include "kernel/curve/interpolate.h"

namespace gestalt {
namespace {

// Largest distance from densely sampled curve points to the polyline (each sample against the
// edge of its parameter interval and its neighbours: an upper bound of the true distance).
template <int D, class F>
double MeasuredDeviation(const CurvePolyline<D>& pl, F&& eval, int perEdge = 16) {
  double worst = 0.0;
  const std::size_t n = pl.points.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (int k = 0; k <= perEdge; ++k) {
      const double u = pl.parameters[i] + (pl.parameters[i + 1] - pl.parameters[i]) * k / perEdge;
      const Point<D> p = eval(u);
      double d = DistanceToSegment<D>(p, pl.points[i], pl.points[i + 1]);
      if (i > 0) d = std::min(d, DistanceToSegment<D>(p, pl.points[i - 1], pl.points[i]));
      if (i + 2 < n) d = std::min(d, DistanceToSegment<D>(p, pl.points[i + 1], pl.points[i + 2]));
      worst = std::max(worst, d);
    }
  }
  return worst;
}

TEST(Tessellate, BezierPolylineStaysWithinItsBound) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec3> p(9);
  for (auto& q : p) q = Vec3(d(rng), d(rng), d(rng));
  const Bezier<3> c(p);
  for (double tol : {1e-1, 1e-3, 1e-6}) {
    const CurvePolyline<3> pl = Tessellate(c, Tolerance::Chordal(tol));
    EXPECT_LE(pl.chordalBound, tol);
    EXPECT_LE(MeasuredDeviation<3>(pl, [&](double u) { return c.Evaluate(u); }), pl.chordalBound * (1 + 1e-9) + 1e-15);
    EXPECT_EQ(pl.points.front(), c.Evaluate(0.0));
    EXPECT_EQ(pl.points.back(), c.ControlPoints().back());
  }
}

TEST(Tessellate, NurbsCircleMeetsTheToleranceAndTheSegmentCountIsReasonable) {
  // Given the unit circle and tolerance δ, then the polyline deviates by at most δ, and it has
  // close to the optimum π / acos(1 − δ) edges.
  const Nurbs<2> c = Circle({0, 0}, 1.0);
  for (double tol : {1e-2, 1e-4, 1e-6}) {
    const CurvePolyline<2> pl = Tessellate(c, Tolerance::Chordal(tol));
    EXPECT_LE(pl.chordalBound, tol);
    EXPECT_LE(MeasuredDeviation<2>(pl, [&](double u) { return c.Evaluate(u); }), pl.chordalBound + 1e-15);
    // Every vertex is on the circle; the edge midpoints are within tol of it.
    for (std::size_t i = 0; i + 1 < pl.points.size(); ++i) {
      EXPECT_NEAR(pl.points[i].norm(), 1.0, 2e-15);
      EXPECT_GE(0.5 * (pl.points[i] + pl.points[i + 1]).norm(), 1.0 - tol);
    }
    // The conic bound is exact (attained at the pieces' middles), and cutting into k parts at
    // once keeps the count within 25% of the optimum.
    const double optimum = std::numbers::pi / std::acos(1.0 - tol);
    EXPECT_LT(static_cast<double>(pl.points.size() - 1), 1.25 * optimum);
    double sag = 0.0;
    for (std::size_t i = 0; i + 1 < pl.points.size(); ++i) sag = std::max(sag, 1.0 - (0.5 * (pl.points[i] + pl.points[i + 1])).norm());
    EXPECT_GT(sag, 0.999 * pl.chordalBound);
  }
}

TEST(Tessellate, SplinesAndTheAngleLimit) {
  const std::vector<Vec2> q = {{0, 0}, {1, 2}, {3, 3}, {4, 1}, {6, 1.5}, {7, 4}};
  const PiecewiseBezier<2> s = InterpolateCubicSpline<2>(q);
  const CurvePolyline<2> pl = Tessellate(s, {.chordal = 1e-3, .angle = 0.05});
  EXPECT_LE(MeasuredDeviation<2>(pl, [&](double u) { return s.Evaluate(u); }), pl.chordalBound + 1e-15);
  EXPECT_LE(pl.angleBound, 0.05 + 1e-12);  // the C² spline has no kinks
  const BSpline<2> b = BSpline<2>::Clamped(3, q);
  const CurvePolyline<2> pb = Tessellate(b, Tolerance::Chordal(1e-4));
  EXPECT_LE(MeasuredDeviation<2>(pb, [&](double u) { return b.Evaluate(u); }), pb.chordalBound + 1e-15);
  EXPECT_THROW(Tessellate(b, Tolerance::Chordal(0.0)), InvalidInput);
  EXPECT_THROW(Tessellate(b, Tolerance::Chordal(1e-15)), InvalidInput);  // below 1e-12 of the size
}

TEST(Tessellate, DiscontinuousAndClosedBSplines) {
  // Given a cubic with a knot of multiplicity p+1 (a jump), then the polyline has a bridging
  // edge at the jump (both ends at the knot's parameter) and is within its bound elsewhere.
  const std::vector<Vec2> p = {{0, 0}, {1, 1}, {2, 0}, {3, 1}, {3, 3}, {4, 4}, {5, 3}, {6, 4}};
  const BSpline<2> jump(3, p, {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1});
  const CurvePolyline<2> pl = Tessellate(jump, Tolerance::Chordal(1e-3));
  int bridges = 0;
  for (std::size_t i = 0; i + 1 < pl.points.size(); ++i) {
    if (pl.parameters[i] == pl.parameters[i + 1]) {
      ++bridges;
      EXPECT_EQ(pl.points[i], p[3]);
      EXPECT_EQ(pl.points[i + 1], p[4]);
    }
  }
  EXPECT_EQ(bridges, 1);
  const BSpline<3> loop = BSpline<3>::Periodic(3, {{0, 0, 0}, {2, 0, 1}, {2, 2, 0}, {0, 2, -1}});
  const CurvePolyline<3> pc = Tessellate(loop, Tolerance::Chordal(1e-4));
  EXPECT_LT((pc.points.front() - pc.points.back()).norm(), 1e-14);
  EXPECT_LE(MeasuredDeviation<3>(pc, [&](double u) { return loop.Evaluate(u); }), pc.chordalBound + 1e-15);
  const Nurbs<3> e = Ellipse<3>({0, 0, 0}, {2, 0, 1}, {0, 1, 0});
  const CurvePolyline<3> pe = Tessellate(e, {.chordal = 1e-5, .angle = 0.1});
  EXPECT_LE(MeasuredDeviation<3>(pe, [&](double u) { return e.Evaluate(u); }), pe.chordalBound + 1e-15);
  EXPECT_LE(pe.angleBound, 0.1 + 1e-12);
}

TEST(SampleUniform, HornerAndForwardDifferencesAgreeWithDeCasteljauForACubic) {
  // Given a cubic and 1000 steps, then Horner and third-order forward differences stay within
  // 1e-13 of de Casteljau (measured: the forward differences start from the power basis).
  const Bezier<2> c({{0, 0}, {1, 2}, {3, 2}, {4, 0}});
  const auto ref = SampleUniform(c, 1000, UniformMethod::kDeCasteljau);
  const auto horner = SampleUniform(c, 1000, UniformMethod::kHorner);
  const auto fd = SampleUniform(c, 1000, UniformMethod::kForwardDifferences);
  ASSERT_EQ(ref.size(), 1001u);
  double eh = 0.0, ef = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    eh = std::max(eh, (horner[i] - ref[i]).norm());
    ef = std::max(ef, (fd[i] - ref[i]).norm());
  }
  EXPECT_LT(eh, 1e-14);
  EXPECT_LT(ef, 1e-12);
  EXPECT_THROW(SampleUniform(c, 0, UniformMethod::kHorner), InvalidInput);
}

}  // namespace
}  // namespace gestalt
