// Shared pieces of the Python bindings: argument types, array helpers, the binders' entry
// points. Internal to python/; nothing here is part of the C++ API.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kernel/core/vec.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::python {

namespace py = pybind11;

// A 3-vector argument: any sequence of three numbers (tuple, list, numpy array of shape (3,)).
// It is read through the sequence protocol, so it works without numpy (the pyenv Python has
// none); results that are vectors are numpy arrays.
struct Vec3Arg {
  Vec3 v = Vec3::Zero();
  operator const Vec3&() const { return v; }  // NOLINT: implicit on purpose
};

// Any object numpy can read as an array (nested sequences, numpy arrays); it is checked and
// copied by the To*Vector functions below. Only gives the signatures a readable type name.
struct ArrayLike {
  py::object obj;
};

// A double as Python's repr prints it (shortest round-trip decimal).
std::string Repr(double d);

// A 3-vector as a new numpy array of shape (3,).
py::array_t<double> ToNumpy(const Vec3& v);

// Array-likes to mesh arrays (copies). Raise InvalidInput naming `what` for a wrong shape or
// element type, or an index that is negative or above 2^32 - 1. An empty sequence is empty.
std::vector<Vec3> ToVec3Vector(py::handle values, const std::string& what);
std::vector<Triangle> ToTriangleVector(py::handle values, const std::string& what);
std::vector<std::uint32_t> ToIndexVector(py::handle values, const std::string& what);

// OpenSCAD's radius-or-diameter arguments: r, or d / 2; `fallback` when neither is given
// (InvalidInput naming `what` when there is none, or when both are given).
double RadiusOrDiameter(std::optional<double> r, std::optional<double> d, const std::string& what,
                        std::optional<double> fallback = std::nullopt);

// `mesh` after mesh.CheckIndices(where): every binding that passes a Mesh from Python to C++
// checks it first, so an index written through a numpy view cannot crash the kernel.
const Mesh& Checked(const Mesh& mesh, const char* where);

// "fast" or "exact" (InvalidInput otherwise): the `engine` argument of the CSG bindings.
BooleanEngine EngineArg(const std::string& engine);

// Binders, one per area (bind_*.cpp); called in this order from module.cpp.
void BindErrors(py::module_& m);
void BindCore(py::module_& m);
void BindMesh(py::module_& m);
void BindPrimitives(py::module_& m);
void BindAnalysis(py::module_& m);
void BindIo(py::module_& m);
void BindRender(py::module_& m);

}  // namespace gestalt::python

namespace pybind11::detail {

template <>
struct type_caster<gestalt::python::Vec3Arg> {
  PYBIND11_TYPE_CASTER(gestalt::python::Vec3Arg, const_name("collections.abc.Sequence[float]"));

  bool load(handle src, bool /*convert*/) {
    if (!src || PyUnicode_Check(src.ptr()) || PyBytes_Check(src.ptr()) || !PySequence_Check(src.ptr())) {
      return false;
    }
    const Py_ssize_t n = PySequence_Size(src.ptr());
    if (n != 3) {
      PyErr_Clear();
      return false;
    }
    for (Py_ssize_t i = 0; i < 3; ++i) {
      object item = reinterpret_steal<object>(PySequence_GetItem(src.ptr(), i));
      if (!item || PyUnicode_Check(item.ptr())) {
        PyErr_Clear();
        return false;
      }
      const double x = PyFloat_AsDouble(item.ptr());
      if (x == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        return false;
      }
      value.v[i] = x;
    }
    return true;
  }

  // Only default arguments are cast back (results use ToNumpy): a tuple, so that defining the
  // module's functions does not import numpy.
  static handle cast(const gestalt::python::Vec3Arg& src, return_value_policy, handle) {
    return make_tuple(src.v[0], src.v[1], src.v[2]).release();
  }
};

template <>
struct type_caster<gestalt::python::ArrayLike> {
  PYBIND11_TYPE_CASTER(gestalt::python::ArrayLike, const_name("numpy.typing.ArrayLike"));

  bool load(handle src, bool /*convert*/) {
    if (!src) return false;
    value.obj = reinterpret_borrow<object>(src);
    return true;
  }
};

}  // namespace pybind11::detail
