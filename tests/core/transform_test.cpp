#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "kernel/core/error.h"
#include "kernel/core/transform.h"
#include "kernel/core/transform_stack.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 RandomVec(std::mt19937& rng, double lo = -5, double hi = 5) {
  std::uniform_real_distribution<double> u(lo, hi);
  return {u(rng), u(rng), u(rng)};
}

TEST(Transform, BasicMapsMatchHandComputedValues) {
  EXPECT_TRUE(Transform::Translate({1, 2, 3}).Point({1, 1, 1}).isApprox(Vec3(2, 3, 4)));
  EXPECT_TRUE(Transform::Translate({1, 2, 3}).Vector({1, 1, 1}).isApprox(Vec3(1, 1, 1)));
  // A quarter turn about z maps x to y exactly (no 6e-17 residue).
  const Vec3 r = Transform::RotateDegrees(90, {0, 0, 1}).Point({1, 0, 0});
  EXPECT_EQ(r, Vec3(0, 1, 0));
  EXPECT_TRUE(Transform::Scale({2, 3, 4}).Point({1, 1, 1}).isApprox(Vec3(2, 3, 4)));
  EXPECT_TRUE(Transform::Mirror({0, 0, 2}).Point({1, 2, 3}).isApprox(Vec3(1, 2, -3)));
  EXPECT_TRUE(Transform::Mirror({1, 0, 0}).SwapsHandedness());
  EXPECT_FALSE(Transform::RotateDegrees(33, {1, 2, 3}).SwapsHandedness());
  // Rotation about an axis through a point keeps that point fixed.
  const Transform about = Transform::RotateAbout(0.7, {1, 2, 3}, {0, 1, 1});
  EXPECT_TRUE(about.Point({1, 2, 3}).isApprox(Vec3(1, 2, 3)));
}

TEST(Transform, InverseUndoesEveryKindOfTransform) {
  // Given random compositions of every constructor, when we apply T then T^-1, we get back p.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-kPi, kPi), scale(0.2, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    Transform t = Transform::Translate(RandomVec(rng)) * Transform::Rotate(angle(rng), RandomVec(rng, 0.1, 1)) *
                  Transform::Scale(Vec3(scale(rng), scale(rng), -scale(rng))) * Transform::Mirror(RandomVec(rng, 0.1, 1));
    const Vec3 p = RandomVec(rng);
    EXPECT_LT((t.Inverse().Point(t.Point(p)) - p).norm(), 1e-12);
    EXPECT_LT((t.Matrix() * t.InverseMatrix() - Mat4::Identity()).norm(), 1e-12);
  }
}

TEST(Transform, CompositionAppliesRightOperandFirst) {
  const Transform t = Transform::Translate({10, 0, 0});
  const Transform r = Transform::RotateDegrees(90, {0, 0, 1});
  // Rotate first, then translate: (1,0,0) -> (0,1,0) -> (10,1,0).
  EXPECT_TRUE((t * r).Point({1, 0, 0}).isApprox(Vec3(10, 1, 0)));
  // Translate first, then rotate: (1,0,0) -> (11,0,0) -> (0,11,0).
  EXPECT_TRUE((r * t).Point({1, 0, 0}).isApprox(Vec3(0, 11, 0)));
}

TEST(Transform, NormalsStayPerpendicularUnderNonUniformScale) {
  // The plane x + y = 0 has normal (1,1,0) and tangent (1,-1,0). Scale x by 4.
  const Transform s = Transform::Scale({4, 1, 1});
  const Vec3 tangent = s.Vector({1, -1, 0});
  const Vec3 normal = s.Normal({1, 1, 0});
  EXPECT_NEAR(tangent.dot(normal), 0.0, 1e-15);
  // Transforming the normal like a vector would be wrong: the test would catch that.
  EXPECT_GT(std::abs(tangent.dot(s.Vector({1, 1, 0}))), 1.0);
  // Random property: for random affine maps, normals stay perpendicular to mapped tangents.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    Mat4 m = Mat4::Identity();
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) m(i, j) = u(rng);
    if (std::abs(m.block<3, 3>(0, 0).determinant()) < 0.1) continue;
    const Transform t = Transform::FromMatrix(m);
    const Vec3 n = RandomVec(rng);
    Vec3 tan = RandomVec(rng);
    tan -= tan.dot(n) / n.squaredNorm() * n;
    EXPECT_NEAR(t.Vector(tan).dot(t.Normal(n)), 0.0, 1e-10);
  }
}

TEST(Transform, PerspectiveMatrixDividesByW) {
  Mat4 m = Mat4::Identity();
  m(3, 2) = 1.0;  // w = z + 1
  const Transform p = Transform::FromMatrix(m);
  EXPECT_TRUE(p.Point({2, 4, 1}).isApprox(Vec3(1, 2, 0.5)));
  EXPECT_FALSE(p.IsAffine());
}

TEST(Transform, BadInputIsRefusedWithAClearMessage) {
  EXPECT_THROW(Transform::Scale({1, 0, 1}), InvalidInput);
  EXPECT_THROW(Transform::Rotate(1.0, {0, 0, 0}), InvalidInput);
  EXPECT_THROW(Transform::FromMatrix(Mat4::Zero()), InvalidInput);
  Mat4 nan = Mat4::Identity();
  nan(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Transform::FromMatrix(nan), InvalidInput);
}

TEST(TransformStack, ReproducesTheExplicitProductOfTheScooterWheel) {
  // Lecture 4.3: u = M_tr_hr * M_rot_hr * M_rot_rad * M_tr_sr * M_sc_sr * P.
  const Transform trHr = Transform::Translate({3.65, 0, 0});
  const Transform rotHr = Transform::RotateDegrees(-7, {0, 0, 1});
  const Transform scWheel = Transform::Scale({0.6, 0.6, 1.2});
  TransformStack stack;
  stack.Push();
  stack.Apply(trHr);
  stack.Apply(rotHr);
  stack.Apply(scWheel);
  for (int k = 1; k <= 32; ++k) {
    stack.RotateDegrees(360.0 / 32, {0, 0, 1});  // keeps turning, as zeichneRad does
    stack.Push();
    stack.Translate({0, 0.5, 0});
    stack.Scale({0.02, 1.0, 0.02});
    const Transform expected = trHr * rotHr * scWheel * Transform::RotateDegrees(360.0 * k / 32, {0, 0, 1}) *
                               Transform::Translate({0, 0.5, 0}) * Transform::Scale({0.02, 1.0, 0.02});
    EXPECT_LT((stack.Top().Matrix() - expected.Matrix()).norm(), 1e-12) << "spoke " << k;
    stack.Pop();
  }
  stack.Pop();
  EXPECT_TRUE(stack.Top().IsIdentity());
  EXPECT_EQ(stack.Depth(), 0u);
  EXPECT_THROW(stack.Pop(), InvalidInput);
}

}  // namespace
}  // namespace gestalt
