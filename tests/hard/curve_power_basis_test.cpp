// Hard case: Bézier curves of degree 5, 10, 20, 30 evaluated by de Casteljau, in Bernstein form
// and by the power basis (Horner) on [0, 1], against a long double de Casteljau reference
// (64-bit mantissa, ~2000 times finer than double). de Casteljau and the Bernstein sum stay at
// a few ulps; the power basis loses digits roughly like 2ⁿ (its coefficients are alternating
// binomial sums that cancel).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "kernel/curve/bezier.h"
#include "kernel/curve/power_basis.h"

namespace gestalt {
namespace {

using LPoint = Eigen::Matrix<long double, 2, 1>;

LPoint ReferenceDeCasteljau(const std::vector<Vec2>& p, long double t) {
  std::vector<LPoint> q;
  for (const Vec2& v : p) q.push_back(v.cast<long double>());
  for (std::size_t r = 1; r < q.size(); ++r) {
    for (std::size_t i = 0; i + r < q.size(); ++i) q[i] = (1.0L - t) * q[i] + t * q[i + 1];
  }
  return q[0];
}

TEST(HardCurve, DeCasteljauVersusPowerBasis) {
  static_assert(sizeof(long double) > sizeof(double), "needs an extended long double reference");
  std::printf("degree  deCasteljau(rel)  Bernstein(rel)  powerBasis(rel)  power/deCasteljau\n");
  double ratio30 = 0.0, ratio5 = 0.0;
  for (int n : {5, 10, 20, 30}) {
    std::mt19937 rng(1000 + n);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    std::vector<Vec2> p(static_cast<std::size_t>(n) + 1);
    for (auto& v : p) v = Vec2(d(rng), d(rng));
    const Bezier<2> c(p);
    const PowerCurve<2> pc = ToPowerBasis(c);
    double scale = 0.0;
    for (const Vec2& v : p) scale = std::max(scale, v.norm());
    double eC = 0.0, eB = 0.0, eP = 0.0;
    for (int k = 0; k <= 1000; ++k) {
      const double t = k / 1000.0;
      const LPoint ref = ReferenceDeCasteljau(p, static_cast<long double>(t));
      eC = std::max(eC, static_cast<double>((c.Evaluate(t).cast<long double>() - ref).norm()) / scale);
      eB = std::max(eB, static_cast<double>((c.EvaluateBernstein(t).cast<long double>() - ref).norm()) / scale);
      eP = std::max(eP, static_cast<double>((pc.Evaluate(t).cast<long double>() - ref).norm()) / scale);
    }
    const double ratio = eP / std::max(eC, 1e-300);
    std::printf("%6d  %16.3e  %14.3e  %15.3e  %17.3g\n", n, eC, eB, eP, ratio);
    EXPECT_LT(eC, 1e-14) << "degree " << n;
    EXPECT_LT(eB, 1e-14) << "degree " << n;
    if (n == 5) ratio5 = ratio;
    if (n == 30) ratio30 = ratio;
    if (n >= 20) {
      EXPECT_GT(eP, 1e-12) << "the power basis should measurably fail at degree " << n;
    }
  }
  EXPECT_GT(ratio30, 1e4);
  EXPECT_LT(ratio5, 1e3);
}

}  // namespace
}  // namespace gestalt
