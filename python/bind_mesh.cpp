// Bindings of kernel/mesh/mesh.h: Mesh, whose arrays are numpy views of the C++ vectors.
//
// mesh.positions (N, 3) float64, mesh.triangles (F, 3) uint32, mesh.normals (N, 3) or (0, 3),
// mesh.face_ids (F,) uint32 are writable views into the std::vector storage, not copies. Each
// view holds a reference to the Mesh, so it stays valid after `del mesh`. A view cannot follow
// a reallocation, so an operation that may resize an array (append, assigning an array of a
// different length) raises BufferError while a view of it is alive, as Python's bytearray does.
#include <algorithm>
#include <array>
#include <sstream>
#include <string>
#include <optional>
#include <unordered_map>

#include "kernel/core/error.h"
#include "kernel/mesh/mesh.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three contiguous doubles");
static_assert(sizeof(Triangle) == 3 * sizeof(std::uint32_t), "Triangle must be three contiguous uint32");

enum Field { kPositions = 0, kTriangles, kNormals, kFaceIds, kFieldCount };
const char* const kFieldNames[kFieldCount] = {"positions", "triangles", "normals", "face_ids"};

// Live numpy views per mesh and field. A mesh with live views is kept alive by them, so its
// address cannot be reused while it has an entry here. Only touched with the GIL held; never
// destroyed, so a view freed late in interpreter shutdown still finds it.
auto& gLiveViews = *new std::unordered_map<const Mesh*, std::array<int, kFieldCount>>();

struct ViewKeeper {
  py::object mesh;  // keeps the Mesh (and whatever owns it) alive
  const Mesh* key;
  Field field;
};

void ReleaseView(void* p) {
  auto* keeper = static_cast<ViewKeeper*>(p);
  auto it = gLiveViews.find(keeper->key);
  if (it != gLiveViews.end()) {
    --it->second[keeper->field];
    bool any = false;
    for (int c : it->second) any = any || c > 0;
    if (!any) gLiveViews.erase(it);
  }
  delete keeper;
}

int LiveViews(const Mesh& m, Field f) {
  auto it = gLiveViews.find(&m);
  return it == gLiveViews.end() ? 0 : it->second[f];
}

void RequireNoViews(const Mesh& m, Field f, const char* operation) {
  if (const int n = LiveViews(m, f); n > 0) {
    throw py::buffer_error(std::string(operation) + ": " + std::to_string(n) + " numpy view" + (n > 1 ? "s" : "") +
                           " of mesh." + kFieldNames[f] +
                           " still alive; this would reallocate the array under it. Delete the view, "
                           "or take a copy (numpy.array(view)) first.");
  }
}

// A writable view of `rows` x `cols` elements at `data`, owned by `self`.
py::array MakeView(py::object self, Field field, const py::dtype& dtype, void* data, py::ssize_t rows,
                   std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides) {
  if (rows == 0 || data == nullptr) return py::array(dtype, shape, strides);  // fresh, empty
  const Mesh* key = &self.cast<const Mesh&>();
  auto* keeper = new ViewKeeper{self, key, field};
  py::capsule base(keeper, &ReleaseView);
  ++gLiveViews[key][field];
  return py::array(dtype, std::move(shape), std::move(strides), data, base);
}

py::array PositionsView(py::object self) {
  Mesh& m = self.cast<Mesh&>();
  const auto n = static_cast<py::ssize_t>(m.positions.size());
  return MakeView(self, kPositions, py::dtype::of<double>(), m.positions.empty() ? nullptr : m.positions[0].data(),
                  n, {n, 3}, {sizeof(Vec3), sizeof(double)});
}

py::array NormalsView(py::object self) {
  Mesh& m = self.cast<Mesh&>();
  const auto n = static_cast<py::ssize_t>(m.normals.size());
  return MakeView(self, kNormals, py::dtype::of<double>(), m.normals.empty() ? nullptr : m.normals[0].data(), n,
                  {n, 3}, {sizeof(Vec3), sizeof(double)});
}

py::array TrianglesView(py::object self) {
  Mesh& m = self.cast<Mesh&>();
  const auto n = static_cast<py::ssize_t>(m.triangles.size());
  return MakeView(self, kTriangles, py::dtype::of<std::uint32_t>(),
                  m.triangles.empty() ? nullptr : m.triangles[0].data(), n, {n, 3},
                  {sizeof(Triangle), sizeof(std::uint32_t)});
}

py::array FaceIdsView(py::object self) {
  Mesh& m = self.cast<Mesh&>();
  const auto n = static_cast<py::ssize_t>(m.faceIds.size());
  return MakeView(self, kFaceIds, py::dtype::of<std::uint32_t>(), m.faceIds.empty() ? nullptr : m.faceIds.data(),
                  n, {n}, {sizeof(std::uint32_t)});
}

