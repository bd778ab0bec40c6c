// The rendering options shared by gestalt render and Python (render/render_options.h): parsers by
// hand, and the shaded style's colour of a face seen head-on against the Phong model by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "render/render_view.h"
#include "kernel/core/error.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace {

TEST(RenderOptions, LightsMaterialsAndModesParse) {
  const Light d = ParseLight("directional:0,0,2");
  EXPECT_EQ(d.kind, Light::Kind::kDirectional);
  EXPECT_EQ(d.direction, Vec3(0, 0, 2));
  EXPECT_EQ(d.intensity, Vec3(1, 1, 1));
  const Light p = ParseLight("point:1,-2.5,3@#ff0000");
  EXPECT_EQ(p.kind, Light::Kind::kPoint);
  EXPECT_EQ(p.position, Vec3(1, -2.5, 3));
  EXPECT_EQ(p.intensity, Vec3(1, 0, 0));
  const Light s = ParseLight("spot:0,0,5:0,0,-1:30:8@hsv(120,1,0.5)");
  EXPECT_EQ(s.spotDirection, Vec3(0, 0, -1));
  EXPECT_NEAR(s.spotCone, std::numbers::pi / 6, 1e-15);
  EXPECT_EQ(s.spotExponent, 8);
  EXPECT_NEAR(s.intensity.y(), 0.5, 1e-7);
  for (const char* bad : {"point:1,2", "spot:0,0,5:0,0,-1", "spot:0,0,5:0,0,0:30", "directional:0,0,0", "sun:1,1,1",
                          "point:1,2,x", "spot:0,0,5:0,0,-1:200", "point:1,2,3@blue"})
    EXPECT_THROW(ParseLight(bad), InvalidInput) << bad;
  const Material m = ParseMaterial("0.1,0.6,0.3,12");
  EXPECT_EQ(m.diffuse, Vec3::Constant(0.6));
  EXPECT_EQ(m.shininess, 12);
  EXPECT_THROW(ParseMaterial("0.1,0.6,0.3"), InvalidInput);
  EXPECT_THROW(ParseMaterial("-1,0.6,0.3,2"), InvalidInput);
  EXPECT_EQ(ParseShading("gouraud"), Shading::kGouraud);
  EXPECT_THROW(ParseShading("smooth"), InvalidInput);
  EXPECT_EQ(ParseShadows("soft"), ShadowMode::kSoft);
  EXPECT_THROW(ParseShadows("yes"), InvalidInput);
}

TEST(RenderOptions, ShadedFaceHasThePhongColourByHand) {
  // Given a cube seen from the front (its face y = -0.5 toward the eye) lit by one directional
  // light from the eye, ambient 0.5, material 0.2 / 0.6 / 0 and the object colour (1, 0.5, 0),
  // when shaded, then the face's centre pixel is 0.5 * 0.2 * c + 0.6 * c = 0.7 c.
  const Mesh cube = Box(Vec3(1, 1, 1), true);
  RenderOptions o;
  o.style = RenderStyle::kShaded;
  o.towardEye = Vec3(0, -1, 0);
  o.width = o.height = 64;
  o.lights = {ParseLight("directional:0,-1,0")};
  o.ambient = 0.5;
  o.material = ParseMaterial("0.2,0.6,0,1");
  o.objectColors = {Color{1, 0.5f, 0, 1}};
  for (Shading s : {Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
    o.shading = s;
    const Image image = RenderImage({&cube}, o);
    const Color& c = image.At(32, 32);
    EXPECT_NEAR(c.r, 0.7, 1e-6);
    EXPECT_NEAR(c.g, 0.35, 1e-6);
    EXPECT_NEAR(c.b, 0.0, 1e-6);
  }
  o.depthCue = true;  // the face is the nearest depth: sigma 1, unchanged
  EXPECT_NEAR(RenderImage({&cube}, o).At(32, 32).r, 0.7, 1e-6);
  o.ambient = -1;
  EXPECT_THROW(RenderImage({&cube}, o), InvalidInput);
}

}  // namespace
}  // namespace gestalt
