// Hard case: knot vectors with interior multiplicity p and p+1, end multiplicity p+1,
// evaluation at the end parameter and exactly at repeated knots, zero-length spans, and a
// knot vector that is not non-decreasing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernel/core/error.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/knot_vector.h"

namespace gestalt {
namespace {

std::vector<Vec2> Points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec2> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = Vec2(d(rng), d(rng));
  return p;
}

TEST(HardCurveKnots, InteriorMultiplicityPPassesThroughAControlPoint) {
  // Given p = 3 and the knot 0.5 three times, then the curve is C⁰ there and passes exactly
  // through the control point whose basis function peaks at 0.5 (index 3).
  const std::vector<double> u = {0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1};
  const auto p = Points(7, 1);
  const BSpline<2> c(3, p, u);
  EXPECT_LT((c.Evaluate(0.5) - p[3]).norm(), 1e-15);
  EXPECT_LT((c.Evaluate(std::nextafter(0.5, 0.0)) - p[3]).norm(), 1e-14);  // left limit
  EXPECT_EQ(BasisFunction(u, 3, 3, 0.5), 1.0);
  EXPECT_EQ(c.BezierPieces().size(), 2u);
  const BSpline<2> more = c.InsertKnot(0.5);  // to p+1: unchanged curve
  for (int k = 0; k <= 20; ++k) EXPECT_LT((more.Evaluate(k / 20.0) - c.Evaluate(k / 20.0)).norm(), 1e-14);
}

TEST(HardCurveKnots, InteriorMultiplicityPPlusOneIsADiscontinuity) {
  // Given the knot 0.5 four times (p + 1), then the curve splits into two independent pieces:
  // at exactly 0.5 it takes the right piece's start (right-continuous), the left limit is the
  // left piece's end; between them lies a zero-length span that is never selected.
  const std::vector<double> u = {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1};
  const auto p = Points(8, 2);
  const BSpline<2> c(3, p, u);
  EXPECT_EQ(c.Evaluate(0.5), p[4]);
  EXPECT_LT((c.Evaluate(std::nextafter(0.5, 0.0)) - p[3]).norm(), 1e-14);
  EXPECT_EQ(FindSpan(u, 3, 0.5), 7);
  EXPECT_EQ(FindSpan(u, 3, std::nextafter(0.5, 0.0)), 3);
  const auto pieces = c.BezierPieces();
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].bezier.ControlPoints().back(), p[3]);
  EXPECT_EQ(pieces[1].bezier.ControlPoints().front(), p[4]);
  // Partition of unity holds exactly at the repeated knot and next to it.
  for (double t : {0.5, std::nextafter(0.5, 0.0), std::nextafter(0.5, 1.0)}) {
    double s = 0.0;
    for (int i = 0; i < 8; ++i) s += BasisFunction(u, 3, i, t);
    EXPECT_NEAR(s, 1.0, 1e-15);
  }
  // The derivative curve has knots of multiplicity p+1 for degree p−1: still evaluates.
  EXPECT_TRUE(c.Derivative(0.5).allFinite());
  EXPECT_TRUE(c.Derivative(0.25, 3).allFinite());
}

TEST(HardCurveKnots, EndParameterAndEndMultiplicity) {
  // Clamped (end multiplicity p+1): the end value is the last control point exactly and the
  // end derivative is p (P_n − P_{n−1}) / (U_{n+1} − U_n).
  const auto p = Points(6, 3);
  const std::vector<double> u = {0, 0, 0, 0, 0.3, 0.6, 2, 2, 2, 2};
  const BSpline<2> c(3, p, u);
  EXPECT_EQ(c.Evaluate(2.0), p[5]);
  EXPECT_LT((c.Derivative(2.0) - 3.0 * (p[5] - p[4]) / (2.0 - 0.6)).norm(), 1e-13);
  // Unclamped uniform: the end belongs to the last span, continuous from the left.
  const BSpline<2> open(3, p, UniformKnots(6, 3));
  const double b = open.Domain().second;
  EXPECT_EQ(b, 6.0);
  EXPECT_LT((open.Evaluate(b) - open.Evaluate(std::nextafter(b, 0.0))).norm(), 1e-14);
  EXPECT_LT((open.Evaluate(b) - (p[3] + 4.0 * p[4] + p[5]) / 6.0).norm(), 1e-15);  // lecture 9.1.3, C⁰ at a join
  EXPECT_THROW(open.Evaluate(std::nextafter(b, 10.0)), InvalidInput);
  // Inserting the end knot of an unclamped curve (global Boehm form) keeps the curve.
  const BSpline<2> ins = open.InsertKnot(b, 2).InsertKnot(3.0, 3);
  for (int k = 0; k <= 30; ++k) {
    const double t = 3.0 + 3.0 * k / 30.0;
    EXPECT_LT((ins.Evaluate(t) - open.Evaluate(t)).norm(), 1e-14);
  }
}

TEST(HardCurveKnots, ZeroLengthSpansEverywhere) {
  // Many repeated knots (zero-length spans) of multiplicity up to p: evaluation at every knot
  // value is finite, partition of unity holds, Bézier pieces reproduce the curve.
  const int p = 4;
  const std::vector<double> u = {0, 0, 0, 0, 0, 0.1, 0.1, 0.1, 0.1, 0.2, 0.2, 0.7, 0.7, 0.7, 1, 1, 1, 1, 1};
  const auto pts = Points(static_cast<int>(u.size()) - p - 1, 4);
  const BSpline<2> c(p, pts, u);
  for (double t : u) {
    double s = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double n = BasisFunction(u, p, static_cast<int>(i), t);
      EXPECT_GE(n, 0.0);
      s += n;
    }
    EXPECT_NEAR(s, 1.0, 1e-15);
    EXPECT_TRUE(c.Evaluate(t).allFinite());
  }
  for (const auto& piece : c.BezierPieces()) {
    EXPECT_LT(piece.u0, piece.u1);
    EXPECT_LT((piece.bezier.Evaluate(0.3) - c.Evaluate(piece.u0 + 0.3 * (piece.u1 - piece.u0))).norm(), 1e-14);
  }
}

TEST(HardCurveKnots, DecreasingKnotVectorIsRefusedNamingTheIndex) {
  const auto p = Points(5, 5);
  try {
    BSpline<2>(2, p, {0, 0, 0, 0.5, 0.4, 1, 1, 1});
    FAIL();
  } catch (const InvalidInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("not non-decreasing"), std::string::npos) << m;
    EXPECT_NE(m.find("knot 4"), std::string::npos) << m;
  }
  EXPECT_THROW(BSpline<2>(2, p, {0, 0, 0, 0.5, std::nan(""), 1, 1, 1}), InvalidInput);
  EXPECT_THROW(BSpline<2>(2, p, {1, 1, 1, 1, 1, 1, 1, 1}), InvalidInput);  // empty domain
}

}  // namespace
}  // namespace gestalt
