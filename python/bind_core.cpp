// Bindings of kernel/core: Transform, TransformStack, BBox, Tolerance and the named epsilons.
#include <cstring>
#include <numbers>
#include <string>

#include "kernel/core/bbox.h"
#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"
#include "kernel/core/transform.h"
#include "kernel/core/transform_stack.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

std::string ShapeString(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// Applies `f` to a 3-vector (shape (3,)) or to each row of an (N, 3) array; the result has
// the shape of the input.
template <class F>
py::array_t<double> ApplyRows(const char* where, py::handle x, F f) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
  if (!a) {
    PyErr_Clear();
    throw InvalidInput(std::string(where) + ": expected a 3-vector or an (N, 3) array of numbers");
  }
  const bool single = a.ndim() == 1 && a.shape(0) == 3;
  if (!single && !(a.ndim() == 2 && a.shape(1) == 3)) {
    throw InvalidInput(std::string(where) + ": expected a 3-vector or an (N, 3) array, got shape " +
                       ShapeString(a));
  }
  const py::ssize_t n = single ? 1 : a.shape(0);
  py::array_t<double> out(single ? std::vector<py::ssize_t>{3} : std::vector<py::ssize_t>{n, 3});
  const double* in = a.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Vec3 r = f(Vec3(in[3 * i], in[3 * i + 1], in[3 * i + 2]));
    o[3 * i] = r.x();
    o[3 * i + 1] = r.y();
    o[3 * i + 2] = r.z();
  }
  return out;
}

// A 4x4 array-like as a matrix; InvalidInput for another shape.
Mat4 ToMat4(const ArrayLike& x, const char* where) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x.obj);
  if (!a || a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4) {
    throw InvalidInput(std::string(where) + ": expected a 4x4 array of numbers" +
                       (a ? ", got shape " + ShapeString(a) : std::string()));
  }
  Mat4 m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = a.at(r, c);
  }
  return m;
}

py::array_t<double> MatrixToNumpy(const Mat4& m) {
  py::array_t<double> a({4, 4});
  auto w = a.mutable_unchecked<2>();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) w(r, c) = m(r, c);
  }
  return a;
}

std::string MatrixRepr(const Mat4& m) {
  std::string s = "Transform([";
  for (int r = 0; r < 4; ++r) {
    s += r ? ", [" : "[";
    for (int c = 0; c < 4; ++c) s += (c ? ", " : "") + Repr(m(r, c));
    s += "]";
  }
  return s + "])";
}

std::string VecRepr(const Vec3& v) { return "(" + Repr(v.x()) + ", " + Repr(v.y()) + ", " + Repr(v.z()) + ")"; }

// `with stack.pushed():` pushes on entry and pops on exit, so the block cannot leak its
// transforms into what follows.
class PushedScope {
 public:
  explicit PushedScope(py::object stack) : owner_(std::move(stack)) {}

  py::object Enter() {
    TransformStack& s = owner_.cast<TransformStack&>();
    s.Push();
    depth_ = s.Depth();
    return owner_;
  }

  bool Exit(const py::object& excType, const py::object&, const py::object&) {
    TransformStack& s = owner_.cast<TransformStack&>();
    const std::size_t now = s.Depth();
    if (now == depth_) {
      s.Pop();
      return false;
    }
    // Unbalanced push / pop inside the block: restore the depth from before the block where
    // possible, and say so unless another exception is already on its way.
    while (s.Depth() >= depth_ && s.Depth() > 0) s.Pop();
    if (excType.is_none()) {
      throw InvalidInput("TransformStack.pushed: the with block entered at depth " + std::to_string(depth_) +
                         " but left it at depth " + std::to_string(now) + " (unbalanced push/pop inside)");
    }
    return false;
  }

 private:
  py::object owner_;
  std::size_t depth_ = 0;
};