// Replaces a field by `value`: in place when the length is unchanged (views see the new
// values), otherwise only when no view of the field is alive.
template <class T>
void Assign(Mesh& m, Field field, std::vector<T>& target, std::vector<T>&& value) {
  if (value.size() == target.size()) {
    std::copy(value.begin(), value.end(), target.begin());
    return;
  }
  RequireNoViews(m, field, (std::string("setting mesh.") + kFieldNames[field]).c_str());
  target = std::move(value);
}

std::string MeshRepr(const Mesh& m) {
  std::ostringstream s;
  s << "Mesh(vertices=" << m.positions.size() << ", triangles=" << m.triangles.size();
  if (!m.normals.empty()) s << ", normals=" << m.normals.size();
  if (!m.faceIds.empty()) s << ", face_ids=" << m.faceIds.size();
  s << ")";
  return s.str();
}

}  // namespace

namespace {

std::string ShapeOf(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// Integer array of shape (rows, cols) (cols == 0: one-dimensional) into uint32 values.
template <class Int>
std::vector<std::uint32_t> CopyIndices(const py::array& any, const std::string& what) {
  auto a = py::array_t<Int, py::array::c_style | py::array::forcecast>::ensure(any);
  if (!a) throw InvalidInput(what + ": cannot read the indices as integers");
  std::vector<std::uint32_t> out(static_cast<std::size_t>(a.size()));
  const Int* in = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (in[i] < 0 || static_cast<std::uint64_t>(in[i]) > UINT32_MAX) {
      throw InvalidInput(what + ": index " + std::to_string(in[i]) + " at position " + std::to_string(i) +
                         " is outside [0, 2^32 - 1]");
    }
    out[i] = static_cast<std::uint32_t>(in[i]);
  }
  return out;
}

std::vector<std::uint32_t> ToIndices(py::handle values, const std::string& what, py::ssize_t cols) {
  const std::string expected = cols ? "an (F, 3) array of integers" : "a one-dimensional array of integers";
  py::array a = py::array::ensure(values);
  if (!a) {
    throw InvalidInput(what + ": expected " + expected);
  }
  if (a.size() == 0) return {};
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw InvalidInput(what + ": expected " + expected + ", got dtype " + std::string(py::str(a.dtype())));
  }
  if (cols ? (a.ndim() != 2 || a.shape(1) != cols) : a.ndim() != 1) {
    throw InvalidInput(what + ": expected " + expected + ", got shape " + ShapeOf(a));
  }
  return kind == 'u' ? CopyIndices<std::uint64_t>(a, what) : CopyIndices<std::int64_t>(a, what);
}

}  // namespace

std::vector<Vec3> ToVec3Vector(py::handle values, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a) {
    PyErr_Clear();
    throw InvalidInput(what + ": expected an (N, 3) array of numbers");
  }
  if (a.size() == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw InvalidInput(what + ": expected an (N, 3) array of numbers, got shape " + ShapeOf(a));
  }
  std::vector<Vec3> out(static_cast<std::size_t>(a.shape(0)));
  const double* in = a.data();
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
  return out;
}

std::vector<Triangle> ToTriangleVector(py::handle values, const std::string& what) {
  const std::vector<std::uint32_t> flat = ToIndices(values, what, 3);
  std::vector<Triangle> out(flat.size() / 3);
  for (std::size_t f = 0; f < out.size(); ++f) out[f] = {flat[3 * f], flat[3 * f + 1], flat[3 * f + 2]};
  return out;
}

std::vector<std::uint32_t> ToIndexVector(py::handle values, const std::string& what) {
  return ToIndices(values, what, 0);
}

const Mesh& Checked(const Mesh& mesh, const char* where) {
  mesh.CheckIndices(where);
  return mesh;
}

