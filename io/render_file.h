// Rendering straight to a file: render/render_view.h makes the Drawing or Image, this writes
// it as SVG or PNG by the file's extension (used by `gestalt render`, the examples and Python).
#pragma once

#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/scene/scene.h"
#include "render/render_view.h"

namespace gestalt {

// Writes `path` (.svg: RenderDrawing; .png: RenderImage). An image style cannot be written as
// SVG, and another extension is refused (InvalidInput).
void RenderToFile(const std::vector<const Mesh*>& objects, const RenderOptions& options, const std::string& path);
void RenderToFile(const Scene& scene, const RenderOptions& options, const std::string& path);

}  // namespace gestalt
