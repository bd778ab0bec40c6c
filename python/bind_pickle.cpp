// Pickling (copy, multiprocessing, Dask) of Mesh, Solid, Shape2d, Tolerance and Transform.
// States are versioned tuples of plain Python values and bytes, so unpickling needs no numpy.
// A Solid travels as its rounded mesh and is proven again when unpickled (its exact
// coordinates do not leave the kernel); everything else round-trips bit for bit.
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"
#include "kernel/core/transform.h"
#include "kernel/csg/solid.h"
#include "kernel/shape2d/shape2d.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

constexpr int kStateVersion = 1;

template <class T>
py::bytes Bytes(const std::vector<T>& v) {
  return py::bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T>
std::vector<T> FromBytes(py::handle b, const char* what) {
  const std::string_view s = b.cast<py::bytes>();
  if (s.size() % sizeof(T) != 0) throw InvalidInput(std::string("unpickling ") + what + ": truncated array");
  std::vector<T> v(s.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), s.data(), s.size());
  return v;
}

// The tuple of a state, after checking its length and version.
py::tuple State(const py::tuple& t, std::size_t size, const char* what) {
  if (t.size() != size || t[0].cast<int>() != kStateVersion) {
    throw InvalidInput(std::string("unpickling ") + what + ": not a version " + std::to_string(kStateVersion) +
                       " state of " + std::to_string(size - 1) + " fields");
  }
  return t;
}

}  // namespace

void BindPickle(py::module_& m) {
  py::reinterpret_borrow<py::class_<Mesh>>(m.attr("Mesh")).def(py::pickle(
      [](const Mesh& x) {
        return py::make_tuple(kStateVersion, Bytes(x.positions), Bytes(x.triangles), Bytes(x.normals), Bytes(x.faceIds));
      },
      [](const py::tuple& state) {
        const py::tuple t = State(state, 5, "Mesh");
        Mesh x;
        x.positions = FromBytes<Vec3>(t[1], "Mesh");
        x.triangles = FromBytes<Triangle>(t[2], "Mesh");
        x.normals = FromBytes<Vec3>(t[3], "Mesh");
        x.faceIds = FromBytes<std::uint32_t>(t[4], "Mesh");
        x.CheckIndices("unpickling Mesh");
        return x;
      }));
  py::reinterpret_borrow<py::class_<Solid>>(m.attr("Solid")).def(py::pickle(
      [](const Solid& s) { return py::make_tuple(kStateVersion, s.ToMesh()); },
      [](const py::tuple& state) { return Solid(State(state, 2, "Solid")[1].cast<const Mesh&>()); }));
  py::object shape2d = m.attr("Shape2d");
  py::reinterpret_borrow<py::class_<Shape2d>>(shape2d).def(py::pickle(
      [](py::object s) { return py::make_tuple(kStateVersion, s.attr("contours")); },
      [shape2d](const py::tuple& state) { return shape2d(State(state, 2, "Shape2d")[1]).cast<Shape2d>(); }));
  py::reinterpret_borrow<py::class_<Tolerance>>(m.attr("Tolerance")).def(py::pickle(
      [](const Tolerance& t) { return py::make_tuple(kStateVersion, t.chordal, t.angle); },
      [](const py::tuple& state) {
        const py::tuple t = State(state, 3, "Tolerance");
        return Tolerance{t[1].cast<double>(), t[2].cast<double>()};
      }));
  // The matrix only: the inverse is computed again (Transform::FromMatrix), equal to the kept
  // one up to rounding.
  py::reinterpret_borrow<py::class_<Transform>>(m.attr("Transform")).def(py::pickle(
      [](const Transform& x) {
        py::list entries;
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c) entries.append(x.Matrix()(r, c));
        return py::make_tuple(kStateVersion, py::tuple(entries));
      },
      [](const py::tuple& state) {
        const py::tuple entries = State(state, 2, "Transform")[1].cast<py::tuple>();
        if (entries.size() != 16) throw InvalidInput("unpickling Transform: expected 16 matrix entries");
        Mat4 matrix;
        for (int i = 0; i < 16; ++i) matrix(i / 4, i % 4) = entries[i].cast<double>();
        return Transform::FromMatrix(matrix);
      }));
}

}  // namespace gestalt::python
