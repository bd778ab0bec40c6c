// The .csg reader: the rules common to all nodes, booleans, transforms and primitives
// (internal/csg_builder.h), and the entry points.
#include "io/csg_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <set>

#include "io/internal/csg_builder.h"
#include "io/internal/csg_polyhedron.h"
#include "io/internal/whole_file.h"
#include "kernel/core/error.h"
#include "kernel/core/limits.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace internal {

CsgDesign Builder::Build(const std::vector<CsgNode>& nodes) {
  const Geometry g = Group(nodes, CsgPlace{1, 1});
  CsgDesign d;
  if (g.dim == Geometry::Dim::k3d) {
    if (g.open) Fail(g.place, g.csgNode + "(): " + g.csgProblem + ": no solid can be made of it");
    d.dimension = CsgDesign::Dimension::k3d;
    d.tree = g.tree;
  } else if (g.dim == Geometry::Dim::k2d) {
    d.dimension = CsgDesign::Dimension::k2d;
    d.shape = g.shape;
  }
  return d;
}

void Builder::Fail(const CsgPlace& at, const std::string& message) const {
  throw ParseError(FileLocation{.file = file_, .line = at.line, .column = at.column}, message);
}

void Builder::Warn(const CsgPlace& at, const std::string& message) const {
  const std::string text = file_ + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": warning: " + message;
  if (options_.warn) {
    options_.warn(text);
  } else {
    std::fprintf(stderr, "%s\n", text.c_str());
  }
}

std::string Builder::Where(const CsgNode& n) const {
  return file_ + ":" + std::to_string(n.place.line) + ":" + std::to_string(n.place.column) + ": " + n.name + "()";
}

Arguments Builder::Args(const CsgNode& n, std::initializer_list<const char*> known, std::initializer_list<const char*> positional) const {
  return Arguments(n, file_, warn_, known, positional);
}

// The children that are not skipped ('%', '*'), evaluated.
std::vector<Geometry> Builder::Children(const std::vector<CsgNode>& nodes) {
  std::vector<Geometry> out;
  for (const CsgNode& n : nodes) {
    if (n.modifier == '%' || n.modifier == '*') continue;
    out.push_back(Node(n));
    out.back().place = n.place;
  }
  return out;
}

// OpenSCAD's rule for an operation's children (GeometryEvaluator::applyToChildren): the
// first child with geometry sets the dimension; children of the other dimension are
// ignored with a warning. With `csg` (an operation that converts its children for CGAL:
// more than one child), polyhedra OpenSCAD cannot convert are left out too. Returns the
// kept children; a child left out of a difference's first place empties it (`firstLost`).
std::vector<Geometry> Builder::SameDimension(std::vector<Geometry> parts, const std::string& what, bool* firstLost) {
  std::vector<Geometry> out;
  Geometry::Dim dim = Geometry::Dim::kNone;
  std::size_t withGeometry = 0;
  for (const Geometry& g : parts) withGeometry += g.dim != Geometry::Dim::kNone;
  bool first = true;
  for (Geometry& g : parts) {
    if (g.dim == Geometry::Dim::kNone) continue;
    if (dim == Geometry::Dim::kNone) dim = g.dim;
    if (g.dim != dim) {
      Warn(g.place, std::string("ignoring ") + (g.dim == Geometry::Dim::k2d ? "2D" : "3D") + " object in " + what +
                        " (its first object is " + (dim == Geometry::Dim::k2d ? "2D" : "3D") + "; mixing 2D and 3D objects is not supported)");
      continue;
    }
    if (withGeometry > 1 && !g.csgProblem.empty()) {
      Warn(g.place, g.csgNode + "() left out of " + what + ": " + g.csgProblem + " (as OpenSCAD, which cannot convert it)");
      if (first && firstLost) *firstLost = true;
      first = false;
      continue;
    }
    first = false;
    out.push_back(std::move(g));
  }
  return out;
}

