// gestalt render: meshes drawn as a technical drawing (SVG) or a picture (PNG).
#include <cstdio>
#include <cstdlib>

#include "io/mesh_io.h"
#include "io/read_input.h"
#include "io/render_file.h"
#include "render/color_model.h"
#include "render/framing.h"
#include "tools/commands.h"

namespace gestalt::tools {
namespace {

constexpr const char* kHelp =
    "usage: gestalt render IN... -o OUT.svg|OUT.png [--view V] [--style S] [--size WxH] [--perspective] [--fast] [options]\n"
    "Draws the meshes IN (each one object: their intersection lines are drawn too).\n"
    "  --view V      iso (default), front, back, top, bottom, right, left, or x,y,z: the direction\n"
    "                from the model toward the eye (z up; front looks along +y)\n"
    "  --style S     hidden-line (visible edges), hidden-dashed (default: hidden edges dashed),\n"
    "                painter (filled polygons back to front), shaded (z-buffer, Phong; PNG only),\n"
    "                silhouette (a height field's curves front to back: one mesh on a regular\n"
    "                x-y grid, as `gestalt terrain` writes), raycast-depth, raycast-normal,\n"
    "                raycast-id (visible-surface ray casting with a BVH: depth, normal or\n"
    "                object images; PNG only)\n"
    "  --size WxH    viewport in pixels (default 800x600)\n"
    "  --perspective a perspective camera instead of a parallel projection\n"
    "  --color C     colour of the next object (repeat: one per IN, in order): #rrggbb, hsv(h,s,v)\n"
    "                or hls(h,l,s) (h in degrees); painter fills, shaded and raycast-id colours\n"
    "  --line-width W, --line-color C   visible line width in pixels (default 1) and colour\n"
    "  --transparency T  transparency in [0, 1] of the next object (repeat: one per IN; painter\n"
    "                and shaded styles)\n"
    "shaded style:\n"
    "  --shading M   flat, gouraud or phong (default)\n"
    "  --light L     a light (repeat for more; default a headlight and a key light):\n"
    "                directional:X,Y,Z (toward the light), point:X,Y,Z or\n"
    "                spot:X,Y,Z:DX,DY,DZ:CONE[:EXPONENT] (Warn spot, cone half angle in\n"
    "                degrees), each optionally @COLOUR for its intensity\n"
    "  --ambient A   ambient intensity (default 1)\n"
    "  --material KA,KD,KS,N   reflection coefficients and Phong exponent (default 0.15,0.7,0.25,20)\n"
    "  --texture checker:S     a solid 3D checkerboard texture of cells S wide\n"
    "  --bump ripple:A:L       a bump map of height A sin(2 pi x / L) sin(2 pi y / L)\n"
    "  --shadows S   none (default), hard or soft (shadow maps, filtered 7x7; per pixel with phong)\n"
    "  --depth-cue   fade toward the background with depth over the model\n"
    "SVG groups: <g class=\"visible\">, <g class=\"hidden\">; lines carry their kind as a class too\n"
    "(silhouette, crease, boundary, intersection).\n";

void ParseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  char* end = nullptr;
  const long w = x == std::string::npos ? 0 : std::strtol(text.c_str(), &end, 10);
  const bool wOk = x != std::string::npos && end == text.c_str() + x;
  const long h = wOk ? std::strtol(text.c_str() + x + 1, &end, 10) : 0;
  if (!wOk || *end != '\0' || w < 1 || h < 1 || w > 16384 || h > 16384) {
    throw UsageError("--size needs WxH with 1..16384 pixels each, got '" + text + "'");
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

}  // namespace

int Render(const Args& args) {
  if (WantsHelp(args, kHelp)) return 0;
  const Parsed p = Parse(args, {"--perspective", "--depth-cue", "--fast"},
                         {"-o", "--view", "--style", "--size", "--color", "--transparency", "--line-width", "--line-color", "--shading",
                          "--light", "--ambient", "--material", "--shadows", "--texture", "--bump", "-D"});
  if (p.positional.empty()) throw UsageError("expected at least one mesh file");
  if (!p.Has("-o")) throw UsageError("expected -o OUT.svg or -o OUT.png");
  RenderOptions options;
  if (p.Has("--view")) options.towardEye = ParseViewDirection(p.Value("--view"));
  if (p.Has("--style")) options.style = ParseRenderStyle(p.Value("--style"));
  if (p.Has("--size")) ParseSize(p.Value("--size"), options.width, options.height);
  options.perspective = p.Has("--perspective");
  options.depthCue = p.Has("--depth-cue");
  for (const auto& [name, value] : p.flags) {
    if (name == "--color") options.objectColors.push_back(ParseColor(value));
    if (name == "--light") options.lights.push_back(ParseLight(value));
    if (name == "--transparency") {
      char* end = nullptr;
      const double t = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !(t >= 0 && t <= 1))
        throw UsageError("--transparency needs a number in [0, 1], got '" + value + "'");
      options.objectTransparency.push_back(t);
    }
  }
  if (p.Has("--line-width")) options.lineWidth = p.Number("--line-width", 1.0);
  if (p.Has("--line-color")) options.lineColor = ParseColor(p.Value("--line-color"));
  if (p.Has("--shading")) options.shading = ParseShading(p.Value("--shading"));
  if (p.Has("--ambient")) options.ambient = p.Number("--ambient", 1.0);
  if (p.Has("--material")) options.material = ParseMaterial(p.Value("--material"));
  if (p.Has("--texture")) options.material.texture = ParseTexture(p.Value("--texture"));
  if (p.Has("--bump")) ParseBump(p.Value("--bump"), options.material);
  if (p.Has("--shadows")) options.shadows = ParseShadows(p.Value("--shadows"));
  std::vector<Mesh> meshes;
  for (const std::string& in : p.positional) meshes.push_back(ReadAnyMesh(in, InputFrom(p)));
  std::vector<const Mesh*> objects;
  for (const Mesh& m : meshes) objects.push_back(&m);
  RenderToFile(objects, options, p.Value("-o"));
  return 0;
}

}  // namespace gestalt::tools
