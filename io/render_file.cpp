#include "io/render_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <sstream>

#include "io/png_writer.h"
#include "io/svg_writer.h"
#include "kernel/core/error.h"
#include "render/framing.h"
#include "render/heightfield.h"
#include "render/hidden_line.h"
#include "render/painter.h"
#include "render/raster_lines.h"
#include "render/color_model.h"
#include "render/raycast.h"
#include "render/shadow_map.h"
#include "render/scene_render.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

std::string Extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

Camera FrameAll(const std::vector<const Mesh*>& objects, const RenderOptions& o) {
  BBox box;
  for (const Mesh* m : objects) {
    m->CheckIndices("render");
    box.Add(m->Bounds());
  }
  if (box.Empty()) throw InvalidInput("render: nothing to draw (no vertices)");
  return FrameBox(box, o.towardEye, o.width, o.height, {.perspective = o.perspective});
}

// "#rrggbb" as the Image's colour (byte / 255 per channel, as WritePng stores it).
Color HexColor(const std::string& hex) {
  unsigned v = 0;
  const bool ok = hex.size() == 7 && hex[0] == '#' &&
                  std::all_of(hex.begin() + 1, hex.end(), [](unsigned char c) { return std::isxdigit(c); });
  if (!ok) throw InvalidInput("render: stroke colour '" + hex + "' is not #rrggbb");
  v = static_cast<unsigned>(std::stoul(hex.substr(1), nullptr, 16));
  return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1.0f};
}

std::vector<double> DashArray(const std::string& text) {
  std::vector<double> dashes;
  std::istringstream in(text);
  for (double v; in >> v;) dashes.push_back(v);
  return dashes;
}

// The drawing as the SVG writer strokes it (io/svg_writer.h LineStroke, PaintOrder, round caps
// and joins), so the PNG and a browser's picture of the SVG agree.
void Rasterise(const Drawing& d, Image& image, const SvgOptions& svg) {
  for (const FilledPolygon& p : d.polygons) FillPolygon(image, {p.points}, p.fill);
  std::vector<const Polyline*> lines;
  for (const Polyline& line : d.lines)
    if (line.points.size() >= 2 && (line.kind == LineKind::kVisible || svg.drawHidden)) lines.push_back(&line);
  std::stable_sort(lines.begin(), lines.end(), [](const Polyline* a, const Polyline* b) { return PaintOrder(*a) < PaintOrder(*b); });
  for (const Polyline* line : lines) {
    const Stroke stroke = LineStroke(svg, line->kind, line->edgeClass);
    LineStyle style;
    style.color = HexColor(stroke.color);
    style.width = stroke.width;
    style.dashes = DashArray(stroke.dash);
    style.roundCaps = true;
    DrawPolyline(image, line->points, style);
  }
}

}  // namespace

namespace {

SvgOptions SvgFor(const RenderOptions& options) {
  if (!(options.lineWidth > 0) || !std::isfinite(options.lineWidth))
    throw InvalidInput("render: the line width must be positive, got " + std::to_string(options.lineWidth));
  SvgOptions svg;
  svg.drawHidden = options.style != RenderStyle::kHiddenLine;
  svg.visibleWidth = options.lineWidth;
  svg.outlineWidth = 1.4 * options.lineWidth;
  svg.hiddenWidth = 0.6 * options.lineWidth;
  svg.stroke = ToHex(options.lineColor);
  return svg;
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
    Rasterise(d, image, SvgFor(options));
    return image;
  }
  return ShadedImage(objects, camera, options);
}

Camera FrameScene(const Scene& scene, const RenderOptions& o) {
  const BBox box = scene.Bounds();
  if (box.Empty()) throw InvalidInput("render: nothing to draw (the scene has no geometry)");
  return FrameBox(box, o.towardEye, o.width, o.height, {.perspective = o.perspective});
}

// Writes what `drawing` / `image` make, by the extension of `path`.
template <typename MakeDrawing, typename MakeImage>
void WriteByExtension(const std::string& path, const RenderOptions& options, MakeDrawing&& drawing, MakeImage&& image) {
  const std::string ext = Extension(path);
  if (ext == "svg") {
    WriteSvg(path, drawing(), SvgFor(options));
  } else if (ext == "png") {
    WritePng(path, image());
  } else {
    throw InvalidInput("render: cannot tell the picture format of '" + path + "' (use .svg or .png)");
  }
}

}  // namespace

Drawing RenderDrawing(const std::vector<const Mesh*>& objects, const RenderOptions& options) {
  return DrawingFor(objects, FrameAll(objects, options), options);
}

Image RenderImage(const std::vector<const Mesh*>& objects, const RenderOptions& options) {
  return ImageFor(objects, FrameAll(objects, options), options);
}

void RenderToFile(const std::vector<const Mesh*>& objects, const RenderOptions& options, const std::string& path) {
  WriteByExtension(path, options, [&] { return RenderDrawing(objects, options); }, [&] { return RenderImage(objects, options); });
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

void RenderToFile(const Scene& scene, const RenderOptions& options, const std::string& path) {
  WriteByExtension(path, options, [&] { return RenderDrawing(scene, options); }, [&] { return RenderImage(scene, options); });
}

}  // namespace gestalt