void BindTransform(py::module_& m) {
  py::class_<Transform>(m, "Transform",
      "A 4x4 homogeneous transform with its inverse. Composition reads right to left as in C++:\n"
      "(a * b) (or a @ b) applies b first, then a. point() gets the translation and the\n"
      "projective divide, vector() only the linear part, normal() the inverse transpose.")
      .def(py::init<>(), "The identity.")
      .def_static("from_matrix",
                  [](const ArrayLike& m) { return Transform::FromMatrix(ToMat4(m, "Transform.from_matrix")); },
                  py::arg("matrix"),
                  "A general 4x4 matrix (numpy array or nested lists); InvalidInput if singular or not finite.")
      .def_static("translate", [](const Vec3Arg& d) { return Transform::Translate(d); }, py::arg("d"),
                  "Translation by the 3-vector d.")
      .def_static("scale", [](double s) { return Transform::Scale(s); }, py::arg("s"),
                  "Uniform scale by s (InvalidInput on 0).")
      .def_static("scale", [](const Vec3Arg& s) { return Transform::Scale(s.v); }, py::arg("s"),
                  "Scale by the factors s = (sx, sy, sz) (InvalidInput on a zero factor).")
      .def_static("rotate", [](double radians, const Vec3Arg& axis) { return Transform::Rotate(radians, axis); },
                  py::arg("radians"), py::arg("axis"),
                  "Rotation by `radians` about `axis` through the origin (right-handed); InvalidInput on a zero axis.")
      .def_static("rotate_degrees",
                  [](double degrees, const Vec3Arg& axis) { return Transform::RotateDegrees(degrees, axis); },
                  py::arg("degrees"), py::arg("axis"), "Rotation by `degrees` about `axis` through the origin.")
      .def_static("rotate_about",
                  [](double radians, const Vec3Arg& point, const Vec3Arg& axis) {
                    return Transform::RotateAbout(radians, point, axis);
                  },
                  py::arg("radians"), py::arg("point"), py::arg("axis"),
                  "Rotation by `radians` about the axis through `point` with direction `axis`.")
      .def_static("mirror", [](const Vec3Arg& n) { return Transform::Mirror(n); }, py::arg("normal"),
                  "Reflection in the plane through the origin with normal `normal` (need not be unit).")
      .def("__mul__", &Transform::operator*, py::is_operator(), "a * b: apply b first, then a.")
      .def("__matmul__", &Transform::operator*, py::is_operator(), "a @ b: the same as a * b.")
      .def("inverse", &Transform::Inverse, "The inverse transform (exact: kept alongside the matrix).")
      .def("point",
           [](const Transform& t, const ArrayLike& p) {
             return ApplyRows("Transform.point", p.obj, [&](const Vec3& v) { return t.Point(v); });
           },
           py::arg("p"), "Maps a point (shape (3,)) or the rows of an (N, 3) array of points; divides by w.")
      .def("vector",
           [](const Transform& t, const ArrayLike& v) {
             return ApplyRows("Transform.vector", v.obj, [&](const Vec3& x) { return t.Vector(x); });
           },
           py::arg("v"), "Maps a vector (or the rows of an (N, 3) array) by the linear part only.")
      .def("normal",
           [](const Transform& t, const ArrayLike& n) {
             return ApplyRows("Transform.normal", n.obj, [&](const Vec3& x) { return t.Normal(x); });
           },
           py::arg("n"), "Maps a normal (or the rows of an (N, 3) array) by the inverse transpose; not normalized.")
      .def("homogeneous",
           [](const Transform& t, const ArrayLike& p) {
             auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(p.obj);
             if (!a || a.ndim() != 1 || a.shape(0) != 4) {
               throw InvalidInput("Transform.homogeneous: expected a homogeneous 4-vector");
             }
             const Vec4 r = t.Homogeneous(Vec4(a.at(0), a.at(1), a.at(2), a.at(3)));
             py::array_t<double> out(4);
             for (int i = 0; i < 4; ++i) out.mutable_at(i) = r[i];
             return out;
           },
           py::arg("p"), "matrix @ p for a homogeneous 4-vector p (shape (4,)).")
      .def_property_readonly("matrix", [](const Transform& t) { return MatrixToNumpy(t.Matrix()); },
                             "The 4x4 matrix (a numpy copy).")
      .def_property_readonly("inverse_matrix", [](const Transform& t) { return MatrixToNumpy(t.InverseMatrix()); },
                             "The 4x4 inverse matrix (a numpy copy).")
      .def("is_identity", &Transform::IsIdentity, "True when the matrix is exactly the identity.")
      .def("is_affine", &Transform::IsAffine, "True when the last row is (0, 0, 0, 1).")
      .def("swaps_handedness", &Transform::SwapsHandedness,
           "True when the linear part has a negative determinant (a mesh must reverse its triangles).")
      .def("__eq__", [](const Transform& a, const Transform& b) { return a.Matrix() == b.Matrix(); },
           py::is_operator(), "Exact equality of the matrices.")
      .def("__repr__", [](const Transform& t) { return MatrixRepr(t.Matrix()); });
}

