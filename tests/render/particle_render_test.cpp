// render/particle_render.h: a streak adds intensity x its pixel length, whatever its slope.
#include "render/particle_render.h"

#include <gtest/gtest.h>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

Camera TopCamera() {
  // World x, y in [0, 100] onto a 100 x 100 image: one world unit per pixel.
  Camera c = Camera::LookAt({50, 50, 10}, {50, 50, 0}, {0, 1, 0});
  c.Orthographic(50, 50, 0.1, 100).Viewport(100, 100);
  return c;
}

double RedSum(const Image& image) {
  double sum = 0;
  for (int y = 0; y < image.Height(); ++y)
    for (int x = 0; x < image.Width(); ++x) sum += image.At(x, y).r;
  return sum;
}

TEST(ParticleRender, AStreakAddsIntensityTimesItsPixelLength) {
  // Given one particle whose streak is a slanted polyline of length 30 + 40 px inside the image
  ParticleFrame f;
  Particle p;
  p.lifetime = 1.0;
  p.streak = {{20, 20, 0}, {38, 44, 0}, {78, 44, 0}};  // 3-4-5 triangle: 30, then 40 along x
  p.state.position = p.streak.back();
  f.particles = {p};
  ParticleLook look;
  look.ramp = {{1, 0, 0, 1}};
  look.intensity = 0.5;
  Image image(100, 100, Color{0, 0, 0, 1});
  // When it is accumulated
  const std::size_t samples = AccumulateParticles(image, f, TopCamera(), look);
  // Then the red channel gained 0.5 * 70, sampled at least every half pixel
  EXPECT_NEAR(RedSum(image), 35.0, 1e-4);
  EXPECT_GE(samples, 140u);
  // and the ink lies along the path: pixel (29, 31) (on the first segment, y down) is lit, a far one not
  EXPECT_GT(image.At(29, 100 - 32).r, 0.0f);
  EXPECT_EQ(image.At(80, 10).r, 0.0f);
  // A particle without a streak adds intensity x point size; the colour follows the ramp by age
  Particle q;
  q.lifetime = 2.0;
  q.age = 1.0;
  q.state.position = {10.5, 10.5, 0};
  f.particles = {q};
  look.ramp = {{1, 0, 0, 1}, {0, 0, 1, 1}};
  look.pointSize = 2.0;
  Image dot(100, 100, Color{0, 0, 0, 1});
  AccumulateParticles(dot, f, TopCamera(), look);
  EXPECT_NEAR(RedSum(dot), 0.5, 1e-6);
  EXPECT_EQ(RampColor(look.ramp, 0.5), (Color{0.5f, 0, 0.5f, 1}));
  EXPECT_THROW(AccumulateParticles(image, f, TopCamera().Viewport(50, 50), look), InvalidInput);
}

TEST(ParticleRender, TheDrawingHasAPolylinePerStreakAndACrossPerPoint) {
  ParticleFrame f;
  Particle p;
  p.lifetime = 1;
  p.streak = {{20, 20, 0}, {30, 20, 0}};
  Particle q = p;
  q.streak.clear();
  q.emitter = 1;
  f.particles = {p, q};
  const Drawing d = ParticleDrawing(f, TopCamera());
  ASSERT_EQ(d.lines.size(), 3u);
  EXPECT_EQ(d.objects.size(), 2u);
  EXPECT_NEAR(d.lines[0].points[0].x(), 20.0, 1e-9);
  EXPECT_NEAR(d.lines[0].points[0].y(), 80.0, 1e-9);
  EXPECT_EQ(d.lines[1].object, 1u);
}

}  // namespace
}  // namespace gestalt
