// Shading (7.2-7.4): Lambert on a sphere, attenuation and depth cueing monotone; PNG round trip.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

#include "io/file_error.h"
#include "io/png_writer.h"
#include "kernel/core/error.h"
#include "kernel/surface/revolve.h"
#include "render/camera.h"
#include "render/shading.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

// UV sphere of radius 1 with exact unit normals.
Mesh UvSphere(int rings, int segments) {
  Mesh m;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = pi * i / rings, phi = 2 * pi * j / segments;
      m.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  m.normals = m.positions;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = i * segments + j, b = i * segments + (j + 1) % segments;
      const std::uint32_t c = a + segments, d = b + segments;
      m.triangles.push_back({a, c, d});
      m.triangles.push_back({a, d, b});
    }
  return m;
}

// Lambert only: one directional light toward +z, diffuse 1, nothing else.
Lighting LambertLight() {
  Lighting l;
  l.ambient = Vec3::Zero();
  Light light;
  light.direction = {0, 0, 1};
  l.lights = {light};
  return l;
}

double MaxLambertError(Shading shading, int rings, int segments) {
  Camera c = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(1.1, 1.1, 1, 10).Viewport(128, 128);
  ZBuffer z(c, {.background = {0, 0, 0, 1}});
  const Material lambert{.ambient = Vec3::Zero(), .diffuse = Vec3::Ones(), .specular = Vec3::Zero()};
  z.Draw(UvSphere(rings, segments), LambertLight(), {.shading = shading, .material = lambert});
  double worst = 0;
  int samples = 0;
  for (int y = 0; y < 128; y += 3)
    for (int x = 0; x < 128; x += 3) {
      const Vec3 p = c.WorldFromPixel({x + 0.5, y + 0.5, 0});
      const double r2 = p.x() * p.x() + p.y() * p.y();
      if (r2 > 0.81) continue;
      const double expected = std::sqrt(1 - r2);  // n . l on the exact sphere
      worst = std::max(worst, std::abs(z.GetImage().At(x, y).g - expected));
      ++samples;
    }
  EXPECT_GT(samples, 500);
  return worst;
}

TEST(RasterShading, GouraudAndPhongOnASphereMatchLambert) {
  EXPECT_LT(MaxLambertError(Shading::kGouraud, 48, 96), 0.01);
  EXPECT_LT(MaxLambertError(Shading::kPhong, 48, 96), 0.003);
  // Phong's per-pixel evaluation beats Gouraud's interpolation on a coarse mesh
  const double gouraud = MaxLambertError(Shading::kGouraud, 12, 24);
  const double phong = MaxLambertError(Shading::kPhong, 12, 24);
  EXPECT_LT(phong, gouraud);
  EXPECT_LT(phong, 0.03);
  // flat shading is off by up to the facet angle
  EXPECT_LT(MaxLambertError(Shading::kFlat, 48, 96), 0.1);
}

TEST(RasterShading, RevolvedCapShadesFlat) {
  // Given revolve(caps = true) of a cylinder (rim vertices shared by wall and cap, one normal
  // each) lit by a directional light and seen from above at an angle, when drawn with Gouraud
  // and Phong shading, then the flat top cap has one colour (within a byte's rounding), as the
  // Lambert law gives for a plane; with the wall's normals at the rim it shaded like a dome.
  const Nurbs<2> seg = Nurbs<2>::FromBSpline(BSpline<2>::Clamped(1, {Vec2(1, 0), Vec2(1, 2)}));
  const Mesh m = Revolve(seg, {.caps = true, .tolerance = Tolerance::Chordal(1e-3)}).mesh;
  Camera c = Camera::LookAt({1.5, -1.5, 5}, {0, 0, 1}, {0, 0, 1});
  c.Orthographic(1.8, 1.8, 0.5, 20).Viewport(160, 160);
  Lighting light = LambertLight();
  light.lights[0].direction = Vec3(0.3, -0.2, 1).normalized();
  const Material lambert{.ambient = Vec3::Zero(), .diffuse = Vec3::Ones(), .specular = Vec3::Zero()};
  const double expected = light.lights[0].direction.z();  // n = (0, 0, 1)
  for (Shading shading : {Shading::kGouraud, Shading::kPhong}) {
    ZBuffer z(c, {.background = {0, 0, 0, 1}});
    z.Draw(m, light, {.shading = shading, .material = lambert});
    double worst = 0;
    int pixels = 0;
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 160; ++x) {
        const std::uint32_t id = z.TriangleAt(x, y);
        if (id == ZBuffer::kNoTriangle) continue;
        bool cap = true;  // a triangle of the top cap
        for (std::uint32_t v : m.triangles[id]) cap = cap && m.positions[v].z() == 2.0;
        if (!cap) continue;
        ++pixels;
        worst = std::max(worst, std::abs(z.GetImage().At(x, y).r - expected));
      }
    EXPECT_GT(pixels, 2000);
    EXPECT_LT(worst, 1e-6) << (shading == Shading::kPhong ? "Phong" : "Gouraud");
  }
}

