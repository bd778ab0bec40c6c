// The .csg reader's derived nodes: extrusions, hull, minkowski, offset, import, resize,
// surface, projection and text (Builder, internal/csg_builder.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/amf.h"
#include "io/dxf.h"
#include "io/internal/confined_path.h"
#include "io/internal/csg_builder.h"
#include "io/mesh_io.h"
#include "io/surface.h"
#include "io/svg_import.h"
#include "io/text_shape.h"
#include "kernel/core/error.h"
#include "kernel/ops/minkowski.h"
#include "kernel/shape2d/extrude.h"
#include "kernel/shape2d/projection.h"

namespace gestalt::internal {

Geometry Builder::LinearExtrude2(const CsgNode& n) {
  Arguments a = Args(n, {"height", "v", "center", "convexity", "twist", "slices", "scale", "file", "layer", "origin", "segments", "timestamp", GESTALT_FRAGMENT_ARGS},
                     {"height"});
  LinearExtrudeOptions o;
  o.height = a.Number("height", 100.0);
  o.center = a.Bool("center", false);
  o.twist = a.Number("twist", 0.0);
  // Clamped before the conversion (a double beyond int's range, or NaN, would be undefined
  // behaviour); Budget below refuses what the clamp still lets through.
  const double slices = a.Has("slices") ? a.Number("slices", 1.0) : 0.0;
  o.slices = std::isnan(slices) ? 0 : int(std::clamp(slices, 0.0, 1e6));
  if (const CsgValue* s = a.Find("scale")) {
    const std::vector<double> sc = a.Numbers(*s, "scale", 2, true);
    o.scale = Vec2(std::max(sc[0], 0.0), std::max(sc[1], 0.0));
  }
  o.fragments = a.Fragments();
  if (Tolerant()) o.chordal = options_.tolerance;
  // With file = ..., OpenSCAD 2021.01 extrudes the DXF drawing, read with the top's x scale.
  const Shape2d shape = a.Has("file") ? DxfFile(n, a, o.scale.x()) : Children2d(n);
  if (!std::isfinite(o.height) || !std::isfinite(o.twist) || !o.scale.allFinite()) return NotFinite(n);
  if (shape.Empty() || !(o.height > 0.0)) return {};
  // Each slice makes two triangles per contour corner; the caps about one per corner each.
  const double corners = double(shape.VertexCount());
  Budget(n, 2 * corners * (o.slices > 0 ? o.slices : LinearExtrudeSlices(shape, o)) + 2 * corners);
  return Extruded(n, [&] { return LinearExtrude(shape, o); });
}

// An extrusion's solid. One that touches itself along an edge or in a point (a top scaled to
// a segment both walls reach) is a mesh OpenSCAD 2021.01 cannot convert for CGAL ("The given
// mesh is not closed!"): as OpenSCAD, it is left out of booleans and unions with others, and
// refused alone (OpenSCAD would write the non-manifold mesh). Other failures stay errors.
Geometry Builder::Extruded(const CsgNode& n, const std::function<Solid()>& extrude) {
  try {
    const Solid s = extrude();
    if (s.Empty()) return {};
    return Geometry::Of(CsgTree::Leaf(s));
  } catch (const GeometryError& e) {
    const std::string m = e.what();
    if (m.find("non-manifold mesh") == std::string::npos && m.find("open mesh") == std::string::npos) throw;
    Geometry g{Geometry::Dim::k3d, {}, {}, "the given mesh is not closed (its walls touch: " + m.substr(m.find("Solid: ") + 7) + ")", true, n.place};
    g.csgNode = n.name;
    return g;
  }
}

Geometry Builder::RotateExtrude2(const CsgNode& n) {
  Arguments a = Args(n, {"angle", "convexity", "file", "layer", "origin", "scale", "timestamp", GESTALT_FRAGMENT_ARGS});
  RotateExtrudeOptions o;
  o.angle = a.Number("angle", 360.0);
  o.fragments = a.Fragments();
  if (Tolerant()) o.chordal = options_.tolerance;
  const Shape2d shape = a.Has("file") ? DxfFile(n, a, a.Number("scale", 1.0)) : Children2d(n);
  if (!std::isfinite(o.angle)) return NotFinite(n);
  if (shape.Empty() || o.angle == 0.0) return {};
  o.angle = std::clamp(o.angle, -360.0, 360.0);
  const double corners = double(shape.VertexCount());
  Budget(n, 2 * corners * RotateExtrudeFragments(shape, o) + 2 * corners);  // bands, and the end caps of a partial turn
  return Extruded(n, [&] { return RotateExtrude(shape, o); });
}

// The children of hull() and minkowski(), by OpenSCAD's dimension rule. OpenSCAD takes
// these operands' vertices as they are, so a repaired polyhedron counts; an open one is left
// out (with a warning: OpenSCAD would hull its points).
std::vector<Geometry> Builder::OperandsOf(const CsgNode& n) {
  std::vector<Geometry> parts;
  for (Geometry& g : Children(n.children)) {
    if (g.open) {
      Warn(g.place, "polyhedron() left out of " + n.name + "(): " + g.csgProblem);
      continue;
    }
    g.csgProblem.clear();
    parts.push_back(std::move(g));
  }
  return SameDimension(std::move(parts), n.name + "()");
}

Geometry Builder::Hull(const CsgNode& n) {
  Args(n, {});
  const std::vector<Geometry> parts = OperandsOf(n);
  if (parts.empty()) return {};
  if (parts[0].dim == Geometry::Dim::k2d) {
    std::vector<Contour2d> all;
    for (const Geometry& g : parts) all.insert(all.end(), g.shape.Contours().begin(), g.shape.Contours().end());
    return Geometry::Of(ConvexHull2d(Shape2d(all)));
  }
  std::vector<Vec3> points;
  for (const Geometry& g : parts) {
    const Mesh& m = Evaluate(g.tree).ToMesh();
    points.insert(points.end(), m.positions.begin(), m.positions.end());
  }
  const Solid h = ConvexHull(points);
  if (h.Empty()) return {};
  return Geometry::Of(CsgTree::Leaf(h));
}

Geometry Builder::MinkowskiNode(const CsgNode& n) {
  Args(n, {"convexity"});
  const std::vector<Geometry> parts = OperandsOf(n);
  if (parts.empty()) return {};
  if (parts.size() == 1) return parts[0];
  if (parts[0].dim == Geometry::Dim::k2d) {
    Shape2d acc = parts[0].shape;
    for (std::size_t i = 1; i < parts.size(); ++i) acc = Minkowski2d(acc, parts[i].shape);
    return Geometry::Of(acc);
  }
  std::vector<CsgTree> trees;
  for (const Geometry& g : parts) trees.push_back(g.tree);
  const Solid result = Minkowski(trees, {.evaluate = {.cache = options_.cache, .engine = options_.engine}});
  if (result.Empty()) return {};
  return Geometry::Of(CsgTree::Leaf(result));
}

Geometry Builder::Offset2(const CsgNode& n) {
  Arguments a = Args(n, {"r", "delta", "chamfer", GESTALT_FRAGMENT_ARGS}, {"r"});
  OffsetOptions o;
  if (a.Has("r")) {
    o.kind = OffsetOptions::Kind::kRound;
    o.amount = a.Number("r", 0.0);
    if (a.Has("delta")) Fail(n.place, "offset(): give r or delta, not both");
  } else {
    o.kind = OffsetOptions::Kind::kDelta;
    o.amount = a.Number("delta", 1.0);
    o.chamfer = a.Bool("chamfer", false);
  }
  o.fragments = a.Fragments();
  if (Tolerant()) o.chordal = options_.tolerance;
  const Shape2d shape = Children2d(n);
  if (!std::isfinite(o.amount)) return NotFinite(n);
  if (shape.Empty()) return {};
  const Shape2d out = Offset(shape, o);
  if (out.Empty()) return {};
  return Geometry::Of(out);
}

std::string Builder::PathOf(const std::string& name) const {
  std::filesystem::path p(name);
  if (p.is_relative()) p = std::filesystem::path(base_) / p;
  return p.string();
}

// The file = argument as a path against the .csg's folder; empty (with OpenSCAD's warning)
// when it is missing or cannot be opened. Untrusted references stay inside the .csg's folder
// and CsgReadOptions::importFolders: one that leaves them is refused (io/internal/confined_path.h).
std::string Builder::FileOf(const CsgNode& n, const Arguments& a) const {
  const std::string name = a.String("file");
  if (name.empty()) {
    Warn(n.place, n.name + "() without a file: nothing made (as OpenSCAD)");
    return {};
  }
  const std::string path = PathOf(name);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    Warn(n.place, n.name + "(): cannot open '" + path + "': nothing made (as OpenSCAD)");
    return {};
  }
  try {
    return ConfinedPath(base_, name, options_.importFolders);
  } catch (const Error& e) {
    Fail(n.place, n.name + "(): " + e.what());
  }
}