Geometry Builder::Combine(std::vector<Geometry> parts, const std::string& what) {
  parts = SameDimension(std::move(parts), what);
  if (parts.empty()) return {};
  if (parts.size() == 1) return parts[0];
  if (parts[0].dim == Geometry::Dim::k3d) {
    std::vector<CsgTree> trees;
    for (Geometry& g : parts) trees.push_back(std::move(g.tree));
    return Geometry::Of(CsgTree::Union(std::move(trees)));
  }
  std::vector<Shape2d> shapes;
  for (Geometry& g : parts) shapes.push_back(std::move(g.shape));
  return Geometry::Of(UnionAll(shapes));
}

Geometry Builder::Group(const std::vector<CsgNode>& nodes, const CsgPlace& at) {
  Geometry g = Combine(Children(nodes), "the top level");
  g.place = g.csgProblem.empty() ? at : g.place;
  return g;
}

Geometry Builder::GroupOf(const CsgNode& n) {
  Geometry g = Combine(Children(n.children), n.name + "()");
  if (g.csgProblem.empty()) g.place = n.place;
  return g;
}

// The children of a 2D operation (extrusions, offset): 3D ones ignored with a warning.
Shape2d Builder::Children2d(const CsgNode& n) {
  std::vector<Geometry> parts;
  for (Geometry& g : Children(n.children)) {
    if (g.dim == Geometry::Dim::k3d) {
      Warn(g.place, "ignoring 3D object in the 2D operation " + n.name + "()");
      continue;
    }
    parts.push_back(std::move(g));
  }
  return Combine(std::move(parts), n.name + "()").shape;
}

Geometry Builder::Node(const CsgNode& n) {
  try {
    return NodeUnchecked(n);
  } catch (const InvalidInput& e) {
    Fail(n.place, n.name + "(): " + e.what());
  } catch (const GeometryError& e) {
    const std::string m = e.what();
    if (m.rfind(file_ + ":", 0) == 0) throw;  // already placed by a child
    throw GeometryError(Where(n) + ": " + m);
  }
}

Geometry Builder::NodeUnchecked(const CsgNode& n) {
  const std::string& k = n.name;
  if (k == "group" || k == "union" || k == "render" || k == "color") {
    if (k == "render") Args(n, {"convexity"});
    if (k == "color") Args(n, {"c", "alpha"}, {"c", "alpha"});
    if (k == "group" || k == "union") Args(n, {});
    return GroupOf(n);
  }
  if (k == "difference" || k == "intersection") return Boolean(n);
  if (k == "multmatrix") return Multmatrix(n);
  if (k == "cube") return Cube(n);
  if (k == "sphere") return Sphere(n);
  if (k == "cylinder") return Cylinder(n);
  if (k == "polyhedron") return Polyhedron(n);
  if (k == "square") return Square2(n);
  if (k == "circle") return Circle2(n);
  if (k == "polygon") return Polygon2(n);
  if (k == "linear_extrude") return LinearExtrude2(n);
  if (k == "rotate_extrude") return RotateExtrude2(n);
  if (k == "hull") return Hull(n);
  if (k == "minkowski") return MinkowskiNode(n);
  if (k == "offset") return Offset2(n);
  if (k == "import") return Import(n);
  if (k == "resize") return Resize(n);
  if (k == "surface") return Surface(n);
  if (k == "projection") return ProjectionNode(n);
  if (k == "text") return Text2(n);
  // OpenSCAD 2021.01 ignores a module it does not know, with its children, and warns.
  const bool later = k == "fill" || k == "roof";
  Warn(n.place, "ignoring unknown module '" + k + "'" +
                    (later ? " (" + k + "() came after OpenSCAD 2021.01, which ignores it)" : "") +
                    " and its children: nothing made (as OpenSCAD 2021.01)");
  return {};
}

Geometry Builder::Boolean(const CsgNode& n) {
  Args(n, {});
  bool firstLost = false;
  std::vector<Geometry> parts = SameDimension(Children(n.children), n.name + "()", &firstLost);
  const bool diff = n.name == "difference";
  if (parts.empty() || (diff && firstLost)) return {};
  if (parts.size() == 1) return parts[0];
  if (parts[0].dim == Geometry::Dim::k2d) {
    Shape2d acc = parts[0].shape;
    for (std::size_t i = 1; i < parts.size(); ++i) acc = diff ? Difference(acc, parts[i].shape) : Intersection(acc, parts[i].shape);
    return Geometry::Of(acc);
  }
  std::vector<CsgTree> rest;
  for (std::size_t i = 1; i < parts.size(); ++i) rest.push_back(parts[i].tree);
  if (diff) return Geometry::Of(CsgTree::Difference(parts[0].tree, std::move(rest)));
  rest.insert(rest.begin(), parts[0].tree);
  return Geometry::Of(CsgTree::Intersection(std::move(rest)));
}

