// Hard case: NURBS with all weights equal (the B-spline), weights near 0 (1e-12) and very large
// (1e12), and the exact circle's radius error everywhere.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "kernel/curve/conic.h"
#include "kernel/curve/draw.h"
#include "kernel/curve/knot_vector.h"
#include "kernel/curve/nurbs.h"

namespace gestalt {
namespace {

std::vector<Vec2> Points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec2> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = Vec2(d(rng), d(rng));
  return p;
}

const std::vector<double> kKnots = {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1};

// Σ N_i w_i P_i / Σ N_i w_i in long double (basis functions in double).
Vec2 Reference(const std::vector<Vec2>& p, const std::vector<double>& w, double u) {
  long double x = 0, y = 0, s = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long double nw = static_cast<long double>(BasisFunction(kKnots, 3, static_cast<int>(i), u)) * w[i];
    x += nw * p[i].x();
    y += nw * p[i].y();
    s += nw;
  }
  return Vec2(static_cast<double>(x / s), static_cast<double>(y / s));
}

TEST(HardCurveNurbs, EqualWeightsGiveTheBSpline) {
  const auto p = Points(7, 1);
  const BSpline<2> b(3, p, kKnots);
  for (double w : {1.0, 3.7, 1e-6, 1e6}) {
    const Nurbs<2> n(3, p, std::vector<double>(7, w), kKnots);
    for (int k = 0; k <= 100; ++k) EXPECT_LT((n.Evaluate(k / 100.0) - b.Evaluate(k / 100.0)).norm(), 1e-15 * 4) << w;
  }
}

TEST(HardCurveNurbs, ExtremeWeightsStayAccurateAndInTheHull) {
  const auto p = Points(7, 2);
  for (double wx : {1e-12, 1e12}) {
    std::vector<double> w(7, 1.0);
    w[3] = wx;
    const Nurbs<2> n(3, p, w, kKnots);
    const auto box = n.ControlBounds();
    double worst = 0.0;
    for (int k = 0; k <= 400; ++k) {
      const double u = k / 400.0;
      const Vec2 c = n.Evaluate(u);
      ASSERT_TRUE(c.allFinite());
      EXPECT_TRUE(box.Contains(c, 1e-15));
      worst = std::max(worst, (c - Reference(p, w, u)).norm());
    }
    EXPECT_LT(worst, 1e-14) << "weight " << wx;
    std::printf("weight %g: max deviation from long double reference %.3e\n", wx, worst);
    if (wx > 1.0) {
      EXPECT_LT((n.Evaluate(0.5) - p[3]).norm(), 1e-11);  // pulled onto P_3
    }
    // The adaptive polyline's bound still holds (positive weights: convex hull).
    const CurvePolyline<2> pl = Tessellate(n, Tolerance::Chordal(1e-4));
    EXPECT_LE(pl.chordalBound, 1e-4);
    for (std::size_t i = 0; i + 1 < pl.points.size(); ++i) {
      for (int k = 1; k < 8; ++k) {
        const double u = pl.parameters[i] + (pl.parameters[i + 1] - pl.parameters[i]) * k / 8.0;
        EXPECT_LE(DistanceToSegment<2>(n.Evaluate(u), pl.points[i], pl.points[i + 1]), pl.chordalBound + 1e-15);
      }
    }
  }
}

TEST(HardCurveNurbs, ExactCircleRadiusError) {
  // Given circles of several radii and centres, then |‖C(u) − c‖ − r| <= 1e-14 r at 100,001
  // parameters.
  struct Case { Vec2 c; double r; };
  for (const Case& k : {Case{{0, 0}, 1.0}, Case{{3, -2}, 7.5}, Case{{1e3, 1e3}, 1e3}, Case{{0, 0}, 1e-6}}) {
    const Nurbs<2> circle = Circle(k.c, k.r);
    double worst = 0.0;
    for (int i = 0; i <= 100000; ++i) {
      const double u = i / 100000.0;
      worst = std::max(worst, std::abs((circle.Evaluate(u) - k.c).norm() - k.r) / k.r);
    }
    std::printf("circle r=%g centre (%g,%g): max relative radius error %.3e\n", k.r, k.c.x(), k.c.y(), worst);
    EXPECT_LE(worst, 1e-14);
  }
}

}  // namespace
}  // namespace gestalt