void BindTransformStack(py::module_& m) {
  py::class_<PushedScope>(m, "_PushedScope", "Context manager returned by TransformStack.pushed().")
      .def("__enter__", &PushedScope::Enter)
      .def("__exit__", &PushedScope::Exit);

  py::class_<TransformStack>(m, "TransformStack",
      "Hierarchical modelling with a stack of transforms (lecture 4.3, as OpenGL's matrix stack).\n"
      "Each call post-multiplies the current transform, so the transforms of a part are written in\n"
      "reverse order of their effect: translate(at); scale(size); box.transformed(stack.top)\n"
      "scales first, then moves. push() saves the current transform, pop() restores it;\n"
      "`with stack.pushed():` does both around a block.")
      .def(py::init<>(), "A stack holding the identity.")
      .def_property_readonly("top", [](const TransformStack& s) { return Transform(s.Top()); },
                             "The current transform (a copy: it does not change with the stack).")
      .def_property_readonly("depth", &TransformStack::Depth, "Number of pushes not yet popped.")
      .def("push", &TransformStack::Push, "Saves the current transform.")
      .def("pop", &TransformStack::Pop, "Restores the transform saved by the last push; InvalidInput without one.")
      .def("pushed", [](py::object self) { return PushedScope(std::move(self)); },
           "A context manager: `with stack.pushed(): ...` pushes on entry and pops on exit.")
      .def("apply", &TransformStack::Apply, py::arg("t"), "current = current * t.")
      .def("translate", [](TransformStack& s, const Vec3Arg& d) { s.Translate(d); }, py::arg("d"),
           "current = current * translate(d).")
      .def("scale", [](TransformStack& s, const Vec3Arg& f) { s.Scale(f); }, py::arg("s"),
           "current = current * scale(s) for s = (sx, sy, sz).")
      .def("scale", [](TransformStack& s, double f) { s.Scale(Vec3::Constant(f)); }, py::arg("s"),
           "current = current * scale(s), uniform.")
      .def("rotate", [](TransformStack& s, double r, const Vec3Arg& axis) { s.Rotate(r, axis); },
           py::arg("radians"), py::arg("axis"), "current = current * rotate(radians, axis).")
      .def("rotate_degrees", [](TransformStack& s, double d, const Vec3Arg& axis) { s.RotateDegrees(d, axis); },
           py::arg("degrees"), py::arg("axis"), "current = current * rotate_degrees(degrees, axis).")
      .def("load_identity", &TransformStack::LoadIdentity, "Replaces the current transform by the identity.")
      .def("__repr__", [](const TransformStack& s) {
        return "TransformStack(depth=" + std::to_string(s.Depth()) + ", top=" + MatrixRepr(s.Top().Matrix()) + ")";
      });
}