// multmatrix: OpenSCAD keeps the identity's entry where a row or an entry is missing or not
// a number, and removes the object (with a warning) for a matrix with inf or NaN, or one
// that flattens it (determinant 0 of the 3x3 part in 3D, of the 2x2 part in 2D).
Geometry Builder::Multmatrix(const CsgNode& n) {
  Arguments a = Args(n, {"m"}, {"m"});
  const CsgValue* v = a.Find("m");
  Mat4 m = Mat4::Identity();
  if (v) {
    if (v->kind != Kind::kVector) a.WrongType(*v, "m", "a 4x4 matrix (a vector of rows)");
    for (std::size_t r = 0; r < std::min<std::size_t>(v->items.size(), 4); ++r) {
      const CsgValue& row = v->items[r];
      if (row.kind != Kind::kVector) continue;
      for (std::size_t c = 0; c < std::min<std::size_t>(row.items.size(), 4); ++c) {
        if (row.items[c].kind == Kind::kNumber) m(Eigen::Index(r), Eigen::Index(c)) = row.items[c].number;
      }
    }
  }
  Geometry g = GroupOf(n);
  if (g.dim == Geometry::Dim::kNone) return g;
  if (!m.allFinite()) {
    Warn(n.place, "the transformation matrix contains NaN or infinity: object removed (as OpenSCAD)");
    return {};
  }
  if (g.dim == Geometry::Dim::k3d) {
    const Mat3 linear = m.topLeftCorner<3, 3>();
    const double big = linear.cwiseAbs().maxCoeff();  // judged at unit size: a 1e-300 scale is not 0
    if (big == 0.0 || (linear / big).determinant() == 0.0) {
      Warn(n.place, "scaling a 3D object with 0: object removed (as OpenSCAD)");
      return {};
    }
    Geometry out = g;
    out.tree = g.tree.Transformed(Transform::FromMatrix(m));
    return out;
  }
  Affine2d t;
  t.linear << m(0, 0), m(0, 1), m(1, 0), m(1, 1);
  t.translation = Vec2(m(0, 3), m(1, 3));
  const double big2 = t.linear.cwiseAbs().maxCoeff();
  if (big2 == 0.0 || (t.linear / big2).determinant() == 0.0) {
    Warn(n.place, "scaling a 2D object with 0: object removed (as OpenSCAD)");
    return {};
  }
  return Geometry::Of(g.shape.Transformed(t));
}

Geometry Builder::NotFinite(const CsgNode& n) {
  Warn(n.place, n.name + "() with an infinite or NaN size makes nothing (as OpenSCAD)");
  return {};
}

void Builder::Budget(const CsgNode& n, double triangles) {
  const Limits& l = options_.limits;
  if (!(triangles <= double(l.primitiveTriangles))) {
    Fail(n.place, n.name + "() would make ~" + Grouped(std::uint64_t(std::min(triangles, 1e19))) + " triangles" +
                      LimitHint(l.primitiveTriangles, "triangles per primitive", "--max-primitive-triangles", "primitive_triangles"));
  }
  leafTriangles_ += triangles;
  if (!(leafTriangles_ <= double(l.triangles))) {
    Fail(n.place, n.name + "() brings the design's primitives to ~" + Grouped(std::uint64_t(std::min(leafTriangles_, 1e19))) +
                      " triangles" + LimitHint(l.triangles, "triangles", "--max-triangles", "triangles"));
  }
}

