// The render pipeline's one entry: meshes or a Scene plus RenderOptions to a Drawing (line and
// painter styles) or an Image (pixels). Frames the camera (FrameBox for the view direction),
// tessellates a Scene for that view (render/scene_render.h), picks the style's algorithm and
// sets up its lights, materials, shadows and depth cue. Used by `gestalt render`, the examples
// and Python; io/render_file.h writes the result as SVG or PNG.
#pragma once

#include <vector>

#include "kernel/mesh/mesh.h"
#include "kernel/scene/scene.h"
#include "render/camera.h"
#include "render/drawing.h"
#include "render/image.h"
#include "render/line_strokes.h"
#include "render/render_options.h"

namespace gestalt {

// The vector drawing of a line or painter style (throws InvalidInput for an image style).
Drawing RenderDrawing(const std::vector<const Mesh*>& objects, const RenderOptions& options);
// The picture: shaded through the z-buffer, ray cast, or the line / painter drawing rasterised
// as the SVG writer strokes it (StrokesFor).
Image RenderImage(const std::vector<const Mesh*>& objects, const RenderOptions& options);
// The same through a given camera (its viewport is the picture's size; options.width and
// height are not used): for overlays that must line up, such as particles over their colliders.
Drawing RenderDrawing(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options);
Image RenderImage(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options);

// The same for a Scene: the camera frames the scene's bounds (no tessellation needed for
// that), then only the nodes in view are tessellated, each at half a pixel of error for its
// distance (render/scene_render.h). The drawing's objects (SVG groups) are the node names.
Drawing RenderDrawing(const Scene& scene, const RenderOptions& options);
Image RenderImage(const Scene& scene, const RenderOptions& options);

// The line strokes of the options: hidden lines drawn unless the style is hidden-line, the
// visible width lineWidth (outlines 1.4 x, hidden 0.6 x), the line colour. Throws InvalidInput
// for a width that is not positive and finite.
LineStrokes StrokesFor(const RenderOptions& options);

}  // namespace gestalt
