// gestalt render: meshes drawn as a technical drawing (SVG) or a picture (PNG).
#include <cstdio>
#include <cstdlib>

#include "io/mesh_io.h"
#include "io/read_input.h"
#include "io/render_file.h"
#include "render/framing.h"
#include "tools/commands.h"

namespace gestalt::tools {
namespace {

constexpr const char* kHelp =
    "usage: gestalt render IN... -o OUT.svg|OUT.png [--view V] [--style S] [--size WxH] [--perspective]\n"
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
  const Parsed p = Parse(args, {"--perspective"}, {"-o", "--view", "--style", "--size"});
  if (p.positional.empty()) throw UsageError("expected at least one mesh file");
  if (!p.Has("-o")) throw UsageError("expected -o OUT.svg or -o OUT.png");
  RenderOptions options;
  if (p.Has("--view")) options.towardEye = ParseViewDirection(p.Value("--view"));
  if (p.Has("--style")) options.style = ParseRenderStyle(p.Value("--style"));
  if (p.Has("--size")) ParseSize(p.Value("--size"), options.width, options.height);
  options.perspective = p.Has("--perspective");
  std::vector<Mesh> meshes;
  for (const std::string& in : p.positional) meshes.push_back(ReadAnyMesh(in));
  std::vector<const Mesh*> objects;
  for (const Mesh& m : meshes) objects.push_back(&m);
  RenderToFile(objects, options, p.Value("-o"));
  return 0;
}

}  // namespace gestalt::tools