// The DXF drawing of file = ..., layer = ..., origin = ... at `scale` (OpenSCAD's DxfData).
Shape2d Builder::DxfFile(const CsgNode& n, const Arguments& a, double scale) {
  const std::string path = FileOf(n, a);
  if (path.empty()) return {};
  DxfOptions o;
  o.layer = a.String("layer");
  if (const CsgValue* v = a.Find("origin")) {
    const std::vector<double> xy = a.Numbers(*v, "origin", 2, false);
    o.origin = Vec2(xy[0], xy[1]);
  }
  o.scale = scale;
  o.fragments = a.Fragments();
  return ReadDxf(path, o, [&](const std::string& m) { Warn(n.place, m); });
}

Geometry Builder::Import(const CsgNode& n) {
  Arguments a = Args(n, {"file", "layer", "origin", "scale", "convexity", "timestamp", "id", "dpi", "center", GESTALT_FRAGMENT_ARGS}, {"file"});
  const std::string path = FileOf(n, a);
  if (path.empty()) return {};
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".dxf") {
    const Shape2d shape = DxfFile(n, a, a.Number("scale", 1.0));
    if (shape.Empty()) return {};
    return Geometry::Of(shape);
  }
  if (ext == ".svg") {
    SvgImportOptions o;
    o.dpi = a.Number("dpi", 72.0);
    if (!(o.dpi >= 0.001) || !std::isfinite(o.dpi)) {
      Warn(n.place, "import(): invalid dpi: 72 used (as OpenSCAD)");
      o.dpi = 72.0;
    }
    o.center = a.Bool("center", false);
    const Shape2d shape = ReadSvg(path, o, [&](const std::string& m) { Warn(n.place, m); });
    if (shape.Empty()) return {};
    return Geometry::Of(shape);
  }
  if (ext == ".amf") {  // OpenSCAD 2021.01 unites the objects
    std::vector<CsgTree> objects;
    for (const Mesh& m : ReadAmf(path, [&](const std::string& w) { Warn(n.place, w); }))
      if (!m.Empty()) objects.push_back(LeafOf(m));
    if (objects.empty()) return {};
    return Geometry::Of(objects.size() == 1 ? objects[0] : CsgTree::Union(std::move(objects)));
  }
  if (ext != ".stl" && ext != ".off" && ext != ".3mf") {
    Warn(n.place, "import(): unsupported file format '" + ext + "' (OpenSCAD 2021.01 imports STL, OFF, AMF, 3MF, DXF and SVG): nothing made (as OpenSCAD)");
    return {};
  }
  Mesh mesh = ReadMesh(path, {.limits = options_.limits});
  if (mesh.Empty()) return {};
  Budget(n, double(mesh.TriangleCount()));
  return Geometry::Of(LeafOf(mesh));
}

