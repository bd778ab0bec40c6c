// How a notebook shows a part: _repr_svg_ (hidden-line drawing) and _repr_png_ (shaded) on every
// result that is a solid or a mesh (Mesh, Solid, CsgTree, Tessellated, PatchMesh, LevelSetMesh,
// TerrainTessellated), both from the iso view at 480 x 360 as `gestalt render` draws them.
// An empty shape has no picture (None: the notebook prints its repr).
#include <string>

#include "io/png_writer.h"
#include "io/svg_writer.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "python/common.h"
#include "render/render_view.h"

namespace gestalt::python {
namespace {

// The mesh of a displayable object (a reference into it, or into `keep` for computed ones).
const Mesh& DisplayMesh(py::handle x, Mesh& keep) {
  if (py::isinstance<Mesh>(x)) return Checked(x.cast<const Mesh&>(), "display");
  if (py::isinstance<Solid>(x)) return x.cast<const Solid&>().ToMesh();
  if (py::isinstance<CsgTree>(x)) return keep = x.cast<const CsgTree&>().Evaluate().ToMesh();
  return Checked(x.attr("mesh").cast<const Mesh&>(), "display");
}

RenderOptions DisplayOptions(RenderStyle style) {
  RenderOptions o;
  o.style = style;
  o.width = 480;
  o.height = 360;
  return o;
}

py::object Svg(py::handle x) {
  Mesh keep;
  const Mesh& mesh = DisplayMesh(x, keep);
  if (mesh.Empty()) return py::none();
  std::string svg;
  {
    py::gil_scoped_release release;
    svg = SvgString(RenderDrawing({&mesh}, DisplayOptions(RenderStyle::kHiddenLine)));
  }
  return py::str(svg);
}

py::object Png(py::handle x) {
  Mesh keep;
  const Mesh& mesh = DisplayMesh(x, keep);
  if (mesh.Empty()) return py::none();
  std::string png;
  {
    py::gil_scoped_release release;
    png = EncodePng(RenderImage({&mesh}, DisplayOptions(RenderStyle::kShaded)));
  }
  return py::bytes(png);
}

}  // namespace

void BindDisplay(py::module_& m) {
  for (const char* name : {"Mesh", "Solid", "CsgTree", "Tessellated", "PatchMesh", "LevelSetMesh", "TerrainTessellated"}) {
    py::object cls = m.attr(name);
    cls.attr("_repr_svg_") = py::cpp_function(&Svg, py::name("_repr_svg_"), py::is_method(cls),
                                              "The hidden-line drawing (SVG text) a notebook shows; None when empty.");
    cls.attr("_repr_png_") = py::cpp_function(&Png, py::name("_repr_png_"), py::is_method(cls),
                                              "The shaded picture (PNG bytes) a notebook shows; None when empty.");
  }
}

}  // namespace gestalt::python
