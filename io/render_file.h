// Rendering meshes straight to a file: the one path shared by `gestalt render`, the examples
// and the Python module. Picks the camera (FrameBox for a view direction), runs the style's
// algorithm and writes SVG or PNG by the file's extension.
#pragma once

#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/scene/scene.h"
#include "render/drawing.h"
#include "render/image.h"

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

struct RenderOptions {
  Vec3 towardEye = Vec3(1, -1, 1);  // direction from the model toward the eye (iso)
  RenderStyle style = RenderStyle::kHiddenDashed;
  int width = 800;
  int height = 600;
  bool perspective = false;
};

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