// text(): the .csg holds every parameter after OpenSCAD's detection of script and direction;
// the Bezier pieces get OpenSCAD's chord count from size and $fn/$fa/$fs (also when a
// tolerance is set: glyphs are OpenSCAD's shapes).
Geometry Builder::Text2(const CsgNode& n) {
  Arguments a = Args(n, {"text", "size", "font", "spacing", "direction", "language", "script", "halign", "valign", GESTALT_FRAGMENT_ARGS},
                     {"text", "size", "font"});
  TextOptions o;
  o.text = a.String("text");
  o.size = a.Number("size", 10.0);
  o.font = a.String("font");
  o.spacing = a.Number("spacing", 1.0);
  o.direction = a.String("direction");
  if (a.Has("language")) o.language = a.String("language");
  o.script = a.String("script");
  if (a.Has("halign")) o.halign = a.String("halign");
  if (a.Has("valign")) o.valign = a.String("valign");
  if (!std::isfinite(o.size) || !std::isfinite(o.spacing)) return NotFinite(n);
  o.segments = TextSegments(o.size, a.Fragments());
  const Shape2d shape = TextShape(o, [&](const std::string& m) { Warn(n.place, m); });
  if (shape.Empty()) return {};
  return Geometry::Of(shape);
}

// resize(newsize, auto): OpenSCAD's PolySet::resize: scale factor newsize / size per axis
// where newsize > 0, else 1, or with auto that of the largest newsize's axis.
Geometry Builder::Resize(const CsgNode& n) {
  Arguments a = Args(n, {"newsize", "auto", "convexity"});
  std::vector<double> size{0, 0, 0};
  if (const CsgValue* v = a.Find("newsize")) size = a.Numbers(*v, "newsize", 3, true);
  std::vector<bool> autosize{false, false, false};
  if (const CsgValue* v = a.Find("auto")) {
    if (v->kind == Kind::kVector) {
      for (std::size_t i = 0; i < std::min<std::size_t>(3, v->items.size()); ++i) autosize[i] = a.Truth(v->items[i], "auto");
    } else {
      autosize.assign(3, a.Truth(*v, "auto"));
    }
  }
  Geometry g = GroupOf(n);
  if (g.dim == Geometry::Dim::kNone) return g;
  const int dims = g.dim == Geometry::Dim::k3d ? 3 : 2;
  BBox box;
  if (dims == 3) {
    if (g.open) return g;
    box = Evaluate(g.tree).Bounds();
  } else {
    box = g.shape.Bounds();
  }
  if (box.Empty()) return g;
  const Vec3 extent = box.max - box.min;
  int largest = 0;
  for (int i = 1; i < dims; ++i)
    if (size[std::size_t(i)] > size[std::size_t(largest)]) largest = i;
  Vec3 scale(1, 1, 1);
  for (int i = 0; i < dims; ++i)
    if (size[std::size_t(i)] > 0) scale[i] = size[std::size_t(i)] / extent[i];
  Vec3 factor = scale;
  for (int i = 0; i < dims; ++i)
    if (autosize[std::size_t(i)] && !(size[std::size_t(i)] > 0)) factor[i] = scale[largest];
  if (!factor.allFinite() || factor.prod() == 0.0) {
    Warn(n.place, "resize() of an object without extent along a resized axis: object left as it is");
    return g;
  }
  if (dims == 3) {
    Geometry out = g;
    out.tree = g.tree.Transformed(Transform::Scale(factor));
    return out;
  }
  Affine2d t;
  t.linear << factor.x(), 0, 0, factor.y();
  return Geometry::Of(g.shape.Transformed(t));
}