void BindMesh(py::module_& m) {
  py::class_<Mesh>(m, "Mesh",
      "Indexed triangles, the currency of gestalt. positions is (N, 3) float64, triangles (F, 3)\n"
      "uint32 (counter-clockwise seen from outside for a closed mesh), normals empty or (N, 3),\n"
      "face_ids empty or (F,) uint32 (which input face or primitive a triangle came from).\n\n"
      "The four arrays are writable numpy views of the C++ storage (no copy); a view keeps the\n"
      "mesh alive. Operations that would reallocate an array raise BufferError while a view of it\n"
      "is alive (delete the view or copy it first).")
      .def(py::init<>(), "An empty mesh.")
      .def(py::init([](const ArrayLike& positions, const ArrayLike& triangles, const std::optional<ArrayLike>& normals,
              const std::optional<ArrayLike>& faceIds) {
             Mesh mesh;
             mesh.positions = ToVec3Vector(positions.obj, "Mesh: positions");
             mesh.triangles = ToTriangleVector(triangles.obj, "Mesh: triangles");
             if (normals) mesh.normals = ToVec3Vector(normals->obj, "Mesh: normals");
             if (faceIds) mesh.faceIds = ToIndexVector(faceIds->obj, "Mesh: face_ids");
             mesh.CheckIndices("Mesh");
             return mesh;
           }),
           py::arg("positions"), py::arg("triangles"), py::kw_only(), py::arg("normals") = py::none(),
           py::arg("face_ids") = py::none(),
           "A mesh from array-likes (copied): positions (N, 3) numbers, triangles (F, 3) integers in\n"
           "[0, N), optional normals (N, 3) and face_ids (F,). Raises InvalidInput (a ValueError) for\n"
           "a wrong shape, a non-integer or out-of-range index, or a NaN / Inf coordinate.")
      .def_property("positions", &PositionsView,
                    [](Mesh& self, const ArrayLike& v) {
                      Assign(self, kPositions, self.positions, ToVec3Vector(v.obj, "mesh.positions"));
                    },
                    "(N, 3) float64 view of the vertex positions (writable, no copy). Assigning copies\n"
                    "into the mesh (in place when N is unchanged).")
      .def_property("triangles", &TrianglesView,
                    [](Mesh& self, const ArrayLike& v) {
                      Assign(self, kTriangles, self.triangles, ToTriangleVector(v.obj, "mesh.triangles"));
                    },
                    "(F, 3) uint32 view of the vertex indices of each triangle (writable, no copy).")
      .def_property("normals", &NormalsView,
                    [](Mesh& self, const ArrayLike& v) {
                      Assign(self, kNormals, self.normals, ToVec3Vector(v.obj, "mesh.normals"));
                    },
                    "(N, 3) float64 view of the per-vertex normals, or (0, 3) when the mesh has none.")
      .def_property("face_ids", &FaceIdsView,
                    [](Mesh& self, const ArrayLike& v) {
                      Assign(self, kFaceIds, self.faceIds, ToIndexVector(v.obj, "mesh.face_ids"));
                    },
                    "(F,) uint32 view of the per-triangle face ids, or (0,) when the mesh has none.")
      .def_property_readonly("vertex_count", &Mesh::VertexCount, "Number of vertices (N).")
      .def_property_readonly("triangle_count", &Mesh::TriangleCount, "Number of triangles (F).")
      .def_property_readonly("empty", &Mesh::Empty, "True when the mesh has no triangles.")
      .def("bounds", &Mesh::Bounds, "The bounding box of the positions (a BBox).")
      .def("check_indices",
           [](const Mesh& self, const std::string& where) { self.CheckIndices(where.c_str()); },
           py::arg("where") = "Mesh",
           "Raises InvalidInput for an out-of-range index, a non-finite position or optional arrays\n"
           "of the wrong length; the message starts with `where`.")
      .def("transformed",
           [](const Mesh& self, const Transform& t) { return Checked(self, "Mesh.transformed").Transformed(t); },
           py::arg("t"),
           "A new mesh with positions mapped by t, normals by its inverse transpose; a transform that\n"
           "swaps handedness also reverses the triangles, so outward stays outward.")
      .def("append",
           [](Mesh& self, const Mesh& other) {
             Checked(other, "Mesh.append");
             for (int f = 0; f < kFieldCount; ++f) RequireNoViews(self, static_cast<Field>(f), "Mesh.append");
             if (&self == &other) {
               const Mesh copy = other;
               self.Append(copy);
             } else {
               self.Append(other);
             }
           },
           py::arg("other"),
           "Appends `other` in place (indices offset; normals and face ids kept only when both meshes\n"
           "have them). BufferError while a numpy view of this mesh is alive.")
      .def("flipped", &Mesh::Flipped, "A new mesh with every triangle reversed (inside out) and normals negated.")
      .def("copy", [](const Mesh& self) { return Mesh(self); }, "A deep copy.")
      .def("__copy__", [](const Mesh& self) { return Mesh(self); })
      .def("__deepcopy__", [](const Mesh& self, py::dict) { return Mesh(self); }, py::arg("memo"))
      .def("__eq__",
           [](const Mesh& a, const Mesh& b) {
             return a.positions == b.positions && a.triangles == b.triangles && a.normals == b.normals &&
                    a.faceIds == b.faceIds;
           },
           py::is_operator(), "Exact equality of all four arrays.")
      .def("__repr__", &MeshRepr);
}

}  // namespace gestalt::python
