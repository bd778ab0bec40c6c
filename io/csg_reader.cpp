// The .csg reader: the syntax tree (internal/csg_syntax.h) turned into CSG trees and 2D shapes.
#include "io/csg_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "io/internal/csg_syntax.h"
#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/shape2d/extrude.h"
#include "kernel/shape2d/internal/triangulate.h"

namespace gestalt {
namespace {

using internal::CsgArgument;
using internal::CsgNode;
using internal::CsgPlace;
using internal::CsgValue;
using Kind = CsgValue::Kind;

// What a node evaluates to.
struct Geometry {
  enum class Dim { kNone, k2d, k3d };
  Dim dim = Dim::kNone;
  CsgTree tree;
  Shape2d shape;
  static Geometry Of(CsgTree t) { return {Dim::k3d, std::move(t), {}}; }
  static Geometry Of(Shape2d s) { return {Dim::k2d, {}, std::move(s)}; }
};

// A node's arguments by name, each read once; names not in the node's list are errors.
class Arguments {
 public:
  Arguments(const CsgNode& node, const std::string& file, std::initializer_list<const char*> known,
            std::initializer_list<const char*> positional = {})
      : node_(node), file_(file) {
    std::set<std::string> names(known.begin(), known.end());
    std::vector<std::string> order(positional.begin(), positional.end());
    std::size_t nextPositional = 0;
    for (const CsgArgument& a : node.arguments) {
      std::string name = a.name;
      if (name.empty()) {
        if (nextPositional >= order.size()) Fail(a.place, node.name + "() takes no further positional argument");
        name = order[nextPositional++];
      }
      if (!names.count(name)) Fail(a.place, "unknown argument '" + name + "' for " + node.name + "()");
      if (byName_.count(name)) Fail(a.place, "argument '" + name + "' given twice");
      byName_[name] = &a;
    }
  }
  [[noreturn]] void Fail(const CsgPlace& at, const std::string& message) const {
    throw ParseError(FileLocation{.file = file_, .line = at.line, .column = at.column}, message);
  }
  const CsgValue* Find(const char* name) const {
    auto it = byName_.find(name);
    if (it == byName_.end() || it->second->value.kind == Kind::kUndef) return nullptr;
    return &it->second->value;
  }
  [[noreturn]] void WrongType(const CsgValue& v, const char* name, const char* expected) const {
    Fail(v.place, "argument '" + std::string(name) + "' of " + node_.name + "(): expected " + expected + ", found " +
                      internal::ToString(v.kind));
  }
  double Number(const char* name, double fallback) const {
    const CsgValue* v = Find(name);
    if (!v) return fallback;
    if (v->kind != Kind::kNumber) WrongType(*v, name, "a number");
    return v->number;
  }
  bool Has(const char* name) const { return Find(name) != nullptr; }
  bool Bool(const char* name, bool fallback) const {
    const CsgValue* v = Find(name);
    if (!v) return fallback;
    if (v->kind != Kind::kBool) WrongType(*v, name, "true or false");
    return v->boolean;
  }
  std::string String(const char* name) const {
    const CsgValue* v = Find(name);
    if (!v) return {};
    if (v->kind != Kind::kString) WrongType(*v, name, "a string");
    return v->text;
  }
  // A vector of `n` numbers, or a number repeated (when `scalarOk`).
  std::vector<double> Numbers(const CsgValue& v, const char* name, std::size_t n, bool scalarOk) const {
    if (v.kind == Kind::kNumber && scalarOk) return std::vector<double>(n, v.number);
    if (v.kind != Kind::kVector || (n > 0 && v.items.size() != n)) {
      WrongType(v, name, n == 2 ? "a vector of 2 numbers" : n == 3 ? "a vector of 3 numbers" : n == 4 ? "a vector of 4 numbers" : "a vector of numbers");
    }
    std::vector<double> out;
    for (const CsgValue& item : v.items) {
      if (item.kind != Kind::kNumber) Fail(item.place, "argument '" + std::string(name) + "': expected a number, found " + internal::ToString(item.kind));
      out.push_back(item.number);
    }
    return out;
  }
  OpenScadFragments Fragments() const {
    OpenScadFragments f;
    f.fn = Number("$fn", 0.0);
    f.fa = Number("$fa", 12.0);
    f.fs = Number("$fs", 2.0);
    return f;
  }
  const CsgPlace& Place() const { return node_.place; }

