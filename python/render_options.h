// The keyword arguments gestalt.render and gestalt.render_scene share, as RenderOptions.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/render_file.h"
#include "render/color_model.h"
#include "render/framing.h"

namespace gestalt::python {

inline RenderOptions MakeRenderOptions(const std::string& view, const std::string& style, std::pair<int, int> size,
                                       bool perspective) {
  RenderOptions options;
  options.towardEye = ParseViewDirection(view);
  options.style = ParseRenderStyle(style);
  options.width = size.first;
  options.height = size.second;
  options.perspective = perspective;
  return options;
}

// The shading keywords of gestalt.render (the CLI's --color, --line-width, --light, ...).
struct ShadingArgs {
  std::vector<std::string> colors, lights;
  std::vector<double> transparency;
  double lineWidth = 1.0;
  std::string lineColor = "#000000", shading = "phong", shadows = "none", material = "", texture = "", bump = "";
  double ambient = 1.0;
  bool depthCue = false;
};

inline void ApplyShading(const ShadingArgs& a, RenderOptions& options) {
  for (const std::string& c : a.colors) options.objectColors.push_back(ParseColor(c));
  for (const std::string& l : a.lights) options.lights.push_back(ParseLight(l));
  options.lineWidth = a.lineWidth;
  options.lineColor = ParseColor(a.lineColor);
  options.shading = ParseShading(a.shading);
  options.shadows = ParseShadows(a.shadows);
  if (!a.material.empty()) options.material = ParseMaterial(a.material);
  if (!a.texture.empty()) options.material.texture = ParseTexture(a.texture);
  if (!a.bump.empty()) ParseBump(a.bump, options.material);
  options.ambient = a.ambient;
  options.depthCue = a.depthCue;
  options.objectTransparency = a.transparency;
}

}  // namespace gestalt::python