Geometry Builder::Cube(const CsgNode& n) {
  Arguments a = Args(n, {"size", "center"}, {"size", "center"});
  std::vector<double> s{1, 1, 1};
  if (const CsgValue* v = a.Find("size")) {
    bool numbers = v->kind == Kind::kNumber || (v->kind == Kind::kVector && v->items.size() == 3);
    for (const CsgValue& item : v->items) numbers &= item.kind == Kind::kNumber;
    if (numbers) {
      s = a.Numbers(*v, "size", 3, true);
    } else {
      Warn(v->place, "cube(): size is not a number or a vector of 3 numbers: cube(size = 1) (as OpenSCAD)");
    }
  }
  const bool center = a.Bool("center", false);
  if (!Finite(s)) return NotFinite(n);
  if (s[0] <= 0 || s[1] <= 0 || s[2] <= 0) return {};  // OpenSCAD makes nothing
  return Geometry::Of(LeafOf(Box(Vec3(s[0], s[1], s[2]), center)));
}

Geometry Builder::Sphere(const CsgNode& n) {
  Arguments a = Args(n, {"r", "d", GESTALT_FRAGMENT_ARGS}, {"r"});
  double r = a.Number("r", 1.0);
  if (a.Has("d")) r = a.Number("d", 2.0) / 2.0;
  if (!std::isfinite(r)) return NotFinite(n);
  if (!(r > 0.0)) return {};
  if (Tolerant()) {
    // A geodesic sphere within chordal error t has triangles of circumradius ~sqrt(2 r t):
    // about 4.8 r / t of them.
    const double t = std::min(options_.tolerance, r / 2);
    Budget(n, 4.8 * r / t);
    return Geometry::Of(LeafOf(gestalt::Sphere(r, Tolerance::Chordal(t)).mesh));
  }
  const double fragments = OpenScadFragmentCount(r, a.Fragments()), rings = std::floor((fragments + 1) / 2);
  Budget(n, 2 * fragments * (rings - 1) + 2 * (fragments - 2));  // OpenScadSphere's bands and caps
  return Geometry::Of(LeafOf(OpenScadSphere(r, a.Fragments())));
}

Geometry Builder::Cylinder(const CsgNode& n) {
  Arguments a = Args(n, {"h", "r", "r1", "r2", "d", "d1", "d2", "center", GESTALT_FRAGMENT_ARGS}, {"h", "r1", "r2", "center"});
  const double h = a.Number("h", 1.0);
  double r = a.Number("r", 1.0);
  if (a.Has("d")) r = a.Number("d", 2.0) / 2.0;
  double r1 = a.Number("r1", r), r2 = a.Number("r2", r);
  if (a.Has("d1")) r1 = a.Number("d1", 2.0) / 2.0;
  if (a.Has("d2")) r2 = a.Number("d2", 2.0) / 2.0;
  const bool center = a.Bool("center", false);
  if (!Finite({h, r1, r2})) return NotFinite(n);
  if (!(h > 0.0) || r1 < 0 || r2 < 0 || (r1 <= 0 && r2 <= 0)) return {};
  if (Tolerant()) {
    const double rmax = std::max(r1, r2);
    const Tolerance tol = Tolerance::Chordal(std::min(options_.tolerance, rmax / 2));
    Budget(n, 4 * std::numbers::pi / std::acos(1 - tol.chordal / rmax));  // 4 triangles per side segment
    if (r1 == r2) return Geometry::Of(LeafOf(gestalt::Cylinder(r1, h, tol, center).mesh));
    return Geometry::Of(LeafOf(Cone(r1, r2, h, tol, center).mesh));
  }
  const double fragments = OpenScadFragmentCount(std::max(r1, r2), a.Fragments());
  Budget(n, r1 > 0 && r2 > 0 ? 4 * fragments - 4 : 2 * fragments - 2);  // OpenScadCylinder's side and caps
  return Geometry::Of(LeafOf(OpenScadCylinder(h, r1, r2, center, a.Fragments())));
}

