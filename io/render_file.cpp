#include "io/render_file.h"

#include <algorithm>
#include <cctype>

#include "io/png_writer.h"
#include "io/svg_writer.h"
#include "kernel/core/error.h"
#include "render/framing.h"
#include "render/hidden_line.h"
#include "render/painter.h"
#include "render/raster_lines.h"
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

void Rasterise(const Drawing& d, Image& image) {
  for (const FilledPolygon& p : d.polygons) FillPolygon(image, {p.points}, p.fill);
  for (const Polyline& line : d.lines) {
    LineStyle style;
    if (line.kind == LineKind::kHidden) {
      style.color = Color::Gray(0.35f);
      style.width = 0.8;
      style.dashes = {4, 3};
    } else {
      style.width = line.edgeClass == EdgeClass::kCrease ? 1.0 : 1.4;
    }
    DrawPolyline(image, line.points, style);
  }
}

}  // namespace

RenderStyle ParseRenderStyle(const std::string& text) {
  if (text == "hidden-line") return RenderStyle::kHiddenLine;
  if (text == "hidden-dashed") return RenderStyle::kHiddenDashed;
  if (text == "painter") return RenderStyle::kPainter;
  if (text == "shaded") return RenderStyle::kShaded;
  throw InvalidInput("unknown render style '" + text + "' (hidden-line, hidden-dashed, painter, shaded)");
}

const char* Name(RenderStyle style) {
  switch (style) {
    case RenderStyle::kHiddenLine: return "hidden-line";
    case RenderStyle::kHiddenDashed: return "hidden-dashed";
    case RenderStyle::kPainter: return "painter";
    case RenderStyle::kShaded: return "shaded";
  }
  return "hidden-dashed";
}

namespace {

Drawing DrawingFor(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  HiddenLineOptions lines;
  switch (options.style) {
    case RenderStyle::kHiddenLine:
    case RenderStyle::kHiddenDashed:
      lines.keepHidden = options.style == RenderStyle::kHiddenDashed;
      return HiddenLineDrawing(objects, camera, lines);
    case RenderStyle::kPainter:
      return Paint(objects, camera).drawing;
    case RenderStyle::kShaded:
      break;
  }
  throw InvalidInput("render: the shaded style makes an image, not a drawing (write .png)");
}

Image ImageFor(const std::vector<const Mesh*>& objects, const Camera& camera, const RenderOptions& options) {
  if (options.style != RenderStyle::kShaded) {
    const Drawing d = DrawingFor(objects, camera, options);
    Image image(options.width, options.height, Color{1, 1, 1, 1});
    Rasterise(d, image);
    return image;
  }
  ZBuffer z(camera);
  const Lighting light = Lighting::Headlight(options.towardEye, UpForViewDirection(options.towardEye));
  for (const Mesh* m : objects) z.Draw(*m, light, {.shading = Shading::kPhong});
  return z.GetImage();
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
    SvgOptions svg;
    svg.drawHidden = options.style != RenderStyle::kHiddenLine;
    WriteSvg(path, drawing(), svg);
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