TEST(RasterShading, BumpAndSolidTextureMatchHandValues) {
  // Given the plane z = 0 seen from above, lit from +z (diffuse 1, nothing else), with the bump
  // map beta = a sin(k x), when Phong shaded, then a pixel at x shows the Lambert term of the
  // tilted normal (-a k cos kx, 0, 1): 1 / sqrt(1 + (a k cos kx)^2); with a 3D checkerboard
  // texture instead, 1 in even cells and 0.45 in odd ones.
  Mesh plane;
  plane.positions = {{-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0}};
  plane.triangles = {{0, 1, 2}, {0, 2, 3}};
  Camera c = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(2, 2, 1, 10).Viewport(100, 100);
  const double a = 0.05, k = 3.0;
  Material bumpy{.ambient = Vec3::Zero(), .diffuse = Vec3::Ones(), .specular = Vec3::Zero()};
  bumpy.bump = [&](const Vec3& p) { return a * std::sin(k * p.x()); };
  ZBuffer z(c, {.background = {0, 0, 0, 1}});
  z.Draw(plane, LambertLight(), {.shading = Shading::kPhong, .material = bumpy});
  double worst = 0;
  for (int x = 2; x < 100; x += 7) {
    const Vec3 p = c.WorldFromPixel({x + 0.5, 50.5, 0});
    const double slope = a * k * std::cos(k * p.x());
    worst = std::max(worst, std::abs(z.GetImage().At(x, 50).r - 1 / std::sqrt(1 + slope * slope)));
  }
  EXPECT_LT(worst, 1e-6);
  Material checker{.ambient = Vec3::Zero(), .diffuse = Vec3::Ones(), .specular = Vec3::Zero()};
  checker.texture = [](const Vec3& p) {
    return (static_cast<long long>(std::floor(p.x() / 0.5) + std::floor(p.y() / 0.5)) & 1) ? Vec3(Vec3::Constant(0.45))
                                                                                              : Vec3(Vec3::Ones());
  };
  ZBuffer t(c, {.background = {0, 0, 0, 1}});
  t.Draw(plane, LambertLight(), {.shading = Shading::kPhong, .material = checker});
  int odd = 0, even = 0;
  for (int y = 3; y < 100; y += 5)
    for (int x = 3; x < 100; x += 5) {  // pixel centres never on a cell border (0.5 = 12.5 px)
      const Vec3 p = c.WorldFromPixel({x + 0.5, y + 0.5, 0});
      const bool isOdd = (static_cast<long long>(std::floor(p.x() / 0.5) + std::floor(p.y() / 0.5)) & 1) != 0;
      EXPECT_NEAR(t.GetImage().At(x, y).r, isOdd ? 0.45 : 1.0, 1e-6) << x << " " << y;
      (isOdd ? odd : even) += 1;
    }
  EXPECT_GT(odd, 100);
  EXPECT_GT(even, 100);
}

TEST(RasterShading, PhongModelTermsMatchHandValues) {
  Lighting l;
  l.ambient = Vec3(0.5, 0.5, 0.5);
  Light light;
  light.direction = Vec3(0, 1, 1);  // 45 degrees
  l.lights = {light};
  const Material m{.ambient = Vec3(0.2, 0.2, 0.2), .diffuse = Vec3(1, 0.5, 0), .specular = Vec3(0, 0, 1), .shininess = 1};
  // viewer along the mirror direction (0, -1, 1)/sqrt2: specular (v . s)^1 = 1
  const Vec3 c = Illuminate(l, m, Vec3::Zero(), Vec3(0, 0, 1), Vec3(0, -1, 1).normalized());
  const double cosPhi = std::sqrt(0.5);
  EXPECT_NEAR(c.x(), 0.1 + cosPhi, 1e-12);
  EXPECT_NEAR(c.y(), 0.1 + 0.5 * cosPhi, 1e-12);
  EXPECT_NEAR(c.z(), 0.1 + 1.0, 1e-12);
  // a light behind the surface gives only ambient; two-sided flips a back-facing normal
  EXPECT_NEAR(Illuminate(l, m, Vec3::Zero(), Vec3(0, 0, -1), Vec3(0, 0, -1), false).x(), 0.1, 1e-12);
  EXPECT_NEAR(Illuminate(l, m, Vec3::Zero(), Vec3(0, 0, -1), Vec3(0, -1, 1).normalized(), true).x(), 0.1 + cosPhi, 1e-12);
  // several lights add up
  l.lights.push_back(light);
  EXPECT_NEAR(Illuminate(l, m, Vec3::Zero(), Vec3(0, 0, 1), Vec3(0, -1, 1).normalized()).x(), 0.1 + 2 * cosPhi, 1e-12);
}