// polyhedron(): OpenSCAD reports bad points or indices as errors and makes nothing; so do we
// (with a warning). The mesh is repaired as internal/csg_polyhedron.h says.
Geometry Builder::Polyhedron(const CsgNode& n) {
  Arguments a = Args(n, {"points", "faces", "triangles", "convexity"}, {"points", "faces", "convexity"});
  const CsgValue* pv = a.Find("points");
  const CsgValue* fv = a.Find("faces");
  if (!fv) fv = a.Find("triangles");
  auto nothing = [&](const CsgPlace& at, const std::string& why) {
    Warn(at, "polyhedron(): " + why + ": nothing made (as OpenSCAD)");
    return Geometry{};
  };
  if (!pv || pv->kind != Kind::kVector) return nothing(n.place, "'points' is not a vector of 3D points");
  if (!fv || fv->kind != Kind::kVector) return nothing(n.place, "'faces' is not a vector of faces");
  std::vector<Vec3> points;
  for (const CsgValue& p : pv->items) {
    bool ok = p.kind == Kind::kVector && p.items.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) ok = p.items[i].kind == Kind::kNumber && std::isfinite(p.items[i].number);
    if (!ok) return nothing(p.place, "point " + std::to_string(points.size()) + " is not a vector of 3 finite numbers");
    points.emplace_back(p.items[0].number, p.items[1].number, p.items[2].number);
  }
  std::vector<std::vector<std::uint32_t>> faces;
  for (const CsgValue& f : fv->items) {
    if (f.kind != Kind::kVector) return nothing(f.place, "a face is not a vector of point indices");
    std::vector<std::uint32_t> face;
    for (const CsgValue& i : f.items) {
      const double d = i.kind == Kind::kNumber ? i.number : -1.0;
      if (!(d >= 0) || d >= double(points.size()) || d != std::floor(d)) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", d);
        return nothing(i.place, std::string("point index ") + (i.kind == Kind::kNumber ? text : internal::ToString(i.kind)) +
                                    " out of bounds (" + std::to_string(points.size()) + " points)");
      }
      face.push_back(std::uint32_t(d));
    }
    faces.push_back(std::move(face));
  }
  internal::PolyhedronMesh p = internal::BuildPolyhedron(points, faces);
  for (const std::string& note : p.notes) Warn(n.place, "polyhedron(): " + note);
  if (p.mesh.triangles.empty()) return {};
  Geometry g = p.closed ? Geometry::Of(LeafOf(p.mesh)) : Geometry{Geometry::Dim::k3d, {}, {}, {}, true, {}};
  g.csgProblem = p.csgProblem;
  g.place = n.place;
  return g;
}

Geometry Builder::Square2(const CsgNode& n) {
  Arguments a = Args(n, {"size", "center"}, {"size", "center"});
  std::vector<double> s{1, 1};
  if (const CsgValue* v = a.Find("size")) s = a.Numbers(*v, "size", 2, true);
  if (!Finite(s)) return NotFinite(n);
  if (s[0] <= 0 || s[1] <= 0) return {};
  return Geometry::Of(Square(Vec2(s[0], s[1]), a.Bool("center", false)));
}

Geometry Builder::Circle2(const CsgNode& n) {
  Arguments a = Args(n, {"r", "d", GESTALT_FRAGMENT_ARGS}, {"r"});
  double r = a.Number("r", 1.0);
  if (a.Has("d")) r = a.Number("d", 2.0) / 2.0;
  if (!std::isfinite(r)) return NotFinite(n);
  if (!(r > 0.0)) return {};
  if (Tolerant()) return Geometry::Of(Circle(r, Tolerance::Chordal(std::min(options_.tolerance, r / 2))));
  return Geometry::Of(Circle(r, a.Fragments()));
}

