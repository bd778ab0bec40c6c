// Rendering meshes straight to a file: the one path shared by `gestalt render`, the examples
// and the Python module. Picks the camera (FrameBox for a view direction), runs the style's
// algorithm with the options of io/render_options.h and writes SVG or PNG by the file's
// extension.
#pragma once

#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/scene/scene.h"
#include "io/render_options.h"
#include "render/drawing.h"
#include "render/image.h"

namespace gestalt {

// The vector drawing of a line or painter style (throws InvalidInput for kShaded).
Drawing RenderDrawing(const std::vector<const Mesh*>& objects, const RenderOptions& options);
// The picture: shaded through the z-buffer, or the line / painter drawing rasterised.
Image RenderImage(const std::vector<const Mesh*>& objects, const RenderOptions& options);
// Writes `path` (.svg or .png). A shaded style cannot be written as SVG (InvalidInput).
void RenderToFile(const std::vector<const Mesh*>& objects, const RenderOptions& options, const std::string& path);

// The same for a Scene: the camera frames the scene's bounds (no tessellation needed for
// that), then only the nodes in view are tessellated, each at half a pixel of error for its
// distance (render/scene_render.h). The drawing's objects (SVG groups) are the node names.
Drawing RenderDrawing(const Scene& scene, const RenderOptions& options);
Image RenderImage(const Scene& scene, const RenderOptions& options);
void RenderToFile(const Scene& scene, const RenderOptions& options, const std::string& path);

}  // namespace gestalt
