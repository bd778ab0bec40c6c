// Colour models (7.1.5): HSV and HLS against hand values and as inverses of each other.
#include <gtest/gtest.h>

#include <random>

#include "kernel/core/error.h"
#include "render/color_model.h"

namespace gestalt {
namespace {

void ExpectColor(const Color& c, double r, double g, double b) {
  EXPECT_NEAR(c.r, r, 1e-6);
  EXPECT_NEAR(c.g, g, 1e-6);
  EXPECT_NEAR(c.b, b, 1e-6);
}

TEST(RasterColor, HsvAndHlsHandValues) {
  // The six primaries and secondaries, greys, the lecture's black and white (hue undefined).
  ExpectColor(FromHsv({0, 1, 1}), 1, 0, 0);
  ExpectColor(FromHsv({120, 1, 1}), 0, 1, 0);
  ExpectColor(FromHsv({240, 1, 1}), 0, 0, 1);
  ExpectColor(FromHsv({60, 1, 1}), 1, 1, 0);
  ExpectColor(FromHsv({180, 1, 0.5}), 0, 0.5, 0.5);
  ExpectColor(FromHsv({300, 0.5, 1}), 1, 0.5, 1);
  ExpectColor(FromHsv({-60, 1, 1}), 1, 0, 1);  // hue modulo 360
  ExpectColor(FromHsv({77, 0.3, 0}), 0, 0, 0);
  ExpectColor(FromHsv({0, 0, 1}), 1, 1, 1);
  ExpectColor(FromHls({0, 0.5, 1}), 1, 0, 0);
  ExpectColor(FromHls({120, 0.25, 1}), 0, 0.5, 0);
  ExpectColor(FromHls({240, 0.75, 1}), 0.5, 0.5, 1);
  ExpectColor(FromHls({33, 1, 0.4}), 1, 1, 1);
  ExpectColor(FromHls({33, 0, 0.4}), 0, 0, 0);
  ExpectColor(FromHls({210, 0.6, 0}), 0.6, 0.6, 0.6);
  const Hsv orange = ToHsv({1, 0.5, 0, 1});
  EXPECT_NEAR(orange.h, 30, 1e-6);
  EXPECT_NEAR(orange.s, 1, 1e-6);
  EXPECT_NEAR(orange.v, 1, 1e-6);
  const Hls teal = ToHls({0, 0.5, 0.5, 1});
  EXPECT_NEAR(teal.h, 180, 1e-6);
  EXPECT_NEAR(teal.l, 0.25, 1e-6);
  EXPECT_NEAR(teal.s, 1, 1e-6);
}

TEST(RasterColor, ConversionsAreInverses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Color c{float(u(rng)), float(u(rng)), float(u(rng)), 1};
    ExpectColor(FromHsv(ToHsv(c)), c.r, c.g, c.b);
    ExpectColor(FromHls(ToHls(c)), c.r, c.g, c.b);
  }
}

TEST(RasterColor, ParseAndRefuse) {
  ExpectColor(ParseColor("#ff8000"), 1, 128 / 255.0, 0);
  ExpectColor(ParseColor("hsv(240, 1, 1)"), 0, 0, 1);
  ExpectColor(ParseColor("hls(0,0.5,1)"), 1, 0, 0);
  EXPECT_THROW(ParseColor("hsv(0, 2, 1)"), InvalidInput);
  EXPECT_THROW(ParseColor("#ff80"), InvalidInput);
  EXPECT_THROW(ParseColor("red"), InvalidInput);
  EXPECT_THROW(ParseColor("hsv(0, 1, 1) x"), InvalidInput);
  EXPECT_THROW(FromHls({NAN, 0.5, 0.5}), InvalidInput);
}

}  // namespace
}  // namespace gestalt
