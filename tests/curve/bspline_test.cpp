#include <gtest/gtest.h>

#include <random>

#include "kernel/core/error.h"
#include "kernel/curve/basis_matrix.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/knot_vector.h"
#include "kernel/curve/uniform_bspline.h"

namespace gestalt {
namespace {

std::vector<Vec3> RandomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  std::vector<Vec3> p(static_cast<std::size_t>(n));
  for (auto& q : p) q = Vec3(d(rng), d(rng), d(rng));
  return p;
}

// A degree-3 curve with a non-uniform knot vector and a double interior knot.
BSpline<3> Sample() {
  return BSpline<3>(3, RandomPoints(8, 7), {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1});
}

TEST(KnotVector, CoxDeBoorPartitionOfUnityAndNonNegative) {
  const std::vector<double> u = {0, 0, 0, 0.1, 0.4, 0.4, 0.7, 1, 1, 1};
  const int p = 2;  // 7 control points
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    const int span = FindSpan(u, p, t);
    const auto n = BasisFunctions(u, p, span, t);
    double sum = 0.0;
    for (int j = 0; j <= p; ++j) {
      EXPECT_GE(n[j], 0.0);
      EXPECT_NEAR(n[j], BasisFunction(u, p, span - p + j, t), 1e-15);  // the lecture's recursion agrees
      sum += n[j];
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    double all = 0.0;
    for (int i = 0; i < 7; ++i) all += BasisFunction(u, p, i, t);
    EXPECT_NEAR(all, 1.0, 1e-15);
  }
}

TEST(BSpline, DeBoorEqualsTheBasisSum) {
  const BSpline<3> c = Sample();
  for (int k = 0; k <= 50; ++k) {
    const double t = k / 50.0;
    Vec3 s = Vec3::Zero();
    for (int i = 0; i < 8; ++i) s += BasisFunction(c.Knots(), 3, i, t) * c.ControlPoints()[i];
    EXPECT_LT((c.Evaluate(t) - s).norm(), 1e-14);
  }
  // A clamped curve interpolates its end points.
  EXPECT_EQ(c.Evaluate(0.0), c.ControlPoints().front());
  EXPECT_LT((c.Evaluate(1.0) - c.ControlPoints().back()).norm(), 1e-15);
}

TEST(BSpline, KnotInsertionLeavesTheCurveUnchanged) {
  const BSpline<3> c = Sample();
  BSpline<3> r = c.InsertKnot(0.33).InsertKnot(0.5).InsertKnot(0.9, 2).InsertKnot(0.0001);
  EXPECT_EQ(r.ControlPoints().size(), c.ControlPoints().size() + 5);
  const double size = c.ControlBounds().Diagonal();
  for (int k = 0; k <= 200; ++k) {
    const double t = k / 200.0;
    EXPECT_LT((r.Evaluate(t) - c.Evaluate(t)).norm(), 1e-14 * size) << t;
  }
  EXPECT_THROW(c.InsertKnot(0.5, 3), InvalidInput);  // multiplicity 5 > p+1
  EXPECT_THROW(c.InsertKnot(1.5), InvalidInput);
}

TEST(BSpline, BezierPiecesReproduceTheCurve) {
  const BSpline<3> c = Sample();
  const auto pieces = c.BezierPieces();
  ASSERT_EQ(pieces.size(), 4u);  // spans [0,.2] [.2,.5] [.5,.9] [.9,1]
  for (const auto& piece : pieces) {
    for (int k = 0; k <= 10; ++k) {
      const double s = k / 10.0;
      EXPECT_LT((piece.bezier.Evaluate(s) - c.Evaluate(piece.u0 + (piece.u1 - piece.u0) * s)).norm(), 1e-14);
    }
  }
  // An unclamped uniform curve decomposes on its domain too.
  const BSpline<3> open(3, RandomPoints(6, 8), UniformKnots(6, 3));
  for (const auto& piece : open.BezierPieces()) {
    EXPECT_LT((piece.bezier.Evaluate(0.5) - open.Evaluate(0.5 * (piece.u0 + piece.u1))).norm(), 1e-14);
  }
}

TEST(BSpline, DerivativesMatchFiniteDifferencesAndAreC2AtSimpleKnots) {
  const BSpline<3> c = Sample();
  const double h = 1e-6;
  for (double t : {0.1, 0.3, 0.7, 0.95}) {
    const Vec3 fd = (c.Evaluate(t + h) - c.Evaluate(t - h)) / (2 * h);
    EXPECT_LT((c.Derivative(t) - fd).norm(), 1e-7);
  }
  // Given the simple knots 0.2 and 0.9, C'' is continuous there (cubic: C^{p−1}); at the double
  // knot 0.5 C' is continuous and C'' jumps (C^{p−2}).
  const BSpline<3> d1 = c.DerivativeCurve();
  const BSpline<3> d2 = d1.DerivativeCurve();
  const auto pieces2 = d2.BezierPieces();
  const auto pieces1 = d1.BezierPieces();
  auto jump = [](const std::vector<BSpline<3>::Piece>& ps, double u) {
    for (std::size_t i = 0; i + 1 < ps.size(); ++i) {
      if (ps[i].u1 == u) return (ps[i].bezier.Evaluate(1.0) - ps[i + 1].bezier.Evaluate(0.0)).norm();
    }
    return -1.0;
  };
  EXPECT_LT(jump(pieces2, 0.2), 1e-12);
  EXPECT_LT(jump(pieces2, 0.9), 1e-12);
  EXPECT_LT(jump(pieces1, 0.5), 1e-12);
  EXPECT_GT(jump(pieces2, 0.5), 1e-3);
}

TEST(BSpline, PeriodicCurveIsClosedAndC2AtTheSeam) {
  const BSpline<2> c = BSpline<2>::Periodic(3, {{0, 0}, {2, 0}, {3, 2}, {1, 3}, {-1, 1}});
  const auto [a, b] = c.Domain();
  EXPECT_EQ(a, 0.0);
  EXPECT_EQ(b, 5.0);
  EXPECT_LT((c.Evaluate(a) - c.Evaluate(b)).norm(), 1e-14);
  for (int k = 1; k <= 2; ++k) EXPECT_LT((c.Derivative(a, k) - c.Derivative(b, k)).norm(), 1e-12);
}

TEST(UniformCubicBSpline, MatrixFormEqualsDeBoorAndSubdivisionReproduces) {
  const auto pts = RandomPoints(7, 9);
  const UniformCubicBSpline<3> u(pts);
  const BSpline<3> g = u.ToBSpline();
  const UniformCubicBSpline<3> fine = u.Subdivided();
  EXPECT_EQ(fine.SegmentCount(), 2 * u.SegmentCount());
  for (int k = 0; k <= 80; ++k) {
    const double t = u.SegmentCount() * k / 80.0;
    EXPECT_LT((u.Evaluate(t) - g.Evaluate(t)).norm(), 1e-14);
    EXPECT_LT((fine.Evaluate(2 * t) - u.Evaluate(t)).norm(), 1e-14);
  }
  // The lecture's C² argument (theorem 9.4): joins agree in value, first and second derivative.
  for (int i = 1; i < u.SegmentCount(); ++i) {
    for (int d = 0; d <= 2; ++d) {
      Eigen::Matrix<double, 3, 4> gl, gr;
      for (int j = 0; j < 4; ++j) {
        gl.col(j) = pts[i - 1 + j];
        gr.col(j) = pts[i + j];
      }
      const Vec3 left = EvaluateCubicMatrixForm<3>(gl, UniformBSplineBasisMatrix(), 1.0, d);
      const Vec3 right = EvaluateCubicMatrixForm<3>(gr, UniformBSplineBasisMatrix(), 0.0, d);
      EXPECT_LT((left - right).norm(), 1e-14);
    }
  }
  // Remark 9.7's five points on one segment: the curve at t = 1/2 is the middle point's image.
  const auto five = UniformCubicBSpline<3>::SubdivideSegment(pts[0], pts[1], pts[2], pts[3]);
  const UniformCubicBSpline<3> halves(std::vector<Vec3>(five.begin(), five.end()));
  EXPECT_LT((halves.Evaluate(1.0) - u.Evaluate(0.5)).norm(), 1e-14);
  EXPECT_THROW(UniformCubicBSpline<3>(RandomPoints(3, 1)), InvalidInput);
}

TEST(BSpline, BadInputIsRefused) {
  const auto p = RandomPoints(5, 3);
  EXPECT_THROW(BSpline<3>(3, {}, {0, 1}), InvalidInput);                           // empty polygon
  EXPECT_THROW(BSpline<3>(3, p, {0, 0, 0, 0, 1, 1, 1, 1}), InvalidInput);          // wrong knot count
  EXPECT_THROW(BSpline<3>(3, p, {0, 0, 0, 0, 0, 1, 1, 1, 1}), InvalidInput);       // multiplicity > p+1
  EXPECT_THROW(BSpline<3>(2, RandomPoints(2, 3), {0, 0, 0, 1, 1}), InvalidInput);  // too few points
  try {
    BSpline<3>(3, p, {0, 0, 0, 0, 0.6, 0.5, 1, 1, 1});
    FAIL() << "a decreasing knot vector was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("knot 5"), std::string::npos) << e.what();
  }
  const BSpline<3> c = BSpline<3>::Clamped(3, p);
  EXPECT_THROW(c.Evaluate(1.0000001), InvalidInput);
  EXPECT_THROW(c.Evaluate(std::nan("")), InvalidInput);
}

}  // namespace
}  // namespace gestalt
