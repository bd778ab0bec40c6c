// Bindings of io/mesh_io.h: mesh files (STL, OBJ, PLY, OFF).
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

MeshFormat ParseFormat(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!name.empty() && name[0] == '.') name.erase(0, 1);
  if (name == "stl") return MeshFormat::kStl;
  if (name == "obj") return MeshFormat::kObj;
  if (name == "ply") return MeshFormat::kPly;
  if (name == "off") return MeshFormat::kOff;
  throw InvalidInput("mesh format: unknown format '" + name + "' (expected stl, obj, ply or off)");
}

const char* FormatName(MeshFormat f) {
  switch (f) {
    case MeshFormat::kStl: return "stl";
    case MeshFormat::kObj: return "obj";
    case MeshFormat::kPly: return "ply";
    case MeshFormat::kOff: return "off";
  }
  return "?";
}

}  // namespace

void BindIo(py::module_& m) {
  m.def("read_mesh",
        [](const std::filesystem::path& path) {
          py::gil_scoped_release release;
          return ReadMesh(path.string());
        },
        py::arg("path"),
        "Reads a mesh file (str or os.PathLike); the format follows from the extension (.stl, .obj,\n"
        ".ply, .off). STL vertices with equal positions are welded. A broken file raises ParseError\n"
        "naming the file and the line or byte offset.");
  m.def("write_mesh",
        [](const Mesh& mesh, const std::filesystem::path& path, bool binary) {
          Checked(mesh, "write_mesh");
          MeshWriteOptions o;
          o.binary = binary;
          py::gil_scoped_release release;
          WriteMesh(mesh, path.string(), o);
        },
        py::arg("mesh"), py::arg("path"), py::arg("binary") = true,
        "Writes a mesh; the format follows from the extension. binary applies to STL and PLY (OBJ\n"
        "and OFF are text). Text formats write the shortest decimals that read back exactly.");
  m.def("read_mesh_from_bytes",
        [](const py::bytes& data, const std::string& format, const std::string& name) {
          const std::string_view bytes = data;
          const MeshFormat f = ParseFormat(format);
          py::gil_scoped_release release;
          return ReadMeshFromMemory(bytes, f, name);
        },
        py::arg("data"), py::arg("format"), py::arg("name") = "<bytes>",
        "Reads a mesh from bytes in `format` ('stl', 'obj', 'ply' or 'off'); `name` is used in errors.");
  m.def("write_mesh_to_bytes",
        [](const Mesh& mesh, const std::string& format, bool binary) {
          Checked(mesh, "write_mesh_to_bytes");
          MeshWriteOptions o;
          o.binary = binary;
          std::string out;
          {
            const MeshFormat f = ParseFormat(format);
            py::gil_scoped_release release;
            out = WriteMeshToMemory(mesh, f, o);
          }
          return py::bytes(out);
        },
        py::arg("mesh"), py::arg("format"), py::arg("binary") = true,
        "The bytes of the file write_mesh would write in `format`.");
  m.def("mesh_format_from_path",
        [](const std::filesystem::path& path) { return FormatName(MeshFormatFromPath(path.string())); },
        py::arg("path"), "'stl', 'obj', 'ply' or 'off' for a path's extension; InvalidInput for another.");
}

}  // namespace gestalt::python
