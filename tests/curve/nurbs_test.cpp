#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "kernel/curve/conic.h"
#include "kernel/curve/nurbs.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Nurbs, QuarterCircleAt45Degrees) {
  // Given the quarter circle (1,0), (1,1), (0,1) with weights 1, √2/2, 1, then C(1/2) is
  // (√2/2, √2/2) and the tangent there is perpendicular to the radius.
  const Nurbs<2> q(2, {{1, 0}, {1, 1}, {0, 1}}, {1.0, std::sqrt(0.5), 1.0}, {0, 0, 0, 1, 1, 1});
  EXPECT_LT((q.Evaluate(0.5) - Vec2(std::sqrt(0.5), std::sqrt(0.5))).norm(), 4e-16);  // two ulps
  EXPECT_LT(std::abs(q.Derivative(0.5).dot(q.Evaluate(0.5))), 1e-15);
  const Nurbs<2> arc = CircularArc({0, 0}, 1.0, 0.0, kPi / 2);
  EXPECT_LT((arc.Evaluate(0.5) - Vec2(std::sqrt(0.5), std::sqrt(0.5))).norm(), 1e-15);
}

TEST(Nurbs, CircleArcAndEllipseLieOnTheirConics) {
  const Nurbs<2> c = Circle({1, -2}, 3.0);
  EXPECT_EQ(c.Degree(), 2);
  EXPECT_LT((c.Evaluate(0.0) - c.Evaluate(1.0)).norm(), 1e-15);  // closed
  EXPECT_LT((c.Evaluate(0.25) - Vec2(1, 1)).norm(), 1e-14);        // quarter turn
  const Nurbs<2> arc = CircularArc({0, 0}, 2.0, 0.3, 2.5);  // 126°: two pieces
  EXPECT_LT((arc.Evaluate(0.0) - 2.0 * Vec2(std::cos(0.3), std::sin(0.3))).norm(), 1e-15);
  EXPECT_LT((arc.Evaluate(1.0) - 2.0 * Vec2(std::cos(2.5), std::sin(2.5))).norm(), 1e-15);
  const Nurbs<3> e = Ellipse<3>({0, 0, 1}, {3, 0, 0}, {0, 0.5, 0.5});  // tilted in 3D
  for (int k = 0; k <= 100; ++k) {
    const double u = k / 100.0;
    EXPECT_NEAR((arc.Evaluate(u)).norm(), 2.0, 2e-15);
    // Coordinates in the (u, v) frame satisfy x² + y² = 1.
    const Vec3 p = e.Evaluate(u) - Vec3(0, 0, 1);
    const double x = p.x() / 3.0, y = p.y() / 0.5;
    EXPECT_NEAR(x * x + y * y, 1.0, 1e-14);
    EXPECT_NEAR(p.y(), p.z(), 1e-15);
  }
}

TEST(Nurbs, ProjectiveInvariance) {
  // Given a 3D NURBS arc and a perspective projection P (eye at the origin looking down −z,
  // w' = −z), then the curve of the transformed homogeneous control points is the projection
  // of the curve, point by point at the same parameter.
  const Nurbs<3> c = EllipticalArc<3>({0.3, -0.2, -5.0}, {1.5, 0, 0.4}, {0, 1.2, -0.3}, 0.0, 1.5 * kPi);
  Mat4 persp = Mat4::Zero();
  persp(0, 0) = 1.0;
  persp(1, 1) = 1.0;
  persp(2, 2) = -1.2;
  persp(2, 3) = -2.2;
  persp(3, 2) = -1.0;
  const Nurbs<3> projected = c.ProjectivelyTransformed(persp);
  for (int k = 0; k <= 100; ++k) {
    const double u = k / 100.0;
    Vec4 h;
    h << c.Evaluate(u), 1.0;
    const Vec4 img = persp * h;
    const Vec3 expect = img.head<3>() / img[3];
    EXPECT_LT((projected.Evaluate(u) - expect).norm(), 1e-14 * (1.0 + expect.norm())) << u;
  }
  // A map sending a control point behind the eye is refused.
  Mat4 flip = Mat4::Identity();
  flip(3, 3) = -1.0;
  EXPECT_THROW(c.ProjectivelyTransformed(flip), GeometryError);
}

TEST(Nurbs, DerivativesAndKnotInsertion) {
  const Nurbs<2> c(3, {{0, 0}, {1, 2}, {2, -1}, {3, 1}, {4, 0}}, {1.0, 2.0, 0.5, 3.0, 1.0},
                   {0, 0, 0, 0, 0.4, 1, 1, 1, 1});
  const double h = 1e-5;
  for (double t : {0.1, 0.3, 0.6, 0.9}) {
    const Vec2 fd1 = (c.Evaluate(t + h) - c.Evaluate(t - h)) / (2 * h);
    const Vec2 fd2 = (c.Evaluate(t + h) - 2.0 * c.Evaluate(t) + c.Evaluate(t - h)) / (h * h);
    EXPECT_LT((c.Derivative(t) - fd1).norm(), 1e-6 * c.Derivative(t).norm());
    EXPECT_LT((c.Derivative(t, 2) - fd2).norm(), 1e-4 * (1.0 + c.Derivative(t, 2).norm()));
  }
  const Nurbs<2> r = c.InsertKnot(0.7, 2).InsertKnot(0.4);
  for (int k = 0; k <= 50; ++k) EXPECT_LT((r.Evaluate(k / 50.0) - c.Evaluate(k / 50.0)).norm(), 1e-14 * 4.0);
}

TEST(Nurbs, BadWeightsAreRefused) {
  const std::vector<Vec2> p = {{0, 0}, {1, 1}, {2, 0}};
  const std::vector<double> k = {0, 0, 0, 1, 1, 1};
  EXPECT_THROW(Nurbs<2>(2, p, {1.0, 0.0, 1.0}, k), InvalidInput);
  EXPECT_THROW(Nurbs<2>(2, p, {1.0, -2.0, 1.0}, k), InvalidInput);
  EXPECT_THROW(Nurbs<2>(2, p, {1.0, std::nan(""), 1.0}, k), InvalidInput);
  EXPECT_THROW(Nurbs<2>(2, p, {1.0, 1.0}, k), InvalidInput);
  EXPECT_THROW(Nurbs<2>(2, p, {1.0, 1.0, 1.0}, {0, 0, 1, 1, 1}), InvalidInput);
  EXPECT_THROW(Circle({0, 0}, 0.0), InvalidInput);
  EXPECT_THROW(CircularArc({0, 0}, 1.0, 1.0, 0.5), InvalidInput);
}

}  // namespace
}  // namespace gestalt
