// Extrusions: closed valid solids with exact or derived volumes.
#include "kernel/shape2d/extrude.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectValid(const Solid& s) {
  ASSERT_FALSE(s.Empty());
  EXPECT_TRUE(Validate(s.ToMesh()).ValidSolid());
}

TEST(LinearExtrudeTest, PrismAndFrustumVolumesAreExact) {
  // Given a square with a square hole, extruded: volume = area * height.
  const Shape2d ring = Difference(Square(Vec2(4, 4), true), Square(Vec2(2, 2), true));
  const Solid prism = LinearExtrude(ring, {.height = 3.0});
  ExpectValid(prism);
  EXPECT_NEAR(prism.Volume(), 36.0, 1e-12);
  // centred
  EXPECT_DOUBLE_EQ(LinearExtrude(ring, {.height = 3.0, .center = true}).Bounds().min.z(), -1.5);
  // Scaled by s about the origin, a frustum: h a^2 (1 + s + s^2) / 3 (planar sides).
  const double a = 2.0, h = 5.0, s = 0.5;
  const Solid frustum = LinearExtrude(Square(Vec2(a, a)), {.height = h, .scale = Vec2(s, s)});
  ExpectValid(frustum);
  EXPECT_NEAR(frustum.Volume(), h * a * a * (1 + s + s * s) / 3, 1e-12);
  // Scaled to a point: a pyramid, h a^2 / 3.
  const Solid pyramid = LinearExtrude(Square(Vec2(a, a), true), {.height = h, .scale = Vec2(0, 0)});
  ExpectValid(pyramid);
  EXPECT_NEAR(pyramid.Volume(), h * a * a / 3, 1e-12);
}

TEST(LinearExtrudeTest, TwistedSquarePrismVolumeFollowsItsTriangles) {
  // A centred square of side a twisted by theta over n slices. Per slice the top turns by
  // phi = theta / n; OpenSCAD splits each side quad along its shorter diagonal (bottom vertex
  // i to top vertex i + 1 for positive twist), and summing the tetrahedra from the axis gives
  // per slice (a^2 dh / 3)(2 + cos phi + sin phi), so V(n) = (a^2 h / 3)(2 + cos phi + sin phi):
  // more than the untwisted a^2 h, which it reaches only as n -> infinity (the other diagonal
  // would give 2 + cos phi - sin phi, less; openscad's STL has the former).
  const double a = 2.0, h = 4.0, theta = 90.0;
  for (int n : {1, 3, 10, 100}) {
    const Solid s = LinearExtrude(Square(Vec2(a, a), true), {.height = h, .twist = theta, .slices = n});
    ExpectValid(s);
    const double phi = theta / n * kPi / 180;
    EXPECT_NEAR(s.Volume(), a * a * h / 3 * (2 + std::cos(phi) + std::sin(phi)), 1e-9) << n;
  }
}

TEST(LinearExtrudeTest, SliceRule) {
  const Shape2d sq = Square(Vec2(10, 10), true);
  // No twist, uniform scale: one slice; $fn with twist: ceil(twist / 360 * fn).
  EXPECT_EQ(LinearExtrudeSlices(sq, {.height = 10}), 1);
  EXPECT_EQ(LinearExtrudeSlices(sq, {.height = 10, .twist = 180, .fragments = {.fn = 10}}), 5);
  // $fa 12: ceil(360 / 12) = 30 unless the helix / $fs gives fewer (here 23: the corner's helix
  // is 45.5 long); minimum ceil(twist / 120). The counts below are what openscad 2021.01 makes
  // (distinct z levels of its STL minus one).
  EXPECT_EQ(LinearExtrudeSlices(sq, {.height = 10, .twist = 360}), 23);
  EXPECT_EQ(LinearExtrudeSlices(sq, {.height = 10, .twist = 100, .scale = Vec2(0.5, 0.8)}), 8);
  EXPECT_EQ(LinearExtrudeSlices(sq, {.height = 10, .scale = Vec2(0.5, 0.8)}), 6);
  EXPECT_EQ(LinearExtrudeSlices(Square(Vec2(0.01, 0.01), true), {.height = 0.01, .twist = 360}), 3);
  EXPECT_EQ(LinearExtrudeSlices(sq, {.height = 10, .slices = 7}), 7);
}