Geometry Builder::Surface(const CsgNode& n) {
  Arguments a = Args(n, {"file", "center", "invert", "convexity", "timestamp"}, {"file"});
  const std::string name = a.String("file");
  if (name.empty()) {
    Warn(n.place, "surface() without a file: nothing made (as OpenSCAD)");
    return {};
  }
  std::string path = PathOf(name);  // a missing file: ReadHeightMap says so, as before
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {
    try {  // untrusted references stay inside the .csg's folder (and importFolders)
      path = ConfinedPath(base_, name, options_.importFolders);
    } catch (const Error& e) {
      Fail(n.place, std::string("surface(): ") + e.what());
    }
  }
  const HeightMap map = ReadHeightMap(path, a.Bool("invert", false), [&](const std::string& m) { Warn(n.place, m); });
  Budget(n, 2.0 * map.rows * map.columns);  // two triangles per cell (PNG: width x height from its header)
  const Mesh mesh = SurfaceMesh(map, a.Bool("center", false));
  if (mesh.Empty()) return {};
  return Geometry::Of(LeafOf(mesh));
}

Geometry Builder::ProjectionNode(const CsgNode& n) {
  Arguments a = Args(n, {"cut", "convexity"});
  const bool cut = a.Bool("cut", false);
  std::vector<Geometry> parts;
  for (Geometry& g : Children(n.children)) {
    if (g.dim == Geometry::Dim::k2d) {
      Warn(g.place, "ignoring 2D object in the 3D operation projection()");
      continue;
    }
    parts.push_back(std::move(g));
  }
  const Geometry g = Combine(std::move(parts), "projection()");
  if (g.dim != Geometry::Dim::k3d || g.open) return {};
  const Shape2d s = Projection(Evaluate(g.tree), cut);
  if (s.Empty()) return {};
  return Geometry::Of(s);
}

}  // namespace gestalt::internal
