#include <gtest/gtest.h>

#include <random>

#include "kernel/core/error.h"
#include "kernel/curve/basis_matrix.h"
#include "kernel/curve/bezier.h"
#include "kernel/curve/hermite.h"
#include "kernel/curve/power_basis.h"

namespace gestalt {
namespace {

std::vector<Vec2> RandomPolygon(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec2> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = Vec2(d(rng), d(rng));
  return p;
}

TEST(Bernstein, PartitionOfUnityAndNonNegative) {
  for (int n : {0, 1, 3, 7, 20}) {
    for (int k = 0; k <= 50; ++k) {
      const double t = k / 50.0;
      const auto b = BernsteinBasis(n, t);
      double sum = 0.0;
      for (int i = 0; i <= n; ++i) {
        EXPECT_GE(b[i], 0.0);
        EXPECT_NEAR(b[i], Bernstein(i, n, t), 1e-15);
        sum += b[i];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
    }
  }
  // The cubic Bernstein polynomials of lecture 9.1.2 at t = 1/4.
  const auto b = BernsteinBasis(3, 0.25);
  EXPECT_DOUBLE_EQ(b[0], 27.0 / 64.0);
  EXPECT_DOUBLE_EQ(b[1], 27.0 / 64.0);
  EXPECT_DOUBLE_EQ(b[2], 9.0 / 64.0);
  EXPECT_DOUBLE_EQ(b[3], 1.0 / 64.0);
}

TEST(Bezier, ValueComputedByHand) {
  // Given the cubic (0,0), (1,2), (3,2), (4,0), then Q(1/2) = (P1 + 3P2 + 3P3 + P4)/8 = (2, 1.5)
  // and Q'(1/2) = 3/4 (P3 + P4 − P1 − P2) = (4.5, 0).
  const Bezier<2> c({{0, 0}, {1, 2}, {3, 2}, {4, 0}});
  EXPECT_TRUE(c.Evaluate(0.5).isApprox(Vec2(2.0, 1.5), 1e-15));
  EXPECT_NEAR((c.Derivative(0.5) - Vec2(4.5, 0.0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((c.Derivative(0.0, 2) - Vec2(6.0 * (3 - 2 + 0), 6.0 * (2 - 4 + 0))).norm(), 0.0, 1e-14);
  EXPECT_EQ(c.Derivative(0.3, 4), Vec2::Zero());
  EXPECT_EQ(c.Evaluate(0.0), Vec2(0, 0));
  EXPECT_EQ(c.Evaluate(1.0), Vec2(4, 0));
}

TEST(Bezier, SplitReproducesBothHalves) {
  // Given a random degree-7 curve split at t = 0.3, then the left half at s is the curve at
  // 0.3 s and the right half at s is the curve at 0.3 + 0.7 s.
  const Bezier<2> c(RandomPolygon(8, 1));
  for (double t : {0.3, 0.5, 0.9}) {
    const auto [l, r] = c.Split(t);
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      EXPECT_LT((l.Evaluate(s) - c.Evaluate(t * s)).norm(), 1e-14);
      EXPECT_LT((r.Evaluate(s) - c.Evaluate(t + (1 - t) * s)).norm(), 1e-14);
    }
  }
  const Bezier<2> seg = c.Segment(0.2, 0.6);
  const Bezier<2> rev = c.Segment(0.6, 0.2);
  for (int k = 0; k <= 20; ++k) {
    const double s = k / 20.0;
    EXPECT_LT((seg.Evaluate(s) - c.Evaluate(0.2 + 0.4 * s)).norm(), 1e-14);
    EXPECT_LT((rev.Evaluate(s) - c.Evaluate(0.6 - 0.4 * s)).norm(), 1e-14);
  }
}

TEST(Bezier, DegreeElevationLeavesTheCurveUnchanged) {
  const Bezier<3> c({{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 2}, {5, 1, 1}});
  Bezier<3> e = c;
  for (int i = 0; i < 5; ++i) e = e.Elevated();
  EXPECT_EQ(e.Degree(), 9);
  const double size = c.ControlBounds().Diagonal();
  for (int k = 0; k <= 40; ++k) EXPECT_LT((e.Evaluate(k / 40.0) - c.Evaluate(k / 40.0)).norm(), 1e-14 * size);
}

TEST(Bezier, HodographMatchesFiniteDifferences) {
  const Bezier<2> c(RandomPolygon(6, 2));
  const double h = 1e-6;
  for (double t : {0.1, 0.5, 0.77}) {
    const Vec2 fd = (c.Evaluate(t + h) - c.Evaluate(t - h)) / (2 * h);
    EXPECT_LT((c.Derivative(t) - fd).norm(), 1e-8);
  }
}

TEST(Bezier, ControlBoundsContainTheCurve) {
  const Bezier<2> c(RandomPolygon(9, 3));
  const auto box = c.ControlBounds();
  for (int k = 0; k <= 200; ++k) EXPECT_TRUE(box.Contains(c.Evaluate(k / 200.0), 1e-15));
}

TEST(BasisMatrix, BezierIsHermiteFromBezierTimesHermite) {
  EXPECT_TRUE((HermiteFromBezierMatrix() * HermiteBasisMatrix()).isApprox(BezierBasisMatrix(), 1e-15));
  // M_H inverts the matrix of end conditions (lecture 9.1.1).
  Mat4 cond;
  cond << 0, 1, 0, 3, 0, 1, 0, 2, 0, 1, 1, 1, 1, 1, 0, 0;
  EXPECT_TRUE((HermiteBasisMatrix() * cond).isApprox(Mat4::Identity(), 1e-15));
}

TEST(Hermite, ConversionsAgree) {
  // Given a Hermite cubic, then its Bézier form, its power form and the matrix form agree,
  // and the ends and end tangents are the geometry vectors.
  const HermiteCubic<3> h{{0, 0, 0}, {3, 1, 0}, {1, 4, 0}, {2, -2, 1}};
  const Bezier<3> b = h.ToBezier();
  const PowerCurve<3> p = h.ToPowerBasis();
  const PowerCurve<3> pb = ToPowerBasis(b);
  const Bezier<3> back = FromPowerBasis(p);
  const HermiteCubic<3> hb = HermiteCubic<3>::FromBezier(b);
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    EXPECT_LT((h.Evaluate(t) - b.Evaluate(t)).norm(), 1e-14);
    EXPECT_LT((p.Evaluate(t) - b.Evaluate(t)).norm(), 1e-14);
    EXPECT_LT((pb.Evaluate(t) - b.Evaluate(t)).norm(), 1e-14);
    EXPECT_LT((back.Evaluate(t) - b.Evaluate(t)).norm(), 1e-14);
    EXPECT_LT((h.Evaluate(t, 1) - b.Derivative(t)).norm(), 1e-13);
  }
  EXPECT_LT((h.Evaluate(0.0, 1) - h.r1).norm(), 1e-15);
  EXPECT_LT((h.Evaluate(1.0, 1) - h.r4).norm(), 1e-14);
  EXPECT_LT((hb.r1 - h.r1).norm() + (hb.r4 - h.r4).norm(), 1e-14);
  // The matrix form with M_B is the Bernstein form.
  Eigen::Matrix<double, 3, 4> g;
  for (int j = 0; j < 4; ++j) g.col(j) = b.ControlPoints()[j];
  EXPECT_LT((EvaluateCubicMatrixForm<3>(g, BezierBasisMatrix(), 0.3) - b.Evaluate(0.3)).norm(), 1e-14);
}

TEST(Bezier, BadInputIsRefused) {
  EXPECT_THROW(Bezier<2>(std::vector<Vec2>{}), InvalidInput);
  EXPECT_THROW(Bezier<2>({Vec2(0, 0), Vec2(std::nan(""), 0)}), InvalidInput);
  EXPECT_THROW(HermiteCubic<2>::FromBezier(Bezier<2>({Vec2(0, 0), Vec2(1, 0)})), InvalidInput);
  EXPECT_THROW(FromPowerBasis(PowerCurve<2>{}), InvalidInput);
  EXPECT_THROW(BernsteinBasis(-1, 0.5), InvalidInput);
}

}  // namespace
}  // namespace gestalt

namespace gestalt {
namespace {

TEST(Bezier, BernsteinFormEqualsDeCasteljau) {
  const Bezier<2> c(RandomPolygon(12, 4));
  for (int k = 0; k <= 30; ++k) EXPECT_LT((c.EvaluateBernstein(k / 30.0) - c.Evaluate(k / 30.0)).norm(), 1e-14);
}

}  // namespace
}  // namespace gestalt
