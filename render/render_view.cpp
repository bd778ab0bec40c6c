#include "render/render_view.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "render/color_model.h"
#include "render/framing.h"
#include "render/heightfield.h"
#include "render/hidden_line.h"
#include "render/painter.h"
#include "render/raycast.h"
#include "render/scene_render.h"
#include "render/shadow_map.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

Camera FrameAll(const std::vector<const Mesh*>& objects, const RenderOptions& o) {
  BBox box;
  for (const Mesh* m : objects) {
    m->CheckIndices("render");
    box.Add(m->Bounds());
  }
  if (box.Empty()) throw InvalidInput("render: nothing to draw (no vertices)");
  return FrameBox(box, o.towardEye, o.width, o.height, {.perspective = o.perspective});
}

Drawing DrawingFor(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  HiddenLineOptions lines;
  switch (options.style) {
    case RenderStyle::kHiddenLine:
    case RenderStyle::kHiddenDashed:
      lines.keepHidden = options.style == RenderStyle::kHiddenDashed;
      return HiddenLineDrawing(objects, camera, lines);
    case RenderStyle::kPainter:
      return Paint(objects, camera, {.objectFills = options.objectColors, .objectTransparency = options.objectTransparency})
          .drawing;
    case RenderStyle::kSilhouette: {
      if (objects.size() != 1) throw InvalidInput("render: the silhouette style draws one height field, got " +
                                                  std::to_string(objects.size()) + " meshes");
      // The curves run across the view: y = const when the eye looks mostly along y.
      const bool alongX = std::abs(options.towardEye.y()) >= std::abs(options.towardEye.x());
      return DrawHeightField(HeightField::FromMesh(*objects[0]), camera, {.alongX = alongX});
    }
    case RenderStyle::kShaded:
    case RenderStyle::kRaycastDepth:
    case RenderStyle::kRaycastNormal:
    case RenderStyle::kRaycastId:
      break;
  }
  throw InvalidInput(std::string("render: the ") + Name(options.style) + " style makes an image, not a drawing (write .png)");
}

// The shaded style: the z-buffer with the options' lights (or the headlight), ambient, material
// per object, shadow maps and depth cueing over the framed model's depth range.
Image ShadedImage(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  if (!(options.ambient >= 0) || !std::isfinite(options.ambient))
    throw InvalidInput("render: the ambient intensity must be finite and >= 0");
  Lighting lighting = Lighting::Headlight(options.towardEye, UpForViewDirection(options.towardEye));
  if (!options.lights.empty()) lighting.lights = options.lights;
  lighting.ambient = Vec3::Constant(options.ambient);
  if (options.shadows != ShadowMode::kNone)
    lighting = options.shadows == ShadowMode::kSoft ? WithShadows(lighting, objects, {.resolution = 1024, .pcf = 3})
                                                    : WithShadows(lighting, objects, {.resolution = 2048, .pcf = 0});
  if (options.depthCue) {
    double nearest = INFINITY, farthest = -INFINITY;
    for (const Mesh* m : objects)
      for (const Vec3& p : m->positions) {
        const double d = camera.CameraDepth(p);
        nearest = std::min(nearest, d);
        farthest = std::max(farthest, d);
      }
    lighting.depthCue = {.kind = DepthCue::Kind::kLinear, .farColor = Vec3::Ones(), .nearDepth = nearest,
                         .farDepth = farthest, .sigmaNear = 1.0, .sigmaFar = 0.25};
  }
  // Opaque objects first, then the transparent ones farthest first (by their box's centre).
  auto transparency = [&](std::size_t o) { return o < options.objectTransparency.size() ? options.objectTransparency[o] : 0.0; };
  std::vector<std::size_t> order(objects.size());
  std::vector<double> depth(objects.size());
  for (std::size_t o = 0; o < objects.size(); ++o) {
    order[o] = o;
    const BBox b = objects[o]->Bounds();
    depth[o] = b.Empty() ? 0.0 : camera.CameraDepth(0.5 * (b.min + b.max));
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool ta = transparency(a) > 0, tb = transparency(b) > 0;
    if (ta != tb) return tb;
    return ta && depth[a] > depth[b];
  });
  ZBuffer z(camera);
  for (std::size_t o : order) {
    Material material = options.material;
    if (o < options.objectColors.size()) {
      const Color& c = options.objectColors[o];
      const Vec3 rgb(c.r, c.g, c.b);
      material.ambient = material.ambient.cwiseProduct(rgb);
      material.diffuse = material.diffuse.cwiseProduct(rgb);
    }
    z.Draw(*objects[o], lighting, {.shading = options.shading, .material = material, .transparency = transparency(o)});
  }
  return z.GetImage();
}

