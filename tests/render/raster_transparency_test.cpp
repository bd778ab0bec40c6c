// Transparency (7.5.3): the z-buffer's ordered blending and the painter's alpha against the
// interpolation formula I = (1 - R_t) I_front + R_t I_behind by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/core/error.h"
#include "render/painter.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

// A square [-1, 1]^2 at height z (facing +z), appended to m.
void AddSquare(Mesh& m, double z) {
  const auto b = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}});
  m.triangles.push_back({b, b + 1, b + 2});
  m.triangles.push_back({b, b + 2, b + 3});
}

Camera Above() {
  Camera c = Camera::LookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(2, 2, 1, 20).Viewport(40, 40);
  return c;
}

// Unlit colours: ambient 1, the material's ambient coefficient = the colour.
Material Flat(const Vec3& c) { return {.ambient = c, .diffuse = Vec3::Zero(), .specular = Vec3::Zero()}; }

TEST(RasterTransparency, ZBufferBlendsInFrontOfOpaqueAndInOrder) {
  // Given an opaque blue square at z = 0 and a red one at z = 1 with R_t = 0.25, then the
  // pixel is 0.75 red + 0.25 blue; a transparent square behind the opaque one does not show.
  Mesh back, front, hidden;
  AddSquare(back, 0);
  AddSquare(front, 1);
  AddSquare(hidden, -1);
  ZBuffer z(Above(), {.background = {1, 1, 1, 1}});
  const Lighting ambient;  // ambient 1, no lights
  z.Draw(back, ambient, {.shading = Shading::kFlat, .material = Flat({0, 0, 1})});
  z.Draw(hidden, ambient, {.shading = Shading::kFlat, .material = Flat({0, 1, 0}), .transparency = 0.5});
  z.Draw(front, ambient, {.shading = Shading::kFlat, .material = Flat({1, 0, 0}), .transparency = 0.25});
  const Color& c = z.GetImage().At(20, 20);
  EXPECT_NEAR(c.r, 0.75, 1e-6);
  EXPECT_NEAR(c.g, 0.0, 1e-6);
  EXPECT_NEAR(c.b, 0.25, 1e-6);
  EXPECT_NEAR(z.CameraDepth(20, 20), 10.0, 1e-9);  // the opaque square's depth, not the glass's
  EXPECT_THROW(z.Draw(front, ambient, {.transparency = 1.5}), InvalidInput);
}

TEST(RasterTransparency, LayersOfOneMeshBlendFarthestFirst) {
  // Given one mesh of two R_t = 0.5 layers lit from above (diffuse 1, no ambient), the near one
  // flat (Lambert 1) listed before the far one sloping as z = 1 + y / 2 (Lambert 1/sqrt(1.25)),
  // over a white background, then the far one blends first: f = 0.5 L + 0.5, then
  // 0.5 * 1 + 0.5 f (listed order would give 0.5 L + 0.5 instead).
  Mesh layers;
  AddSquare(layers, 2);
  const std::uint32_t b = 4;
  layers.positions.insert(layers.positions.end(), {{-1, -1, 0.5}, {1, -1, 0.5}, {1, 1, 1.5}, {-1, 1, 1.5}});
  layers.triangles.push_back({b, b + 1, b + 2});
  layers.triangles.push_back({b, b + 2, b + 3});
  Lighting light;
  light.ambient = Vec3::Zero();
  light.lights = {Light{}};  // directional, toward +z
  ZBuffer z(Above(), {.background = {1, 1, 1, 1}});
  z.Draw(layers, light, {.shading = Shading::kFlat, .material = {.ambient = Vec3::Zero(), .diffuse = Vec3::Ones(),
                                                                  .specular = Vec3::Zero()}, .transparency = 0.5});
  const double lambert = 1 / std::sqrt(1.25), far = 0.5 * lambert + 0.5;
  EXPECT_NEAR(z.GetImage().At(20, 20).r, 0.5 + 0.5 * far, 1e-6);
}

TEST(RasterTransparency, PainterFillsCarryAlpha) {
  // Given two squares painted back to front, the front one with R_t = 0.3, then its polygons
  // have alpha 0.7 and the back one's 1.
  Mesh back, front;
  AddSquare(back, 0);
  AddSquare(front, 1);
  const PainterResult r = Paint({&back, &front}, Above(), {.objectTransparency = {0.0, 0.3}});
  ASSERT_FALSE(r.drawing.polygons.empty());
  for (const FilledPolygon& p : r.drawing.polygons) EXPECT_NEAR(p.fill.a, p.object == 1 ? 0.7f : 1.0f, 1e-6) << p.object;
  EXPECT_THROW(Paint({&back}, Above(), {.objectTransparency = {-0.1}}), InvalidInput);
}

}  // namespace
}  // namespace gestalt
