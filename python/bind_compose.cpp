// One way to compose, whatever made the shape: every result that is a solid (Solid, Mesh,
// Tessellated, PatchMesh, LevelSetMesh, TerrainTessellated, CsgTree) takes + - & with any other
// (a Solid results; a CsgTree stays lazy), Solid(x) accepts each, and shapes move with
// OpenSCAD's translate / rotate / scale / mirror (degrees), each returning a new object of the
// same type. Added to the classes the other binders made (module.cpp calls this last).
#include <cmath>
#include <numbers>
#include <optional>

#include "kernel/core/error.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/tessellated_transform.h"
#include "kernel/shape2d/shape2d.h"
#include "python/common.h"
#include "python/solid_arg.h"

namespace gestalt::python {
namespace {

// OpenSCAD's rotate([ax, ay, az]): about x, then y, then z (degrees).
Transform RotateXyz(const Vec3& a) {
  return Transform::RotateDegrees(a.z(), Vec3::UnitZ()) * Transform::RotateDegrees(a.y(), Vec3::UnitY()) *
         Transform::RotateDegrees(a.x(), Vec3::UnitX());
}

constexpr const char* kTranslateDoc = "A copy moved by v = (x, y, z) (OpenSCAD translate(v)).";
constexpr const char* kRotateXyzDoc =
    "A copy turned about x, then y, then z by the angles a = (ax, ay, az) in degrees (OpenSCAD rotate(a)).";
constexpr const char* kRotateAxisDoc =
    "A copy turned by a degrees about the axis v through the origin (about z without v; OpenSCAD rotate(a, v)).";
constexpr const char* kScaleDoc = "A copy scaled by s: a number or (sx, sy, sz) (OpenSCAD scale(s)).";
constexpr const char* kMirrorDoc = "A copy mirrored in the plane through the origin with normal v (OpenSCAD mirror(v)).";

// translate / rotate / scale / mirror on `cls`, through apply(object, Transform).
template <class T, class Apply>
void DefTransforms(py::class_<T> cls, Apply apply) {
  cls.def("translate", [apply](const T& x, const Vec3Arg& v) { return apply(x, Transform::Translate(v)); },
          py::arg("v"), kTranslateDoc)
      .def("rotate", [apply](const T& x, const Vec3Arg& a) { return apply(x, RotateXyz(a)); }, py::arg("a"),
           kRotateXyzDoc)
      .def("rotate",
           [apply](const T& x, double a, const std::optional<Vec3Arg>& v) {
             return apply(x, Transform::RotateDegrees(a, v ? v->v : Vec3::UnitZ()));
           },
           py::arg("a"), py::arg("v") = py::none(), kRotateAxisDoc)
      .def("scale", [apply](const T& x, double s) { return apply(x, Transform::Scale(s)); }, py::arg("s"), kScaleDoc)
      .def("scale", [apply](const T& x, const Vec3Arg& s) { return apply(x, Transform::Scale(s.v)); }, py::arg("s"),
           kScaleDoc)
      .def("mirror", [apply](const T& x, const Vec3Arg& v) { return apply(x, Transform::Mirror(v)); }, py::arg("v"),
           kMirrorDoc);
}

// + - & on a class whose values are solids: the union, difference and intersection as a Solid.
// Added beside the class's own operators (Solid's (Solid, Solid) ones stay first). The boolean
// runs without the GIL (arguments are converted before), so threads (Dask workers) run in parallel.
void DefBooleans(py::object cls) {
  const auto def = [&cls](const char* name, Solid (*op)(const Solid&, const Solid&, const BooleanOptions&), const char* doc) {
    cls.attr(name) = py::cpp_function([op](const SolidArg& a, const SolidArg& b) { return op(a, b, {}); },
                                      py::name(name), py::is_method(cls), py::is_operator(),
                                      py::call_guard<py::gil_scoped_release>(),
                                      py::sibling(py::getattr(cls, name, py::none())), doc);
  };
  def("__add__", &Union, "The union (a Solid) with any solid result.");
  def("__sub__", &Difference, "The difference (a Solid) with any solid result.");
  def("__and__", &Intersection, "The intersection (a Solid) with any solid result.");
}

template <class T>
py::class_<T> Class(py::module_& m, const char* name) {
  return py::reinterpret_borrow<py::class_<T>>(m.attr(name));
}

Shape2d Transformed2d(const Shape2d& s, const Eigen::Matrix2d& linear, const Vec2& translation) {
  return s.Transformed({.linear = linear, .translation = translation});
}

void DefTransforms2d(py::class_<Shape2d> cls) {
  using Points2 = std::array<double, 2>;
  cls.def("translate", [](const Shape2d& s, const Points2& v) { return Transformed2d(s, Eigen::Matrix2d::Identity(), {v[0], v[1]}); },
          py::arg("v"), "A copy moved by v = (x, y) (OpenSCAD translate(v)).")
      .def("rotate",
           [](const Shape2d& s, double a) {
             const double r = a * std::numbers::pi / 180.0;
             Eigen::Matrix2d m;
             m << std::cos(r), -std::sin(r), std::sin(r), std::cos(r);
             return Transformed2d(s, m, Vec2::Zero());
           },
           py::arg("a"), "A copy turned counter-clockwise by a degrees about the origin (OpenSCAD rotate(a)).")
      .def("scale",
           [](const Shape2d& s, double f) { return Transformed2d(s, f * Eigen::Matrix2d::Identity(), Vec2::Zero()); },
           py::arg("s"), "A copy scaled by s: a number or (sx, sy) (OpenSCAD scale(s)).")
      .def("scale",
           [](const Shape2d& s, const Points2& f) {
             return Transformed2d(s, Eigen::Vector2d(f[0], f[1]).asDiagonal(), Vec2::Zero());
           },
           py::arg("s"), "A copy scaled by s: a number or (sx, sy) (OpenSCAD scale(s)).")
      .def("mirror",
           [](const Shape2d& s, const Points2& v) {
             const Vec2 n(v[0], v[1]);
             if (!(n.squaredNorm() > 0) || !n.allFinite()) throw InvalidInput("Shape2d.mirror: the normal must be a non-zero finite vector");
             return Transformed2d(s, Eigen::Matrix2d::Identity() - 2.0 * n * n.transpose() / n.squaredNorm(), Vec2::Zero());
           },
           py::arg("v"), "A copy mirrored in the line through the origin with normal v (OpenSCAD mirror(v)).");
}

}  // namespace

void BindCompose(py::module_& m) {
  auto solid = Class<Solid>(m, "Solid");
  solid.def(py::init([](const SolidArg& s) { return s.solid; }), py::arg("shape"),
            "The solid of any result that is one: a Tessellated, PatchMesh, LevelSetMesh or\n"
            "TerrainTessellated (its mesh, checked), a CsgTree (evaluated) or a Solid.");
  for (const char* name : {"Solid", "Mesh", "Tessellated", "PatchMesh", "LevelSetMesh", "TerrainTessellated"}) {
    DefBooleans(m.attr(name));
  }
  DefTransforms(solid, [](const Solid& s, const Transform& t) { return s.Transformed(t); });
  DefTransforms(Class<Mesh>(m, "Mesh"), [](const Mesh& x, const Transform& t) { return Checked(x, "Mesh").Transformed(t); });
  DefTransforms(Class<Tessellated>(m, "Tessellated"), [](const Tessellated& x, const Transform& t) { return Transformed(x, t); });

  auto tree = Class<CsgTree>(m, "CsgTree");
  tree.def("__add__", [](const CsgTree& a, const SolidArg& b) { return a + CsgTree::Leaf(b); }, py::is_operator())
      .def("__sub__", [](const CsgTree& a, const SolidArg& b) { return a - CsgTree::Leaf(b); }, py::is_operator())
      .def("__and__", [](const CsgTree& a, const SolidArg& b) { return a & CsgTree::Leaf(b); }, py::is_operator());
  DefTransforms(tree, [](const CsgTree& x, const Transform& t) { return x.Transformed(t); });

  DefTransforms2d(Class<Shape2d>(m, "Shape2d"));
}

}  // namespace gestalt::python
