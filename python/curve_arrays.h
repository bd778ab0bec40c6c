// Point arrays of the curve bindings: (D,) and (N, D) numpy arrays to and from Point<D>.
// Internal to python/ (bind_curve.cpp, bind_cubic.cpp).
#pragma once

#include <string>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/curve/point.h"
#include "python/common.h"

namespace gestalt::python {

using DArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

inline DArray AsArray(py::handle values, const std::string& what) {
  auto a = DArray::ensure(values);
  if (!a) {
    PyErr_Clear();
    throw InvalidInput(what + ": expected an array of numbers");
  }
  return a;
}

// The number of columns of an (N, D) array-like (0 if it is not two-dimensional).
inline py::ssize_t Columns(py::handle values, const std::string& what) {
  const DArray a = AsArray(values, what);
  return a.ndim() == 2 ? a.shape(1) : (a.ndim() == 1 ? a.shape(0) : 0);
}

template <int D>
Point<D> ToPoint(py::handle value, const std::string& what) {
  const DArray a = AsArray(value, what);
  if (a.ndim() != 1 || a.shape(0) != D) {
    throw InvalidInput(what + ": expected " + std::to_string(D) + " numbers");
  }
  Point<D> p;
  for (int i = 0; i < D; ++i) p[i] = a.data()[i];
  return p;
}

template <int D>
std::vector<Point<D>> ToPoints(py::handle values, const std::string& what) {
  const DArray a = AsArray(values, what);
  if (a.ndim() != 2 || a.shape(1) != D) {
    throw InvalidInput(what + ": expected an (N, " + std::to_string(D) + ") array of numbers");
  }
  std::vector<Point<D>> out(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < D; ++k) out[i][k] = a.data()[i * D + static_cast<std::size_t>(k)];
  return out;
}

template <int D>
py::array_t<double> PointToNumpy(const Point<D>& p) {
  py::array_t<double> a(D);
  auto w = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < D; ++i) w(i) = p[i];
  return a;
}

template <int D>
py::array_t<double> PointsToNumpy(const std::vector<Point<D>>& pts) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(D)});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (py::ssize_t k = 0; k < D; ++k) w(static_cast<py::ssize_t>(i), k) = pts[i][k];
  return a;
}

// Evaluate at a float (a (D,) array) or at an array of parameters (an (N, D) array).
template <int D, class F>
py::object EvalMany(py::handle t, F&& f) {
  if (PyFloat_Check(t.ptr()) || PyLong_Check(t.ptr())) return PointToNumpy<D>(f(t.cast<double>()));
  const DArray a = AsArray(t, "parameter");
  std::vector<Point<D>> pts(static_cast<std::size_t>(a.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = f(a.data()[i]);
  return PointsToNumpy<D>(pts);
}

}  // namespace gestalt::python
