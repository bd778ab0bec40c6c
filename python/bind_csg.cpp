// Bindings of kernel/csg (Solid, CsgTree, hull), kernel/shape2d (2D shapes, extrusions) and
// io/csg_reader.h (read_csg). Operators as build123d: a + b union, a - b difference, a & b
// intersection.
#include <pybind11/stl/filesystem.h>

#include <array>
#include <filesystem>
#include <map>
#include <optional>

#include "io/csg_reader.h"
#include "io/scad_input.h"
#include "kernel/core/error.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "kernel/shape2d/extrude.h"
#include "kernel/shape2d/shape2d.h"
#include "python/common.h"
#include "python/limits_arg.h"

namespace gestalt::python {
namespace {

using Points2 = std::vector<std::array<double, 2>>;

std::vector<Vec2> ToVec2(const Points2& p) {
  std::vector<Vec2> out;
  out.reserve(p.size());
  for (const auto& q : p) out.emplace_back(q[0], q[1]);
  return out;
}

std::vector<Points2> Contours(const Shape2d& s) {
  std::vector<Points2> out;
  for (const Contour2d& c : s.Contours()) {
    Points2 p;
    for (const Vec2& v : c) p.push_back({v.x(), v.y()});
    out.push_back(std::move(p));
  }
  return out;
}

OpenScadFragments Fragments(double fn, double fa, double fs) { return {fn, fa, fs}; }

}  // namespace

BooleanEngine EngineArg(const std::string& engine) {
  if (engine == "fast") return BooleanEngine::kFast;
  if (engine == "exact") return BooleanEngine::kExact;
  throw InvalidInput("engine: expected 'fast' or 'exact', got '" + engine + "'");
}

void BindCsg(py::module_& m) {
  py::class_<Solid>(m, "Solid",
      "A closed, outward-oriented, 2-manifold solid (kernel/csg/solid.h). Booleans run on the exact\n"
      "engine (CGAL) unless engine='fast' (doubles, robust by construction, kernel/csg/fast).\n"
      "Solid(mesh) checks the mesh and raises GeometryError naming the first problem. Immutable;\n"
      "a + b is the union, a - b the difference, a & b the intersection (regularized).")
      .def(py::init<>(), "The empty solid.")
      .def(py::init<const Mesh&>(), py::arg("mesh"))
      .def("to_mesh", [](const Solid& s) { return s.ToMesh(); }, "The triangles rounded to double (a new Mesh).")
      .def_property_readonly("empty", &Solid::Empty, "True for the empty solid.")
      .def_property_readonly("triangle_count", &Solid::TriangleCount, "Triangles of the exact solid.")
      .def_property_readonly("volume", &Solid::Volume, "Enclosed volume (of the rounded mesh).")
      .def_property_readonly("bounds", &Solid::Bounds, "Bounding box (a BBox).")
      .def("transformed", &Solid::Transformed, py::arg("transform"), "The solid mapped exactly by a Transform.")
      .def("__add__", [](const Solid& a, const Solid& b) { return Union(a, b); }, py::call_guard<py::gil_scoped_release>())
      .def("__sub__", [](const Solid& a, const Solid& b) { return Difference(a, b); }, py::call_guard<py::gil_scoped_release>())
      .def("__and__", [](const Solid& a, const Solid& b) { return Intersection(a, b); }, py::call_guard<py::gil_scoped_release>())
      .def("union", [](const Solid& a, const Solid& b, const std::string& engine) { return Union(a, b, {EngineArg(engine)}); },
           py::arg("other"), py::arg("engine") = "exact", "The union; engine 'exact' (default, CGAL) or 'fast' (doubles).")
      .def("difference", [](const Solid& a, const Solid& b, const std::string& engine) { return Difference(a, b, {EngineArg(engine)}); },
           py::arg("other"), py::arg("engine") = "exact", "The difference; engine 'exact' (default) or 'fast'.")
      .def("intersection", [](const Solid& a, const Solid& b, const std::string& engine) { return Intersection(a, b, {EngineArg(engine)}); },
           py::arg("other"), py::arg("engine") = "exact", "The intersection; engine 'exact' (default) or 'fast'.")
      .def("__repr__", [](const Solid& s) {
        return "Solid(triangles=" + std::to_string(s.TriangleCount()) + ", volume=" + Repr(s.Volume()) + ")";
      });
  m.def("union_all", [](std::vector<Solid> solids, const std::string& engine) {
        return UnionAll(std::move(solids), {.engine = EngineArg(engine)});
      }, py::arg("solids"), py::arg("engine") = "exact",
        "The union of many solids, reduced as a balanced tree in parallel (the same order as C++'s UnionAll).");
  m.def("fast_engine_fallbacks", &FastEngineFallbacks,
        "How many fast booleans so far handed their operation to the exact engine (process-wide).");
  m.def("hull", [](const std::vector<Solid>& solids) {
        std::vector<Vec3> pts;
        for (const Solid& s : solids) pts.insert(pts.end(), s.ToMesh().positions.begin(), s.ToMesh().positions.end());
        return ConvexHull(pts);
      }, py::arg("solids"), "The convex hull of the solids' vertices (a Solid).");
  m.def("hull_of_points", [](const std::vector<std::array<double, 3>>& points) {
        std::vector<Vec3> pts;
        for (const auto& p : points) pts.emplace_back(p[0], p[1], p[2]);
        return ConvexHull(pts);
      }, py::arg("points"), "The convex hull of 3D points (the empty solid when they span no volume).");

  py::class_<CsgTree>(m, "CsgTree",
      "The lazy CSG tree (kernel/csg/csg_tree.h): building costs nothing, evaluate() does the work\n"
      "once. Operators + - & build union, difference and intersection nodes.")
      .def(py::init<>())
      .def_static("leaf", [](const Solid& s, std::optional<Transform> t) { return CsgTree::Leaf(s, t.value_or(Transform())); },
                  py::arg("solid"), py::arg("transform") = py::none())
      .def_static("union", &CsgTree::Union, py::arg("operands"))
      .def_static("intersection", &CsgTree::Intersection, py::arg("operands"))
      .def_static("difference", &CsgTree::Difference, py::arg("base"), py::arg("subtracted"))
      .def("transformed", &CsgTree::Transformed, py::arg("transform"))
      .def("evaluate", [](const CsgTree& t, bool parallel, const std::string& engine) {
             return t.Evaluate({.parallel = parallel, .engine = EngineArg(engine)});
           }, py::arg("parallel") = true, py::arg("engine") = "exact", "The Solid (memoized); engine 'exact' (default) or 'fast'.")
      .def_property_readonly("planned_operations", &CsgTree::PlannedOperations, "Booleans an evaluation would run at most (before culling).")
      .def("__add__", [](const CsgTree& a, const CsgTree& b) { return a + b; })
      .def("__sub__", [](const CsgTree& a, const CsgTree& b) { return a - b; })
      .def("__and__", [](const CsgTree& a, const CsgTree& b) { return a & b; });

  py::class_<Shape2d>(m, "Shape2d",
      "A planar region: contours under the non-zero rule, outer counter-clockwise, holes clockwise\n"
      "(kernel/shape2d/shape2d.h). Booleans (+ - &) and offsets run in Clipper on a 2^-16 grid.")
      .def(py::init([](const std::vector<Points2>& contours) {
             std::vector<Contour2d> c;
             for (const Points2& p : contours) c.push_back(ToVec2(p));
             return Shape2d(std::move(c));
           }), py::arg("contours"))
      .def_property_readonly("contours", &Contours, "List of contours, each a list of (x, y).")
      .def_property_readonly("area", &Shape2d::Area, "Area (holes subtracted).")
      .def_property_readonly("empty", &Shape2d::Empty, "True when the shape has no area.")
      .def("__add__", [](const Shape2d& a, const Shape2d& b) { return Union(a, b); })
      .def("__sub__", [](const Shape2d& a, const Shape2d& b) { return Difference(a, b); })
      .def("__and__", [](const Shape2d& a, const Shape2d& b) { return Intersection(a, b); })
      .def("translated", [](const Shape2d& s, double x, double y) {
             return s.Transformed({.linear = Eigen::Matrix2d::Identity(), .translation = Vec2(x, y)});
           }, py::arg("x"), py::arg("y"))
      .def("offset", [](const Shape2d& s, std::optional<double> r, std::optional<double> delta, bool chamfer, double fn, double fa, double fs) {
             OffsetOptions o;
             if (r && delta) throw InvalidInput("offset: give r or delta, not both");
             if (r) {
               o.kind = OffsetOptions::Kind::kRound;
               o.amount = *r;
             } else {
               o.amount = delta.value_or(1.0);
               o.chamfer = chamfer;
             }
             o.fragments = Fragments(fn, fa, fs);
             return Offset(s, o);
           }, py::arg("r") = py::none(), py::arg("delta") = py::none(), py::arg("chamfer") = false,
           py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0, "OpenSCAD's offset(r | delta, chamfer).")
      .def("hull", &ConvexHull2d);
  m.def("square", [](const std::array<double, 2>& size, bool center) { return Square(Vec2(size[0], size[1]), center); },
        py::arg("size"), py::arg("center") = false, "OpenSCAD's square(size, center) (a Shape2d).");
  m.def("circle", [](std::optional<double> r, double fn, double fa, double fs, std::optional<double> tolerance,
                     std::optional<double> d) {
        const double radius = RadiusOrDiameter(r, d, "circle", 1.0);
        if (tolerance) return Circle(radius, Tolerance::Chordal(*tolerance));
        return Circle(radius, Fragments(fn, fa, fs));
      }, py::arg("r") = py::none(), py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0,
      py::arg("tolerance") = py::none(), py::kw_only(), py::arg("d") = py::none(),
      "OpenSCAD's circle(r | d) (r = 1 by default; its vertices), or the fewest chords within `tolerance`.");
  m.def("polygon", [](const Points2& points, const std::vector<std::vector<int>>& paths) { return Polygon(ToVec2(points), paths); },
        py::arg("points"), py::arg("paths") = std::vector<std::vector<int>>{}, "OpenSCAD's polygon(points, paths): even-odd fill.");
  m.def("linear_extrude", [](const Shape2d& s, double height, bool center, double twist, int slices,
                             const std::array<double, 2>& scale, double fn, double fa, double fs) {
        return LinearExtrude(s, {.height = height, .center = center, .twist = twist, .slices = slices,
                                 .scale = Vec2(scale[0], scale[1]), .fragments = Fragments(fn, fa, fs)});
      }, py::arg("shape"), py::arg("height"), py::arg("center") = false, py::arg("twist") = 0.0, py::arg("slices") = 0,
      py::arg("scale") = std::array<double, 2>{1.0, 1.0}, py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0,
      "OpenSCAD 2021.01's linear_extrude (slices 0: its rule from twist and $fn/$fa/$fs); a Solid.");
  m.def("rotate_extrude", [](const Shape2d& s, double angle, double fn, double fa, double fs) {
        return RotateExtrude(s, {.angle = angle, .fragments = Fragments(fn, fa, fs)});
      }, py::arg("shape"), py::arg("angle") = 360.0, py::arg("fn") = 0.0, py::arg("fa") = 12.0, py::arg("fs") = 2.0,
      "OpenSCAD 2021.01's rotate_extrude (x >= 0 or x <= 0 only); a Solid.");
  m.def("read_csg", [](const std::filesystem::path& path, std::optional<double> tolerance, const std::string& engine,
                       const std::optional<py::dict>& limits) {
        return ReadCsgSolid(path.string(), {.tolerance = tolerance.value_or(0.0), .engine = EngineArg(engine), .limits = LimitsArg(limits)});
      }, py::arg("path"), py::arg("tolerance") = py::none(), py::arg("engine") = "exact", py::kw_only(), py::arg("limits") = py::none(),
      (std::string("Reads an OpenSCAD .csg file into a Solid: OpenSCAD's tessellation, or ours within `tolerance`;\n"
                   "booleans on the exact engine, or engine='fast'.\n"
                   "A 2D design raises InvalidInput; a bad file ParseError with file, line and column.") + kLimitsDoc).c_str());
  m.def("read_scad", [](const std::filesystem::path& path, const std::map<std::string, std::string>& defines, std::optional<double> tolerance,
                        const std::optional<py::dict>& limits) {
        return ReadScadSolid(path.string(), {.defines = defines}, {.tolerance = tolerance.value_or(0.0), .limits = LimitsArg(limits)});
      }, py::arg("path"), py::arg("defines") = std::map<std::string, std::string>{}, py::arg("tolerance") = py::none(), py::kw_only(),
      py::arg("limits") = py::none(),
      (std::string("Reads an OpenSCAD .scad model into a Solid: the installed openscad exports its .csg (cached by\n"
                   "content and defines; `defines` are its -D name=value, values in OpenSCAD syntax, e.g. {'n': '3'}),\n"
                   "then read as read_csg does. OpenSCAD's errors raise Error with its message and line.") + kLimitsDoc).c_str());
}

}  // namespace gestalt::python
