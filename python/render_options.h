// The keyword arguments gestalt.render and gestalt.render_scene share, as RenderOptions.
#pragma once

#include <string>
#include <utility>

#include "io/render_file.h"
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

}  // namespace gestalt::python
