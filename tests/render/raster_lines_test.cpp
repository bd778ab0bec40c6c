// Lines into an Image (3.4): coverage, width, dashes; polygon fill.
#include <gtest/gtest.h>

#include <cmath>

#include "render/raster_lines.h"

namespace gestalt {
namespace {

double Ink(const Image& image) {
  double sum = 0;
  for (int y = 0; y < image.Height(); ++y)
    for (int x = 0; x < image.Width(); ++x) sum += image.At(x, y).a;
  return sum;
}

TEST(RasterLines, AxisParallelLineCoversExactlyItsRectangle) {
  Image image(64, 64);
  DrawLine(image, {10, 20.5}, {30, 20.5}, {});
  for (int x = 0; x < 64; ++x) {
    EXPECT_FLOAT_EQ(image.At(x, 20).a, (x >= 10 && x < 30) ? 1.0f : 0.0f) << x;
    EXPECT_FLOAT_EQ(image.At(x, 19).a, 0.0f);
    EXPECT_FLOAT_EQ(image.At(x, 21).a, 0.0f);
  }
  // half way between rows: two rows at half coverage
  Image split(64, 64);
  DrawLine(split, {10, 20}, {30, 20}, {});
  EXPECT_FLOAT_EQ(split.At(15, 19).a, 0.5f);
  EXPECT_FLOAT_EQ(split.At(15, 20).a, 0.5f);
}

TEST(RasterLines, InkIsLengthTimesWidthAtAnySlope) {
  for (double width : {1.0, 2.5, 4.0}) {
    for (double angle : {0.1, 0.5, 0.785398, 1.2}) {
      Image image(200, 200);
      const Vec2 a(30, 30), b = a + 120 * Vec2(std::cos(angle), std::sin(angle));
      DrawLine(image, a, b, {.width = width});
      EXPECT_NEAR(Ink(image), 120 * width, 0.04 * 120 * width) << width << " " << angle;
    }
  }
}

TEST(RasterLines, DashesHaveTheirLengthIndependentOfTheSlope) {
  // 3.4.2 approach 2: dash lengths are measured along the line
  const auto dashes = SplitDashes({{0, 0}, {60, 80}}, {10, 5}, 0);
  ASSERT_EQ(dashes.size(), 7u);  // 100 px: 6 full periods (90) and a 10 px dash
  for (const auto& d : dashes) EXPECT_NEAR((d.back() - d.front()).norm(), 10, 1e-9);
  // the pattern runs on across a vertex: a dash may bend around the corner
  const auto bent = SplitDashes({{0, 0}, {7, 0}, {7, 20}}, {10, 5}, 0);
  ASSERT_GE(bent.size(), 2u);
  EXPECT_EQ(bent[0].size(), 3u);
  EXPECT_NEAR((bent[1].front() - Vec2(7, 8)).norm(), 0, 1e-12);
  // an offset shifts the pattern
  const auto shifted = SplitDashes({{0, 0}, {30, 0}}, {10, 5}, 12);
  EXPECT_NEAR(shifted[0].front().x(), 3, 1e-12);
  // ink of a dashed line: two thirds of the solid one
  Image image(200, 60);
  DrawLine(image, {20, 30.5}, {170, 30.5}, {.width = 2, .dashes = {10, 5}});
  EXPECT_NEAR(Ink(image), 2 * 100, 2);
  // round caps draw zero-length dashes as dots
  Image dots(100, 20);
  DrawLine(dots, {10, 10}, {90, 10}, {.width = 3, .dashes = {0, 10}, .roundCaps = true});
  EXPECT_GT(dots.At(10, 9).a, 0.5f);
  EXPECT_FLOAT_EQ(dots.At(15, 9).a, 0.0f);
}

TEST(RasterLines, PolylineJoinsAreBlendedOnce) {
  Image image(64, 64);
  DrawPolyline(image, {{10, 10}, {40, 10}, {40, 40}}, {.color = {1, 0, 0, 0.5}, .width = 3, .roundCaps = true});
  EXPECT_NEAR(image.At(40, 10).a, 0.5, 1e-6);  // the corner pixel, covered by both segments
  EXPECT_NEAR(image.At(25, 10).a, 0.5, 1e-6);
}

TEST(RasterLines, PolygonsSharingAnEdgeFillEachPixelOnce) {
  // Two triangles making the quad (3.2, 4.7) (50.1, 9.9) (44.4, 51.3) (6.6, 40.5)
  const Vec2 a(3.2, 4.7), b(50.1, 9.9), c(44.4, 51.3), d(6.6, 40.5);
  Image one(64, 64), two(64, 64), both(64, 64);
  FillPolygon(one, {{a, b, c}}, {1, 1, 1, 1});
  FillPolygon(two, {{a, c, d}}, {1, 1, 1, 1});
  FillPolygon(both, {{a, b, c, d}}, {1, 1, 1, 1});
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float s = one.At(x, y).a + two.At(x, y).a;
      EXPECT_LE(s, 1.0f);
      EXPECT_EQ(s, both.At(x, y).a) << x << "," << y;
    }
  // a ring with a hole (even-odd)
  Image ring(40, 40);
  FillPolygon(ring, {{{5, 5}, {35, 5}, {35, 35}, {5, 35}}, {{15, 15}, {25, 15}, {25, 25}, {15, 25}}}, {0, 0, 0, 1});
  EXPECT_EQ(Ink(ring), 30 * 30 - 10 * 10);
}

}  // namespace
}  // namespace gestalt
