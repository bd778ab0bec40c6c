// repr() for the classes whose binders give none: "Name(field=value, ...)" from the fields
// listed here (attributes, zero-argument methods, "#name" for a length), read through the
// Python API so it shows what a script would see. Vectors print as lists.
#include <string>
#include <utility>
#include <vector>

#include "python/common.h"

namespace gestalt::python {
namespace {

std::string FieldRepr(py::handle self, const std::string& field) {
  const bool length = field[0] == '#';
  const std::string name = length ? field.substr(1) : field;
  py::object value = self.attr(name.c_str());
  if (PyCallable_Check(value.ptr())) value = value();
  if (length) return name + "=" + std::to_string(py::len(value));
  if (py::hasattr(value, "tolist")) value = value.attr("tolist")();  // a numpy array or scalar
  return name + "=" + std::string(py::repr(value));
}

}  // namespace

void BindRepr(py::module_& m) {
  const std::vector<std::pair<const char*, std::vector<std::string>>> fields = {
      {"Camera", {"width", "height", "is_perspective"}},
      {"CsgTree", {"planned_operations"}},
      {"FractalTerrain", {"height_bound"}},
      {"Frame", {"origin", "tangent", "normal"}},
      {"LSystem", {"axiom", "seed", "stochastic"}},
      {"LevelSetMesh", {"voxel_size", "level_set_deviation"}},
      {"LimitSurface", {"face_count"}},
      {"NurbsSurface", {"degree_u", "degree_v", "count_u", "count_v"}},
      {"ParametricLSystem", {"rule_count"}},
      {"ParticleEmitter", {"shape", "rate", "burst", "parent", "lifetime"}},
      {"ParticleFrame", {"time", "#ages", "steps"}},
      {"ParticleSystem", {"emitter_count"}},
      {"Scene", {"node_count", "geometry_count"}},
      {"SceneMeshes", {"#meshes", "tessellations"}},
      {"Shape2d", {"#contours", "area"}},
      {"TurtlePath", {"segment_count"}},
      {"VoxelGrid", {"resolution", "voxel_size", "count"}},
      {"WeldResult", {"merged_vertices", "dropped_triangles"}},
  };
  for (const auto& [name, list] : fields) {
    py::object cls = m.attr(name);
    cls.attr("__repr__") = py::cpp_function(
        [name = std::string(name), list](py::handle self) {
          std::string out = name + "(";
          for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + FieldRepr(self, list[i]);
          return out + ")";
        },
        py::name("__repr__"), py::is_method(cls));
  }
}

}  // namespace gestalt::python