void BindBBox(py::module_& m) {
  py::class_<BBox>(m, "BBox", "Axis-aligned bounding box; empty (min = +inf, max = -inf) until a point is added.")
      .def(py::init<>(), "An empty box.")
      .def(py::init([](const Vec3Arg& lo, const Vec3Arg& hi) { return BBox{lo.v, hi.v}; }), py::arg("min"),
           py::arg("max"), "The box [min, max].")
      .def_property("min", [](const BBox& b) { return ToNumpy(b.min); },
                    [](BBox& b, const Vec3Arg& v) { b.min = v; }, "Lower corner (numpy copy).")
      .def_property("max", [](const BBox& b) { return ToNumpy(b.max); },
                    [](BBox& b, const Vec3Arg& v) { b.max = v; }, "Upper corner (numpy copy).")
      .def_property_readonly("empty", &BBox::Empty, "True when the box contains no point.")
      .def_property_readonly("size", [](const BBox& b) { return ToNumpy(b.Size()); }, "max - min (zero when empty).")
      .def_property_readonly("center", [](const BBox& b) { return ToNumpy(b.Center()); }, "(min + max) / 2.")
      .def_property_readonly("diagonal", &BBox::Diagonal, "Length of the diagonal (0 when empty).")
      .def("add", [](BBox& b, const Vec3Arg& p) { b.Add(p.v); }, py::arg("p"), "Grows the box to contain point p.")
      .def("add", [](BBox& b, const BBox& o) { b.Add(o); }, py::arg("box"), "Grows the box to contain `box`.")
      .def("contains", [](const BBox& b, const Vec3Arg& p) { return b.Contains(p); }, py::arg("p"),
           "True when p lies in the closed box.")
      .def("overlaps", &BBox::Overlaps, py::arg("other"), "True when the closed boxes share at least one point.")
      .def("__repr__", [](const BBox& b) {
        return "BBox(min=" + VecRepr(b.min) + ", max=" + VecRepr(b.max) + ")";
      });
}

void BindTolerance(py::module_& m) {
  py::class_<Tolerance>(m, "Tolerance",
      "What a tessellation must meet: chordal = the largest distance between the exact surface and\n"
      "its triangles (model units), angle = the largest angle between neighbouring facet normals\n"
      "(radians; 0 or negative means no angle limit). Wherever a Tolerance is asked for, a number t\n"
      "means Tolerance.chordal_only(t).")
      .def(py::init([](double chordal, double angle) { return Tolerance{chordal, angle}; }),
           py::arg("chordal") = Tolerance{}.chordal, py::arg("angle") = Tolerance{}.angle,
           "Tolerance(chordal=1e-3, angle=pi/6); keyword arguments as in C++ designated initializers.")
      .def_static("chordal_only", &Tolerance::Chordal, py::arg("chordal"),
                  "A tolerance with only a chordal bound (angle = 0), as C++ Tolerance::Chordal.")
      .def_readwrite("chordal", &Tolerance::chordal, "Largest distance to the exact surface (model units).")
      .def_readwrite("angle", &Tolerance::angle, "Largest angle between neighbouring facet normals (radians).")
      .def("check", [](const Tolerance& t, const std::string& where) { CheckTolerance(t, where.c_str()); },
           py::arg("where") = "Tolerance", "Raises InvalidInput naming the bad field.")
      .def("__repr__", [](const Tolerance& t) {
        return "Tolerance(chordal=" + Repr(t.chordal) + ", angle=" + Repr(t.angle) + ")";
      });

  // A number where a Tolerance is expected means a chordal bound alone (Tolerance.chordal_only),
  // as in read_csg and circle: the one tolerance argument type. Not range-checked here: the
  // tessellating call checks it and names the bad field.
  py::detail::get_type_info(typeid(Tolerance))->implicit_conversions.push_back(
      [](PyObject* obj, PyTypeObject*) -> PyObject* {
        if (PyBool_Check(obj) || !(PyFloat_Check(obj) || PyLong_Check(obj))) return nullptr;
        const double chordal = PyFloat_AsDouble(obj);
        if (chordal == -1.0 && PyErr_Occurred()) {
          PyErr_Clear();
          return nullptr;
        }
        return py::cast(Tolerance::Chordal(chordal)).release().ptr();
      });

  py::module_ eps = m.def_submodule("eps", "The named epsilons of kernel/core/tolerance.h.");
  eps.attr("MIN_RELATIVE_CHORDAL") = eps::kMinRelativeChordal;
  eps.attr("MAX_SEGMENTS") = eps::kMaxSegments;
  eps.attr("RELATIVE") = eps::kRelative;
}

}  // namespace

void BindCore(py::module_& m) {
  BindTransform(m);
  BindTransformStack(m);
  BindBBox(m);
  BindTolerance(m);
}

}  // namespace gestalt::python
