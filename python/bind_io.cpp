// Bindings of io/mesh_io.h: mesh files (STL, OBJ, PLY, OFF, 3MF, glTF, Draco).
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "python/common.h"
#include "python/limits_arg.h"

namespace gestalt::python {
namespace {

MeshFormat ParseFormat(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!name.empty() && name[0] == '.') name.erase(0, 1);
  if (name == "stl") return MeshFormat::kStl;
  if (name == "obj") return MeshFormat::kObj;
  if (name == "ply") return MeshFormat::kPly;
  if (name == "off") return MeshFormat::kOff;
  if (name == "3mf") return MeshFormat::k3mf;
  if (name == "gltf") return MeshFormat::kGltf;
  if (name == "glb") return MeshFormat::kGlb;
  if (name == "drc") return MeshFormat::kDraco;
  throw InvalidInput("mesh format: unknown format '" + name + "' (expected stl, obj, ply, off, 3mf, gltf, glb or drc)");
}

const char* FormatName(MeshFormat f) {
  switch (f) {
    case MeshFormat::kStl: return "stl";
    case MeshFormat::kObj: return "obj";
    case MeshFormat::kPly: return "ply";
    case MeshFormat::kOff: return "off";
    case MeshFormat::k3mf: return "3mf";
    case MeshFormat::kGltf: return "gltf";
    case MeshFormat::kGlb: return "glb";
    case MeshFormat::kDraco: return "drc";
  }
  return "?";
}

MeshWriteOptions WriteOptions(bool binary, int dracoPositionBits, int dracoNormalBits, const std::string& unit) {
  MeshWriteOptions o;
  o.binary = binary;
  o.dracoPositionBits = dracoPositionBits;
  o.dracoNormalBits = dracoNormalBits;
  o.unit = LengthUnitFromName(unit);
  return o;
}

constexpr const char* kWriteOptionsDoc =
    "binary applies to STL and PLY (OBJ and OFF are text). draco_position_bits (1..30, or 0 for\n"
    "float32 kept exactly) and draco_normal_bits quantize Draco files: each coordinate lands within\n"
    "half a step, (largest bounding-box side) / (2^bits - 1) / 2, of its float32 value. unit ('um',\n"
    "'mm', 'cm', 'm', 'in', 'ft') is that of the mesh's numbers: 3MF records it, glTF (metres by\n"
    "definition) gets a root node scale (0.001 for 'mm'); STL, OBJ, PLY, OFF and Draco record none.";

constexpr const char* kReadUnitDoc =
    " unit ('um', 'mm', 'cm', 'm', 'in', 'ft') is that of the numbers returned: 3MF and glTF\n"
    "lengths convert to it (exactly, for a file written in that unit); other formats record none.";

}  // namespace

void BindIo(py::module_& m) {
  m.def("read_mesh",
        [](const std::filesystem::path& path, const std::string& unit, const std::optional<py::dict>& limits) {
          const MeshReadOptions o{.unit = LengthUnitFromName(unit), .limits = LimitsArg(limits)};
          py::gil_scoped_release release;
          return ReadMesh(path.string(), o);
        },
        py::arg("path"), py::arg("unit") = "mm", py::kw_only(), py::arg("limits") = py::none(),
        (std::string("Reads a mesh file (str or os.PathLike); the format follows from the extension (.stl, .obj,\n"
                     ".ply, .off, .3mf, .gltf, .glb, .drc). Several objects in one file are merged into one mesh. STL vertices\n"
                     "with equal positions are welded. A broken file raises ParseError\n"
                     "naming the file and the line or byte offset.") + kReadUnitDoc + kLimitsDoc).c_str());
  m.def("write_mesh",
        [](const Mesh& mesh, const std::filesystem::path& path, bool binary, int positionBits, int normalBits,
           const std::string& unit) {
          Checked(mesh, "write_mesh");
          const MeshWriteOptions o = WriteOptions(binary, positionBits, normalBits, unit);
          py::gil_scoped_release release;
          WriteMesh(mesh, path.string(), o);
        },
        py::arg("mesh"), py::arg("path"), py::arg("binary") = true, py::arg("draco_position_bits") = 14,
        py::arg("draco_normal_bits") = 10, py::arg("unit") = "mm",
        (std::string("Writes a mesh; the format follows from the extension. Text formats write the\n"
                     "shortest decimals that read back exactly. ") + kWriteOptionsDoc).c_str());
  m.def("read_mesh_from_bytes",
        [](const py::bytes& data, const std::string& format, const std::string& name, const std::string& unit,
           const std::optional<py::dict>& limits) {
          const std::string_view bytes = data;
          const MeshFormat f = ParseFormat(format);
          const MeshReadOptions o{.unit = LengthUnitFromName(unit), .limits = LimitsArg(limits)};
          py::gil_scoped_release release;
          return ReadMeshFromMemory(bytes, f, name, o);
        },
        py::arg("data"), py::arg("format"), py::arg("name") = "<bytes>", py::arg("unit") = "mm", py::kw_only(),
        py::arg("limits") = py::none(),
        (std::string("Reads a mesh from bytes in `format` ('stl', 'obj', 'ply', 'off', '3mf', 'gltf',\n"
                     "'glb' or 'drc'); `name` is used in errors.") + kReadUnitDoc + kLimitsDoc).c_str());
  m.def("write_mesh_to_bytes",
        [](const Mesh& mesh, const std::string& format, bool binary, int positionBits, int normalBits,
           const std::string& unit) {
          Checked(mesh, "write_mesh_to_bytes");
          const MeshWriteOptions o = WriteOptions(binary, positionBits, normalBits, unit);
          std::string out;
          {
            const MeshFormat f = ParseFormat(format);
            py::gil_scoped_release release;
            out = WriteMeshToMemory(mesh, f, o);
          }
          return py::bytes(out);
        },
        py::arg("mesh"), py::arg("format"), py::arg("binary") = true, py::arg("draco_position_bits") = 14,
        py::arg("draco_normal_bits") = 10, py::arg("unit") = "mm",
        "The bytes of the file write_mesh would write in `format`.");
  m.def("mesh_format_from_path",
        [](const std::filesystem::path& path) { return FormatName(MeshFormatFromPath(path.string())); },
        py::arg("path"),
        "'stl', 'obj', 'ply', 'off', '3mf', 'gltf', 'glb' or 'drc' for a path's extension; InvalidInput\n"
        "for another.");
}

}  // namespace gestalt::python
