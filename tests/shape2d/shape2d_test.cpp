// 2D shapes: booleans with exact areas, OpenSCAD's offset on squares, primitives.
#include "kernel/shape2d/shape2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGridStep = 1.0 / 65536.0;

TEST(Shape2dTest, SquareAndCircleAreas) {
  // Given OpenSCAD's square and circle, when measured, then the areas are exact polygon areas.
  EXPECT_DOUBLE_EQ(Square(Vec2(3, 2)).Area(), 6.0);
  EXPECT_DOUBLE_EQ(Square(Vec2(3, 2), true).Bounds().min.x(), -1.5);
  const Shape2d c = Circle(2.0, OpenScadFragments{.fn = 12});
  EXPECT_EQ(c.VertexCount(), 12u);
  EXPECT_NEAR(c.Area(), 0.5 * 12 * 4.0 * std::sin(2 * kPi / 12), 1e-12);
  const Shape2d t = Circle(1.0, Tolerance::Chordal(1e-3));
  const int n = int(t.VertexCount());
  EXPECT_LE(1.0 - std::cos(kPi / n), 1e-3);
  EXPECT_GT(1.0 - std::cos(kPi / (n - 1)), 1e-3);
  EXPECT_THROW(Square(Vec2(0, 1)), InvalidInput);
}

TEST(Shape2dTest, BooleansOfSquaresHaveExactAreas) {
  // Given two unit-grid squares overlapping in a 1 x 2 strip
  const Shape2d a = Square(Vec2(2, 2));
  const Shape2d b = Square(Vec2(2, 2)).Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(1, 0)});
  // then union, difference and intersection have the exact areas
  EXPECT_DOUBLE_EQ(Union(a, b).Area(), 6.0);
  EXPECT_DOUBLE_EQ(Difference(a, b).Area(), 2.0);
  EXPECT_DOUBLE_EQ(Intersection(a, b).Area(), 2.0);
  // a hole: a 4x4 minus a centred 2x2 gives one outer and one clockwise hole
  const Shape2d ring = Difference(Square(Vec2(4, 4), true), Square(Vec2(2, 2), true));
  EXPECT_DOUBLE_EQ(ring.Area(), 12.0);
  ASSERT_EQ(ring.Contours().size(), 2u);
  // disjoint intersection is empty; A - A is empty
  EXPECT_TRUE(Intersection(a, b.Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(5, 0)})).Empty());
  EXPECT_TRUE(Difference(a, a).Empty());
}

TEST(Shape2dTest, BooleansSnapTowardZeroAsOpenScad) {
  // Given holes whose corners lie 0.7 grid steps off the 2^-16 grid, on both sides of zero,
  // when subtracted, then each corner lands on the grid point toward zero, which is what
  // OpenSCAD 2021.01 does (ClipperLib::IntPoint(v * CLIPPER_SCALE) truncates; measured with
  // openscad on the same holes: x 0.3 + 0.7 step -> 19661 steps, y 1.2 + 0.7 step -> 78643).
  const double e = 0.7 * kGridStep;
  const Affine2d at1{.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(0.3 + e, 1.2 + e)};
  const Affine2d at2{.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(-1.7 - e, -1.3 - e)};
  const Shape2d holes = Union(Square(Vec2(0.5, 0.5)).Transformed(at1), Square(Vec2(0.5, 0.5)).Transformed(at2));
  const Shape2d plate = Difference(Square(Vec2(4, 4), true), holes);
  ASSERT_EQ(plate.Contours().size(), 3u);
  std::vector<Vec2> corners;
  for (const Contour2d& c : plate.Contours())
    for (const Vec2& v : c)
      if (std::fabs(v.x()) < 2 && std::fabs(v.y()) < 2) corners.push_back(v);
  ASSERT_EQ(corners.size(), 8u);
  auto towardZero = [](double v) { return std::trunc(v / kGridStep) * kGridStep; };
  for (double x : {0.3 + e, 0.8 + e, -1.7 - e, -1.2 - e})
    for (double y : {1.2 + e, 1.7 + e, -1.3 - e, -0.8 - e}) {
      if ((x > 0) != (y > 0)) continue;
      const Vec2 want(towardZero(x), towardZero(y));
      const bool found = std::any_of(corners.begin(), corners.end(), [&](const Vec2& v) { return v == want; });
      EXPECT_TRUE(found) << x << ", " << y;
    }
  // the corner openscad gave for (0.3 + 0.7 step, 1.2 + 0.7 step): (19661, 78643) steps, where
  // rounding to nearest gives (19662, 78644)
  const Vec2 measured(19661 * kGridStep, 78643 * kGridStep);
  EXPECT_TRUE(std::any_of(corners.begin(), corners.end(), [&](const Vec2& v) { return v == measured; }));
}