TEST(RasterShading, AttenuationAndDepthCueingAreMonotone) {
  Light point{.kind = Light::Kind::kPoint, .c0 = 1, .c1 = 0.1, .c2 = 0.5};
  double last = 2;
  for (double d : {0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 100.0}) {
    const double f = Attenuation(point, d);
    EXPECT_LE(f, 1.0);
    EXPECT_LT(f, last + (d == 0 ? 1 : 0));
    last = f;
  }
  // a point light moving away along the normal dims the lit point monotonically
  Lighting l;
  l.ambient = Vec3::Zero();
  const Material m{.ambient = Vec3::Zero(), .diffuse = Vec3::Ones(), .specular = Vec3::Zero()};
  last = INFINITY;
  for (double h : {0.5, 1.0, 2.0, 3.0, 6.0}) {
    point.position = {0, 0, h};
    l.lights = {point};
    const double v = Illuminate(l, m, Vec3::Zero(), Vec3(0, 0, 1), Vec3(0, 0, 1)).x();
    EXPECT_LT(v, last);
    last = v;
  }
  // Warn spot: brightest along the preferred direction, dark outside the cone
  Light spot{.kind = Light::Kind::kPoint, .position = Vec3(0, 0, 1), .spotDirection = Vec3(0, 0, -1),
             .spotExponent = 4, .spotCone = 0.5};
  EXPECT_NEAR(SpotFactor(spot, Vec3(0, 0, 1)), 1, 1e-12);
  EXPECT_LT(SpotFactor(spot, Vec3(0.3, 0, 1).normalized()), 1);
  EXPECT_EQ(SpotFactor(spot, Vec3(1, 0, 1).normalized()), 0);
  // depth cueing on a receding plane: the image darkens toward the far colour with depth
  DepthCue cue{.kind = DepthCue::Kind::kLinear, .farColor = Vec3::Zero(), .nearDepth = 2, .farDepth = 12};
  EXPECT_NEAR(ApplyDepthCue(cue, Vec3::Ones(), 7).x(), 0.5, 1e-12);
  EXPECT_NEAR(ApplyDepthCue(cue, Vec3::Ones(), 1).x(), 1, 1e-12);
  EXPECT_NEAR(ApplyDepthCue(cue, Vec3::Ones(), 20).x(), 0, 1e-12);
  Mesh floor;
  floor.positions = {{-5, 0, 0}, {5, 0, 0}, {5, 20, 0}, {-5, 20, 0}};
  floor.triangles = {{0, 1, 2}, {0, 2, 3}};
  Camera c = Camera::LookAt({0, -1, 2}, {0, 10, 0}, {0, 0, 1});
  c.Perspective(1.0, 1, 0.5, 40).Viewport(40, 40);
  Lighting lit;
  lit.ambient = Vec3::Ones();
  lit.depthCue = cue;
  ZBuffer z(c);
  z.Draw(floor, lit, {.shading = Shading::kGouraud, .material = {.ambient = Vec3::Ones()}});
  float above = INFINITY;
  int rows = 0;
  for (int y = 39; y >= 0; --y) {  // bottom rows are nearest
    if (z.TriangleAt(20, y) == ZBuffer::kNoTriangle) break;
    const float v = z.GetImage().At(20, y).r;
    EXPECT_LE(v, above + 1e-6f);
    above = v;
    ++rows;
  }
  EXPECT_GT(rows, 10);
  // perspective-correct interpolation: the cue follows the true camera depth of every pixel
  // (affine interpolation in the image would be off by up to ~0.3 here)
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      if (z.TriangleAt(x, y) == ZBuffer::kNoTriangle) continue;
      const double expected = ApplyDepthCue(cue, Vec3::Ones(), z.CameraDepth(x, y)).x();
      ASSERT_NEAR(z.GetImage().At(x, y).r, expected, 2e-3) << x << "," << y;
    }
}

TEST(RasterPng, WritesAFileLibpngReadsBackWithTheSamePixels) {
  std::mt19937 rng(3);
  std::vector<std::uint8_t> bytes(37 * 23 * 4);
  for (auto& b : bytes) b = static_cast<std::uint8_t>(rng() & 0xff);
  const Image image = Image::FromRgba8(37, 23, bytes);
  const std::string path = (std::filesystem::temp_directory_path() / "gestalt_raster_png_test.png").string();
  WritePng(path, image);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.Width(), 37);
  EXPECT_EQ(back.Height(), 23);
  EXPECT_EQ(back.ToRgba8(), bytes);
  std::remove(path.c_str());
  // errors name the file
  try {
    WritePng("/nonexistent-dir/x.png", image);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
  }
  try {
    ReadPng("/nonexistent-dir/y.png");
    FAIL();
  } catch (const FileError& e) {  // a missing file is a FileError with the reason
    EXPECT_EQ(e.errorNumber(), ENOENT);
    EXPECT_EQ(std::string(e.what()), "cannot open '/nonexistent-dir/y.png': No such file or directory");
  }
}

}  // namespace
}  // namespace gestalt
