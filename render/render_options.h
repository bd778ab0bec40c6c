// The options of a rendering (gestalt render, Python render(), the examples): style, camera,
// lines, colours, lights, material, shading, shadows and depth cueing, with the parsers the
// command line and Python share.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kernel/core/vec.h"
#include "render/image.h"
#include "render/shading.h"
#include "render/zbuffer.h"

namespace gestalt {

enum class RenderStyle {
  kHiddenLine,    // visible edges only (analytic hidden-line removal, 6.2)
  kHiddenDashed,  // visible edges, hidden ones dashed
  kPainter,       // filled flat-shaded polygons back to front (6.3.1)
  kShaded,        // z-buffer with Phong shading (6.3, 7.3)
  kSilhouette,    // a height field's curves, front to back (6.3.2; one mesh on an x-y grid)
  kRaycastDepth,  // visible-surface ray casting (6.1.1, BVH): camera depth as grey (PNG only)
  kRaycastNormal, // ... the shading normal in camera coordinates as colour (PNG only)
  kRaycastId,     // ... one colour per object (PNG only)
};
// "hidden-line", "hidden-dashed", "painter", "shaded", "silhouette", "raycast-depth",
// "raycast-normal", "raycast-id"; throws InvalidInput otherwise.
RenderStyle ParseRenderStyle(const std::string& text);
const char* Name(RenderStyle style);

// Shadows of the shaded style.
enum class ShadowMode { kNone, kHard, kSoft };

struct RenderOptions {
  Vec3 towardEye = Vec3(1, -1, 1);  // direction from the model toward the eye (iso)
  RenderStyle style = RenderStyle::kHiddenDashed;
  int width = 800;
  int height = 600;
  bool perspective = false;
  // Lines of the line styles (SVG and PNG): visible line width in pixels (outlines 1.4 x,
  // hidden 0.6 x) and colours.
  double lineWidth = 1.0;
  Color lineColor = {0, 0, 0, 1};
  // One colour per object (index): painter fills, the shaded style's diffuse colour and the
  // raycast-id picture; objects beyond the list keep the defaults.
  std::vector<Color> objectColors;
  // Transparency R_t in [0, 1] per object (7.5.3; painter and shaded styles): blended over what
  // lies behind; the shaded style draws opaque objects first, then the transparent ones
  // farthest first, each one's triangles back to front.
  std::vector<double> objectTransparency;
  // The shaded style: the shading model (7.4), the lights (empty: a headlight and a key light,
  // Lighting::Headlight), the ambient intensity, the material (ambient, diffuse, specular,
  // exponent; objectColors tint its ambient and diffuse terms), shadow maps (7.5.1: hard, or
  // filtered 7x7; evaluated where the shading model evaluates light: per pixel with Phong, at
  // the corners with Gouraud, once per triangle flat) and linear depth cueing toward the
  // background over the model's depth (7.2.5).
  Shading shading = Shading::kPhong;
  std::vector<Light> lights;
  double ambient = 1.0;
  Material material;
  ShadowMode shadows = ShadowMode::kNone;
  bool depthCue = false;
};

// "flat", "gouraud" or "phong".
Shading ParseShading(const std::string& text);
// "none", "hard" or "soft".
ShadowMode ParseShadows(const std::string& text);
// A light: "directional:X,Y,Z" (direction toward it), "point:X,Y,Z" (position) or
// "spot:X,Y,Z:DX,DY,DZ:CONE[:EXPONENT]" (position, direction, cone half angle in degrees,
// Warn exponent), each optionally followed by "@COLOUR" (render/color_model.h ParseColor:
// #rrggbb, hsv(h,s,v), hls(h,l,s)) for its intensity. Throws InvalidInput naming the text.
Light ParseLight(const std::string& text);
// "KA,KD,KS,EXPONENT": grey reflection coefficients (7.2.1-7.2.3) and the Phong exponent.
Material ParseMaterial(const std::string& text);
// A solid texture (7.5.2): "checker:S", a 3D checkerboard of cells S wide whose odd cells
// scale the colour by 0.45. Throws InvalidInput otherwise.
std::function<Vec3(const Vec3&)> ParseTexture(const std::string& text);
// A bump map (7.5.2): "ripple:A:L", height A sin(2 pi x / L) sin(2 pi y / L), set on
// `material` with a difference step of L / 1000. Throws InvalidInput otherwise.
void ParseBump(const std::string& text, Material& material);


}  // namespace gestalt