 private:
  const CsgNode& node_;
  const std::string& file_;
  std::map<std::string, const CsgArgument*> byName_;
};

#define GESTALT_FRAGMENT_ARGS "$fn", "$fa", "$fs"

class Builder {
 public:
  Builder(std::string file, std::string baseDirectory, const CsgReadOptions& options)
      : file_(std::move(file)), base_(std::move(baseDirectory)), options_(options) {}

  CsgDesign Build(const std::vector<CsgNode>& nodes) {
    const Geometry g = Group(nodes, CsgPlace{1, 1}, "the top level");
    CsgDesign d;
    if (g.dim == Geometry::Dim::k3d) {
      d.dimension = CsgDesign::Dimension::k3d;
      d.tree = g.tree;
    } else if (g.dim == Geometry::Dim::k2d) {
      d.dimension = CsgDesign::Dimension::k2d;
      d.shape = g.shape;
    }
    return d;
  }

 private:
  [[noreturn]] void Fail(const CsgPlace& at, const std::string& message) const {
    throw ParseError(FileLocation{.file = file_, .line = at.line, .column = at.column}, message);
  }
  std::string Where(const CsgNode& n) const {
    return file_ + ":" + std::to_string(n.place.line) + ":" + std::to_string(n.place.column) + ": " + n.name + "()";
  }
  bool Tolerant() const { return options_.tolerance > 0.0; }
  Solid Evaluate(const CsgTree& t) const { return t.Evaluate({.cache = options_.cache}); }

  // The children combined as OpenSCAD's implicit union; skipped ('%', '*') and empty ones left out.
  std::vector<Geometry> Children(const std::vector<CsgNode>& nodes) {
    std::vector<Geometry> out;
    for (const CsgNode& n : nodes) {
      if (n.modifier == '%' || n.modifier == '*') continue;
      out.push_back(Node(n));
    }
    return out;
  }
  Geometry Combine(std::vector<Geometry> parts, const CsgPlace& at, const std::string& what) {
    std::vector<CsgTree> trees;
    std::vector<Shape2d> shapes;
    for (Geometry& g : parts) {
      if (g.dim == Geometry::Dim::k3d) trees.push_back(std::move(g.tree));
      if (g.dim == Geometry::Dim::k2d) shapes.push_back(std::move(g.shape));
    }
    if (!trees.empty() && !shapes.empty()) {
      Fail(at, "mixing 2D and 3D objects in " + what + " is not supported (as in OpenSCAD)");
    }
    if (!trees.empty()) return Geometry::Of(trees.size() == 1 ? trees[0] : CsgTree::Union(std::move(trees)));
    if (!shapes.empty()) return Geometry::Of(shapes.size() == 1 ? shapes[0] : UnionAll(shapes));
    return {};
  }
  Geometry Group(const std::vector<CsgNode>& nodes, const CsgPlace& at, const std::string& what) {
    return Combine(Children(nodes), at, what);
  }
  Shape2d Children2d(const CsgNode& n) {
    Geometry g = Group(n.children, n.place, n.name + "()");
    if (g.dim == Geometry::Dim::k3d) Fail(n.place, n.name + "() needs 2D children, found 3D ones");
    return g.shape;
  }