bool IsRaster(RenderStyle style) {
  return style == RenderStyle::kShaded || style == RenderStyle::kRaycastDepth || style == RenderStyle::kRaycastNormal ||
         style == RenderStyle::kRaycastId;
}

Image ImageFor(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  if (options.style == RenderStyle::kRaycastDepth) return Raycast(objects, camera).DepthImage();
  if (options.style == RenderStyle::kRaycastNormal) return Raycast(objects, camera).NormalImage();
  if (options.style == RenderStyle::kRaycastId) return Raycast(objects, camera).ObjectImage(options.objectColors);
  if (!IsRaster(options.style)) {
    const Drawing d = DrawingFor(objects, camera, options);
    Image image(options.width, options.height, Color{1, 1, 1, 1});
    RasteriseDrawing(d, image, StrokesFor(options));
    return image;
  }
  return ShadedImage(objects, camera, options);
}

Camera FrameScene(const Scene& scene, const RenderOptions& o) {
  const BBox box = scene.Bounds();
  if (box.Empty()) throw InvalidInput("render: nothing to draw (the scene has no geometry)");
  return FrameBox(box, o.towardEye, o.width, o.height, {.perspective = o.perspective});
}

}  // namespace

LineStrokes StrokesFor(const RenderOptions& options) {
  if (!(options.lineWidth > 0) || !std::isfinite(options.lineWidth))
    throw InvalidInput("render: the line width must be positive, got " + std::to_string(options.lineWidth));
  LineStrokes strokes;
  strokes.drawHidden = options.style != RenderStyle::kHiddenLine;
  strokes.visibleWidth = options.lineWidth;
  strokes.outlineWidth = 1.4 * options.lineWidth;
  strokes.hiddenWidth = 0.6 * options.lineWidth;
  strokes.stroke = ToHex(options.lineColor);
  return strokes;
}

Drawing RenderDrawing(const std::vector<const Mesh*>& objects, const RenderOptions& options) {
  return DrawingFor(objects, FrameAll(objects, options), options);
}

Image RenderImage(const std::vector<const Mesh*>& objects, const RenderOptions& options) {
  return ImageFor(objects, FrameAll(objects, options), options);
}

Drawing RenderDrawing(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  for (const Mesh* m : objects) m->CheckIndices("render");
  return DrawingFor(objects, camera, options);
}

Image RenderImage(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  for (const Mesh* m : objects) m->CheckIndices("render");
  RenderOptions sized = options;
  sized.width = camera.Width();
  sized.height = camera.Height();
  return ImageFor(objects, camera, sized);
}

Drawing RenderDrawing(const Scene& scene, const RenderOptions& options) {
  const Camera camera = FrameScene(scene, options);
  const SceneMeshes meshes = TessellateForView(scene, camera);
  Drawing d = DrawingFor(meshes.Objects(), camera, options);
  d.objects = meshes.names;
  return d;
}

Image RenderImage(const Scene& scene, const RenderOptions& options) {
  const Camera camera = FrameScene(scene, options);
  const SceneMeshes meshes = TessellateForView(scene, camera);
  return ImageFor(meshes.Objects(), camera, options);
}

}  // namespace gestalt