TEST(Shape2dTest, MirrorKeepsOrientation) {
  const Affine2d mirror{.linear = Eigen::Vector2d(-1, 1).asDiagonal(), .translation = Vec2::Zero()};
  EXPECT_DOUBLE_EQ(Square(Vec2(2, 3)).Transformed(mirror).Area(), 6.0);
}

TEST(Shape2dTest, PolygonEvenOddAndPaths) {
  // A path inside another is a hole whatever its orientation (OpenSCAD's even-odd sanitize).
  const std::vector<Vec2> pts{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}};
  EXPECT_DOUBLE_EQ(Polygon(pts, {{0, 1, 2, 3}, {4, 5, 6, 7}}).Area(), 12.0);
  EXPECT_DOUBLE_EQ(Polygon({{0, 0}, {1, 0}, {0, 1}}).Area(), 0.5);
  EXPECT_THROW(Polygon(pts, {{0, 1, 9}}), InvalidInput);
}

TEST(Shape2dTest, OffsetDeltaMitreIsExact) {
  // offset(delta) of a square a grows it to (a + 2 delta)^2 exactly (mitred corners).
  const double a = 2.0, d = 0.5;
  EXPECT_NEAR(Offset(Square(Vec2(a, a)), {.kind = OffsetOptions::Kind::kDelta, .amount = d}).Area(),
              (a + 2 * d) * (a + 2 * d), 1e-9);
  EXPECT_NEAR(Offset(Square(Vec2(a, a)), {.kind = OffsetOptions::Kind::kDelta, .amount = -d}).Area(),
              (a - 2 * d) * (a - 2 * d), 1e-9);
}

TEST(Shape2dTest, OffsetChamferCutsCornersAtDelta) {
  // Clipper's square join cuts each 90 degree corner with a line at distance delta from the
  // vertex: each cut triangle has legs delta (2 - sqrt 2), so the area is
  // (a + 2 delta)^2 - 4 * (delta (2 - sqrt 2))^2 / 2 = (a + 2d)^2 - d^2 (12 - 8 sqrt 2).
  const double a = 2.0, d = 0.5;
  const double expected = (a + 2 * d) * (a + 2 * d) - d * d * (12 - 8 * std::sqrt(2.0));
  const Shape2d s = Offset(Square(Vec2(a, a)), {.kind = OffsetOptions::Kind::kDelta, .amount = d, .chamfer = true});
  // one grid rounding per constructed vertex: error <= perimeter * half a grid step
  EXPECT_NEAR(s.Area(), expected, 4 * (a + 2 * d) * kGridStep);
  EXPECT_EQ(s.VertexCount(), 8u);
}

TEST(Shape2dTest, OffsetRoundApproachesTheAnalyticArea) {
  // offset(r) of a square: (a + 2r)^2 - (4 - pi) r^2 for true arcs. With n fragments per turn
  // (n divisible by 4), each corner is n / 4 chords of the circle of radius r, so the four
  // corners together are the regular n-gon: area a^2 + 4 a r + (n / 2) r^2 sin(2 pi / n).
  const double a = 2.0, r = 0.5;
  for (int n : {8, 16, 64}) {
    const Shape2d s = Offset(Square(Vec2(a, a)), {.kind = OffsetOptions::Kind::kRound, .amount = r,
                                                  .fragments = OpenScadFragments{.fn = double(n)}});
    const double polygonArea = a * a + 4 * a * r + 0.5 * n * r * r * std::sin(2 * kPi / n);
    EXPECT_NEAR(s.Area(), polygonArea, 4 * (a + 2 * r) * kGridStep) << n;
    const double exact = (a + 2 * r) * (a + 2 * r) - (4 - kPi) * r * r;
    // and the analytic area within the chordal sag of the arcs times their length
    EXPECT_NEAR(s.Area(), exact, 2 * kPi * r * r * (1 - std::cos(kPi / n)) + 1e-4) << n;
  }
}

TEST(Shape2dTest, HullAndMinkowski) {
  const Shape2d two = Union(Square(Vec2(1, 1)), Square(Vec2(1, 1)).Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(3, 0)}));
  EXPECT_DOUBLE_EQ(ConvexHull2d(two).Area(), 4.0);
  EXPECT_DOUBLE_EQ(MinkowskiConvex2d(Square(Vec2(1, 1)), Square(Vec2(2, 1))).Area(), 6.0);
}

TEST(Shape2dTest, BadInputIsRefused) {
  EXPECT_THROW(Union(Shape2d({{{0, 0}, {1e300, 0}, {0, 1}}}), Square(Vec2(1, 1))), InvalidInput);
  EXPECT_THROW(Offset(Square(Vec2(1, 1)), {.amount = std::nan("")}), InvalidInput);
}

}  // namespace
}  // namespace gestalt