  Geometry Node(const CsgNode& n) {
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

  Geometry NodeUnchecked(const CsgNode& n) {
    const std::string& k = n.name;
    if (k == "group" || k == "union" || k == "render" || k == "color") {
      if (k == "render") Arguments(n, file_, {"convexity"});
      if (k == "color") Arguments(n, file_, {"c", "alpha"}, {"c", "alpha"});
      if (k == "group" || k == "union") Arguments(n, file_, {});
      return Group(n.children, n.place, k + "()");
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
    if (k == "minkowski") return Minkowski(n);
    if (k == "offset") return Offset2(n);
    if (k == "import") return Import(n);
    static const std::map<std::string, std::string> kUnsupported = {
        {"text", "text() needs font rendering"},
        {"surface", "surface() (height maps) is not implemented"},
        {"projection", "projection() is not implemented"},
        {"resize", "resize() is not implemented"},
        {"fill", "fill() is not implemented"},
        {"roof", "roof() is not implemented"},
    };
    if (auto it = kUnsupported.find(k); it != kUnsupported.end()) Fail(n.place, "unsupported: " + it->second);
    Fail(n.place, "unknown node '" + k + "': expected one of group, union, difference, intersection, multmatrix, "
                  "color, render, cube, sphere, cylinder, polyhedron, square, circle, polygon, linear_extrude, "
                  "rotate_extrude, hull, minkowski, offset, import");
  }

  Geometry Boolean(const CsgNode& n) {
    Arguments(n, file_, {});
    std::vector<Geometry> parts;
    for (const CsgNode& c : n.children) {
      if (c.modifier == '%' || c.modifier == '*') continue;
      Geometry g = Node(c);
      if (g.dim != Geometry::Dim::kNone) parts.push_back(std::move(g));
    }
    if (parts.empty()) return {};
    const bool is2d = parts[0].dim == Geometry::Dim::k2d;
    for (const Geometry& g : parts) {
      if ((g.dim == Geometry::Dim::k2d) != is2d) Fail(n.place, "mixing 2D and 3D objects in " + n.name + "() is not supported");
    }
    const bool diff = n.name == "difference";
    if (is2d) {
      Shape2d acc = parts[0].shape;
      for (std::size_t i = 1; i < parts.size(); ++i) acc = diff ? Difference(acc, parts[i].shape) : Intersection(acc, parts[i].shape);
      return Geometry::Of(acc);
    }
    std::vector<CsgTree> rest;
    for (std::size_t i = 1; i < parts.size(); ++i) rest.push_back(parts[i].tree);
    if (rest.empty()) return parts[0];
    if (diff) return Geometry::Of(CsgTree::Difference(parts[0].tree, std::move(rest)));
    rest.insert(rest.begin(), parts[0].tree);
    return Geometry::Of(CsgTree::Intersection(std::move(rest)));
  }

  Geometry Multmatrix(const CsgNode& n) {
    Arguments a(n, file_, {"m"}, {"m"});
    const CsgValue* v = a.Find("m");
    Mat4 m = Mat4::Identity();
    if (v) {
      if (v->kind != Kind::kVector || v->items.size() < 3 || v->items.size() > 4) a.WrongType(*v, "m", "a 4x4 matrix (a vector of 3 or 4 rows)");
      for (std::size_t r = 0; r < v->items.size(); ++r) {
        const std::vector<double> row = a.Numbers(v->items[r], "m", 4, false);
        for (int c = 0; c < 4; ++c) m(Eigen::Index(r), c) = row[std::size_t(c)];
      }
    }
    if (!m.allFinite()) Fail(n.place, "multmatrix(): the matrix is not finite");
    Geometry g = Group(n.children, n.place, "multmatrix()");
    if (g.dim == Geometry::Dim::k3d) return Geometry::Of(g.tree.Transformed(Transform::FromMatrix(m)));
    if (g.dim == Geometry::Dim::k2d) {
      Affine2d t;
      t.linear << m(0, 0), m(0, 1), m(1, 0), m(1, 1);
      t.translation = Vec2(m(0, 3), m(1, 3));
      return Geometry::Of(g.shape.Transformed(t));
    }
    return g;
  }

  CsgTree LeafOf(const Mesh& mesh) { return CsgTree::Leaf(Solid(mesh)); }

  Geometry Cube(const CsgNode& n) {
    Arguments a(n, file_, {"size", "center"}, {"size", "center"});
    std::vector<double> s{1, 1, 1};
    if (const CsgValue* v = a.Find("size")) s = a.Numbers(*v, "size", 3, true);
    const bool center = a.Bool("center", false);
    if (s[0] <= 0 || s[1] <= 0 || s[2] <= 0) return {};  // OpenSCAD makes nothing
    return Geometry::Of(LeafOf(Box(Vec3(s[0], s[1], s[2]), center)));
  }

  Geometry Sphere(const CsgNode& n) {
    Arguments a(n, file_, {"r", "d", GESTALT_FRAGMENT_ARGS}, {"r"});
    double r = a.Number("r", 1.0);
    if (a.Has("d")) r = a.Number("d", 2.0) / 2.0;
    if (!(r > 0.0)) return {};
    if (Tolerant()) return Geometry::Of(LeafOf(gestalt::Sphere(r, Tolerance::Chordal(std::min(options_.tolerance, r / 2))).mesh));
    return Geometry::Of(LeafOf(OpenScadSphere(r, a.Fragments())));
  }

  Geometry Cylinder(const CsgNode& n) {
    Arguments a(n, file_, {"h", "r", "r1", "r2", "d", "d1", "d2", "center", GESTALT_FRAGMENT_ARGS}, {"h", "r1", "r2", "center"});
    const double h = a.Number("h", 1.0);
    double r = a.Number("r", 1.0);
    if (a.Has("d")) r = a.Number("d", 2.0) / 2.0;
    double r1 = a.Number("r1", r), r2 = a.Number("r2", r);
    if (a.Has("d1")) r1 = a.Number("d1", 2.0) / 2.0;
    if (a.Has("d2")) r2 = a.Number("d2", 2.0) / 2.0;
    const bool center = a.Bool("center", false);
    if (!(h > 0.0) || r1 < 0 || r2 < 0 || (r1 <= 0 && r2 <= 0)) return {};
    if (Tolerant()) {
      const double rmax = std::max(r1, r2);
      const Tolerance tol = Tolerance::Chordal(std::min(options_.tolerance, rmax / 2));
      if (r1 == r2) return Geometry::Of(LeafOf(gestalt::Cylinder(r1, h, tol, center).mesh));
      return Geometry::Of(LeafOf(Cone(r1, r2, h, tol, center).mesh));
    }
    return Geometry::Of(LeafOf(OpenScadCylinder(h, r1, r2, center, a.Fragments())));
  }

  Geometry Polyhedron(const CsgNode& n) {
    Arguments a(n, file_, {"points", "faces", "triangles", "convexity"}, {"points", "faces", "convexity"});
    const CsgValue* pv = a.Find("points");
    if (!pv) Fail(n.place, "polyhedron(): expected a 'points' argument");
    std::vector<Vec3> points;
    if (pv->kind != Kind::kVector) a.WrongType(*pv, "points", "a vector of 3D points");
    for (const CsgValue& p : pv->items) {
      const std::vector<double> c = a.Numbers(p, "points", 3, false);
      points.emplace_back(c[0], c[1], c[2]);
    }
    const CsgValue* fv = a.Find("faces");
    if (!fv) fv = a.Find("triangles");
    if (!fv) Fail(n.place, "polyhedron(): expected a 'faces' argument");
    if (fv->kind != Kind::kVector) a.WrongType(*fv, "faces", "a vector of faces (vectors of point indices)");
    Mesh mesh;
    mesh.positions = points;
    for (const CsgValue& f : fv->items) {
      const std::vector<double> idx = a.Numbers(f, "faces", 0, false);
      std::vector<std::uint32_t> face;
      for (double d : idx) {
        if (d < 0 || d >= double(points.size()) || d != std::floor(d)) {
          Fail(f.place, "polyhedron(): face index " + std::to_string(d) + " is not a point index (" + std::to_string(points.size()) + " points)");
        }
        face.push_back(std::uint32_t(d));
      }
      if (face.size() < 3) Fail(f.place, "polyhedron(): a face needs at least 3 points");
      // OpenSCAD's faces are clockwise seen from outside: reversed here.
      std::reverse(face.begin(), face.end());
      AppendPolygon(mesh, face, f.place);
    }
    return Geometry::Of(LeafOf(mesh));
  }

  // A planar polygon face triangulated in its plane (Newell normal).
  void AppendPolygon(Mesh& mesh, const std::vector<std::uint32_t>& face, const CsgPlace& at) {
    if (face.size() == 3) {
      mesh.triangles.push_back({face[0], face[1], face[2]});
      return;
    }
    Vec3 normal = Vec3::Zero();
    for (std::size_t i = 0; i < face.size(); ++i) {
      const Vec3& p = mesh.positions[face[i]];
      const Vec3& q = mesh.positions[face[(i + 1) % face.size()]];
      normal += Vec3((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()), (p.x() - q.x()) * (p.y() + q.y()));
    }
    if (!(normal.norm() > 0)) Fail(at, "polyhedron(): a face has no area");
    normal.normalize();
    const Vec3 u = (std::fabs(normal.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(normal).normalized();
    const Vec3 v = normal.cross(u);
    std::vector<Vec2> flat;
    for (std::uint32_t i : face) flat.emplace_back(mesh.positions[i].dot(u), mesh.positions[i].dot(v));
    for (const auto& t : internal::TriangulateContours({flat})) mesh.triangles.push_back({face[t[0]], face[t[1]], face[t[2]]});
  }

  Geometry Square2(const CsgNode& n) {
    Arguments a(n, file_, {"size", "center"}, {"size", "center"});
    std::vector<double> s{1, 1};
    if (const CsgValue* v = a.Find("size")) s = a.Numbers(*v, "size", 2, true);
    if (s[0] <= 0 || s[1] <= 0) return {};
    return Geometry::Of(Square(Vec2(s[0], s[1]), a.Bool("center", false)));
  }

  Geometry Circle2(const CsgNode& n) {
    Arguments a(n, file_, {"r", "d", GESTALT_FRAGMENT_ARGS}, {"r"});
    double r = a.Number("r", 1.0);
    if (a.Has("d")) r = a.Number("d", 2.0) / 2.0;
    if (!(r > 0.0)) return {};
    if (Tolerant()) return Geometry::Of(Circle(r, Tolerance::Chordal(std::min(options_.tolerance, r / 2))));
    return Geometry::Of(Circle(r, a.Fragments()));
  }

  Geometry Polygon2(const CsgNode& n) {
    Arguments a(n, file_, {"points", "paths", "convexity"}, {"points", "paths", "convexity"});
    const CsgValue* pv = a.Find("points");
    if (!pv) Fail(n.place, "polygon(): expected a 'points' argument");
    if (pv->kind != Kind::kVector) a.WrongType(*pv, "points", "a vector of 2D points");
    std::vector<Vec2> points;
    for (const CsgValue& p : pv->items) {
      const std::vector<double> c = a.Numbers(p, "points", 2, false);
      points.emplace_back(c[0], c[1]);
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

  Geometry LinearExtrude2(const CsgNode& n) {
    Arguments a(n, file_, {"height", "v", "center", "convexity", "twist", "slices", "scale", "file", "layer", "origin", "segments", GESTALT_FRAGMENT_ARGS},
                {"height"});
    if (a.Has("file")) Fail(n.place, "unsupported: linear_extrude(file = ...) reads DXF, which is not implemented");
    LinearExtrudeOptions o;
    o.height = a.Number("height", 100.0);
    o.center = a.Bool("center", false);
    o.twist = a.Number("twist", 0.0);
    o.slices = a.Has("slices") ? int(a.Number("slices", 1.0)) : 0;
    if (o.slices < 0) o.slices = 0;
    if (const CsgValue* s = a.Find("scale")) {
      const std::vector<double> sc = a.Numbers(*s, "scale", 2, true);
      o.scale = Vec2(sc[0], sc[1]);
    }
    o.fragments = a.Fragments();
    if (Tolerant()) o.chordal = options_.tolerance;
    const Shape2d shape = Children2d(n);
    if (shape.Empty() || !(o.height > 0.0)) return {};
    const Solid s = LinearExtrude(shape, o);
    if (s.Empty()) return {};
    return Geometry::Of(CsgTree::Leaf(s));
  }

  Geometry RotateExtrude2(const CsgNode& n) {
    Arguments a(n, file_, {"angle", "convexity", "file", "layer", "origin", "scale", GESTALT_FRAGMENT_ARGS});
    if (a.Has("file")) Fail(n.place, "unsupported: rotate_extrude(file = ...) reads DXF, which is not implemented");
    RotateExtrudeOptions o;
    o.angle = a.Number("angle", 360.0);
    o.fragments = a.Fragments();
    if (Tolerant()) o.chordal = options_.tolerance;
    const Shape2d shape = Children2d(n);
    if (shape.Empty() || o.angle == 0.0) return {};
    if (o.angle > 360.0) o.angle = 360.0;
    if (o.angle < -360.0) o.angle = -360.0;
    const Solid s = RotateExtrude(shape, o);
    if (s.Empty()) return {};
    return Geometry::Of(CsgTree::Leaf(s));
  }

  std::vector<Geometry> NonEmptyChildren(const CsgNode& n) {
    std::vector<Geometry> parts;
    for (Geometry& g : Children(n.children))
      if (g.dim != Geometry::Dim::kNone) parts.push_back(std::move(g));
    for (const Geometry& g : parts) {
      if (g.dim != parts[0].dim) Fail(n.place, "mixing 2D and 3D objects in " + n.name + "() is not supported");
    }
    return parts;
  }

  Geometry Hull(const CsgNode& n) {
    Arguments(n, file_, {});
    const std::vector<Geometry> parts = NonEmptyChildren(n);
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

  Geometry Minkowski(const CsgNode& n) {
    Arguments(n, file_, {"convexity"});
    const std::vector<Geometry> parts = NonEmptyChildren(n);
    if (parts.empty()) return {};
    if (parts.size() == 1) return parts[0];
    if (parts[0].dim == Geometry::Dim::k2d) {
      Shape2d acc;
      for (std::size_t i = 0; i < parts.size(); ++i) {
        const Shape2d& s = parts[i].shape;
        const double area = s.Area(), hullArea = ConvexHull2d(s).Area();
        if (std::fabs(hullArea - area) > 1e-9 * std::fabs(hullArea)) {
          Fail(n.place, "unsupported: minkowski() of a non-convex 2D operand (only convex operands are implemented)");
        }
        acc = i == 0 ? s : MinkowskiConvex2d(acc, s);
      }
      return Geometry::Of(acc);
    }
    std::vector<Vec3> acc;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Solid s = Evaluate(parts[i].tree);
      const Solid h = ConvexHull(s);
      if (std::fabs(h.Volume() - s.Volume()) > 1e-9 * std::fabs(h.Volume())) {
        Fail(n.place, "unsupported: minkowski() of a non-convex operand (only convex operands are implemented)");
      }
      const std::vector<Vec3>& pts = h.ToMesh().positions;
      if (i == 0) {
        acc = pts;
        continue;
      }
      std::vector<Vec3> sums;
      sums.reserve(acc.size() * pts.size());
      for (const Vec3& p : acc)
        for (const Vec3& q : pts) sums.push_back(p + q);
      acc = ConvexHull(sums).ToMesh().positions;
    }
    const Solid result = ConvexHull(acc);
    if (result.Empty()) return {};
    return Geometry::Of(CsgTree::Leaf(result));
  }

  Geometry Offset2(const CsgNode& n) {
    Arguments a(n, file_, {"r", "delta", "chamfer", GESTALT_FRAGMENT_ARGS}, {"r"});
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
    if (shape.Empty()) return {};
    const Shape2d out = Offset(shape, o);
    if (out.Empty()) return {};
    return Geometry::Of(out);
  }

  Geometry Import(const CsgNode& n) {
    Arguments a(n, file_, {"file", "layer", "origin", "scale", "convexity", "timestamp", "id", "dpi", "center", GESTALT_FRAGMENT_ARGS}, {"file"});
    const std::string name = a.String("file");
    if (name.empty()) Fail(n.place, "import(): expected a 'file' argument");
    std::filesystem::path p(name);
    if (p.is_relative()) p = std::filesystem::path(base_) / p;
    std::string ext = p.extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".stl" && ext != ".off") Fail(n.place, "unsupported: import of '" + ext + "' files (STL and OFF are implemented)");
    Mesh mesh = ReadMesh(p.string());
    if (mesh.Empty()) return {};
    return Geometry::Of(LeafOf(mesh));
  }

  std::string file_;
  std::string base_;
  CsgReadOptions options_;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

CsgDesign ReadCsgDesignFromMemory(std::string_view text, const std::string& name, const std::string& baseDirectory,
                                  const CsgReadOptions& options) {
  if (options.tolerance < 0.0 || !std::isfinite(options.tolerance)) {
    throw InvalidInput("ReadCsg: the tolerance must be positive and finite (or 0 for OpenSCAD's tessellation)");
  }
  const std::vector<internal::CsgNode> nodes = internal::ParseCsg(text, name);
  return Builder(name, baseDirectory, options).Build(nodes);
}

CsgDesign ReadCsgDesign(const std::string& path, const CsgReadOptions& options) {
  const std::string text = ReadFile(path);
  const std::string base = std::filesystem::path(path).parent_path().string();
  return ReadCsgDesignFromMemory(text, path, base.empty() ? "." : base, options);
}

Solid EvaluateCsgDesign(const CsgDesign& design, const std::string& name, const CsgReadOptions& options) {
  if (design.dimension == CsgDesign::Dimension::k2d) {
    throw InvalidInput(name + " is a 2D design (its top level has only 2D objects); a 3D mesh needs linear_extrude "
                              "or rotate_extrude");
  }
  if (design.dimension == CsgDesign::Dimension::kEmpty) return {};
  return design.tree.Evaluate({.cache = options.cache});
}

Solid ReadCsgSolid(const std::string& path, const CsgReadOptions& options) {
  return EvaluateCsgDesign(ReadCsgDesign(path, options), path, options);
}

Mesh ReadCsgMesh(const std::string& path, const CsgReadOptions& options) { return ReadCsgSolid(path, options).ToMesh(); }

}  // namespace gestalt