Geometry Builder::Polygon2(const CsgNode& n) {
  Arguments a = Args(n, {"points", "paths", "convexity"}, {"points", "paths", "convexity"});
  const CsgValue* pv = a.Find("points");
  if (!pv || pv->kind != Kind::kVector) {
    Warn(n.place, "polygon(): 'points' is not a vector of 2D points: nothing made (as OpenSCAD)");
    return {};
  }
  std::vector<Vec2> points;
  for (const CsgValue& p : pv->items) {
    bool ok = p.kind == Kind::kVector && p.items.size() == 2;
    for (std::size_t i = 0; ok && i < 2; ++i) ok = p.items[i].kind == Kind::kNumber && std::isfinite(p.items[i].number);
    if (!ok) {
      Warn(p.place, "polygon(): point " + std::to_string(points.size()) + " is not a vector of 2 finite numbers: nothing made (as OpenSCAD)");
      return {};
    }
    points.emplace_back(p.items[0].number, p.items[1].number);
  }
  std::vector<std::vector<int>> paths;
  if (const CsgValue* qv = a.Find("paths")) {
    if (qv->kind != Kind::kVector) a.WrongType(*qv, "paths", "a vector of paths (vectors of point indices)");
    for (const CsgValue& path : qv->items) {
      std::vector<int> p;
      for (double d : a.Numbers(path, "paths", 0, false)) {
        if (d < 0 || d >= double(points.size()) || d != std::floor(d)) {
          Fail(path.place, "polygon(): path index " + std::to_string(d) + " is not a point index");
        }
        p.push_back(int(d));
      }
      paths.push_back(std::move(p));
    }
  }
  if (points.size() < 3) return {};
  return Geometry::Of(Polygon(points, paths));
}

}  // namespace internal

namespace {

using internal::CsgNode;
using internal::CsgValue;
using Kind = CsgValue::Kind;

// OpenSCAD reading a .csg takes `inf` and `nan` for unknown variables (undef, with a warning),
// and so -inf and -nan too ("undefined operation (-undefined)").
void UndefineNonFinite(CsgValue& v, const std::string& file, const CsgReadOptions& o) {
  if (v.kind == Kind::kNumber && !std::isfinite(v.number)) {
    v.kind = Kind::kUndef;
    const std::string text = file + ":" + std::to_string(v.place.line) + ":" + std::to_string(v.place.column) +
                             ": warning: a non-finite number (inf or nan) is read as undef, as OpenSCAD reads a .csg";
    if (o.warn) {
      o.warn(text);
    } else {
      std::fprintf(stderr, "%s\n", text.c_str());
    }
  }
  for (CsgValue& item : v.items) UndefineNonFinite(item, file, o);
}

void UndefineNonFinite(std::vector<CsgNode>& nodes, const std::string& file, const CsgReadOptions& o) {
  for (CsgNode& n : nodes) {
    for (internal::CsgArgument& a : n.arguments) UndefineNonFinite(a.value, file, o);
    UndefineNonFinite(n.children, file, o);
  }
}


}  // namespace

CsgDesign ReadCsgDesignFromMemory(std::string_view text, const std::string& name, const std::string& baseDirectory,
                                  const CsgReadOptions& options) {
  if (options.tolerance < 0.0 || !std::isfinite(options.tolerance)) {
    throw InvalidInput("ReadCsg: the tolerance must be positive and finite (or 0 for OpenSCAD's tessellation)");
  }
  std::vector<internal::CsgNode> nodes = internal::ParseCsg(text, name, options.limits.depth);
  if (options.nonFiniteAsUndef) UndefineNonFinite(nodes, name, options);
  return internal::Builder(name, baseDirectory, options).Build(nodes);
}

CsgDesign ReadCsgDesign(const std::string& path, const CsgReadOptions& options) {
  const std::string text = internal::ReadWholeFile(path);
  const std::string base = std::filesystem::path(path).parent_path().string();
  return ReadCsgDesignFromMemory(text, path, base.empty() ? "." : base, options);
}

Solid EvaluateCsgDesign(const CsgDesign& design, const std::string& name, const CsgReadOptions& options) {
  if (design.dimension == CsgDesign::Dimension::k2d) {
    throw InvalidInput(name + " is a 2D design (its top level has only 2D objects); a 3D mesh needs linear_extrude "
                              "or rotate_extrude");
  }
  if (design.dimension == CsgDesign::Dimension::kEmpty) return {};
  return design.tree.Evaluate({.cache = options.cache, .engine = options.engine});
}

Solid ReadCsgSolid(const std::string& path, const CsgReadOptions& options) {
  return EvaluateCsgDesign(ReadCsgDesign(path, options), path, options);
}

Mesh ReadCsgMesh(const std::string& path, const CsgReadOptions& options) { return ReadCsgSolid(path, options).ToMesh(); }

}  // namespace gestalt
