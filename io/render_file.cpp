#include "io/render_file.h"

#include <algorithm>
#include <cctype>

#include "io/png_writer.h"
#include "io/svg_writer.h"
#include "kernel/core/error.h"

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

// Writes what `drawing` / `image` make, by the extension of `path`, with the options' strokes.
template <typename MakeDrawing, typename MakeImage>
void WriteByExtension(const std::string& path, const RenderOptions& options, MakeDrawing&& drawing, MakeImage&& image) {
  const std::string ext = Extension(path);
  if (ext == "svg") {
    SvgOptions svg;
    static_cast<LineStrokes&>(svg) = StrokesFor(options);
    WriteSvg(path, drawing(), svg);
  } else if (ext == "png") {
    WritePng(path, image());
  } else {
    throw InvalidInput("render: cannot tell the picture format of '" + path + "' (use .svg or .png)");
  }
}

}  // namespace

void RenderToFile(const std::vector<const Mesh*>& objects, const RenderOptions& options, const std::string& path) {
  WriteByExtension(path, options, [&] { return RenderDrawing(objects, options); }, [&] { return RenderImage(objects, options); });
}

void RenderToFile(const Scene& scene, const RenderOptions& options, const std::string& path) {
  WriteByExtension(path, options, [&] { return RenderDrawing(scene, options); }, [&] { return RenderImage(scene, options); });
}

}  // namespace gestalt