TEST(RotateExtrudeTest, TorusOfASquareHasPappusVolumeOfItsPolygon) {
  // A square [1, 2] x [0, 1] swept a full turn in n fragments: the solid is the union of n
  // prisms whose cross-section is the square; its volume is the polygonal Pappus value
  // V = (n / 2) sin(2 pi / n) (r2^2 - r1^2) * height.
  const Shape2d sq = Square(Vec2(1, 1)).Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(1, 0)});
  for (int n : {5, 12, 30}) {
    const Solid s = RotateExtrude(sq, {.fragments = {.fn = double(n)}});
    ExpectValid(s);
    EXPECT_NEAR(s.Volume(), 0.5 * n * std::sin(2 * kPi / n) * (4.0 - 1.0), 1e-12) << n;
  }
  // A profile touching the axis: a cylinder r = 2, h = 1 with n sides.
  const Solid cyl = RotateExtrude(Square(Vec2(2, 1)), {.fragments = {.fn = 16}});
  ExpectValid(cyl);
  EXPECT_NEAR(cyl.Volume(), 0.5 * 16 * std::sin(2 * kPi / 16) * 4.0, 1e-12);
  // A partial sweep of 90 degrees: a quarter, with caps.
  const Solid quarter = RotateExtrude(sq, {.angle = 90, .fragments = {.fn = 40}});
  ExpectValid(quarter);
  const int f = RotateExtrudeFragments(sq, {.angle = 90, .fragments = {.fn = 40}});
  EXPECT_EQ(f, 10);
  EXPECT_NEAR(quarter.Volume(), 0.5 * f * std::sin(kPi / 2 / f) * 3.0, 1e-12);
  // Profiles on the negative side work too (mirrored, same volume).
  const Shape2d neg = sq.Transformed({.linear = Eigen::Vector2d(-1, 1).asDiagonal(), .translation = Vec2::Zero()});
  EXPECT_NEAR(RotateExtrude(neg, {.fragments = {.fn = 12}}).Volume(), 0.5 * 12 * std::sin(2 * kPi / 12) * 3.0, 1e-12);
}

TEST(RotateExtrudeTest, FragmentRuleAndErrors) {
  const Shape2d sq = Square(Vec2(1, 1)).Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(9, 0)});
  // $fa 12, $fs 2, r = 10: min(30, 31.4) = 30; half a turn: 15.
  EXPECT_EQ(RotateExtrudeFragments(sq, {}), 30);
  EXPECT_EQ(RotateExtrudeFragments(sq, {.angle = 180}), 15);
  // The profile crossing the axis is refused, saying so.
  try {
    RotateExtrude(Square(Vec2(2, 2), true), {});
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("crosses the axis"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RotateExtrude(sq, {.angle = 0}), InvalidInput);
  EXPECT_THROW(LinearExtrude(sq, {.height = -1}), InvalidInput);
}

TEST(RotateExtrudeTest, ToleranceBoundsTheChords) {
  const Shape2d sq = Square(Vec2(1, 1)).Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(9, 0)});
  const int n = RotateExtrudeFragments(sq, {.chordal = 1e-3});
  EXPECT_LE(10.0 * (1 - std::cos(kPi / n)), 1e-3);
  EXPECT_GT(10.0 * (1 - std::cos(kPi / (n - 1))), 1e-3);
}

}  // namespace
TEST(LinearExtrudeTest, UnionOfQuadsSharingAnEdgeExtrudesToAValidSolid) {
  // Given two quads of OpenSCAD's example020 spring that share an edge, united.
  const Shape2d a = Polygon({{84.5829, 64.9027}, {74.0878, 56.8496}, {51.2201, 76.6563}, {59.8939, 89.6376}});
  const Shape2d b = Polygon({{59.8939, 89.6376}, {51.2201, 76.6563}, {23.6405, 88.2274}, {28.1233, 104.958}});
  const Shape2d u = Union(a, b);
  // (Clipper 6.4 returned two contours running along the shared edge, each with a new vertex
  // on it; extruded, they made an inner wall.)
  ASSERT_EQ(u.Contours().size(), 1u);
  // When extruded, then the result is a valid solid with the union's area times the height.
  const Solid s = LinearExtrude(u, {.height = 10.0});
  ExpectValid(s);
  EXPECT_NEAR(s.Volume(), 10.0 * u.Area(), 1e-9 * s.Volume());
}

}  // namespace gestalt
