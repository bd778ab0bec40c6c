// Dispatch by format, and the checks every reader and writer shares.
#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "io/internal/byte_stream.h"
#include "io/internal/mesh_formats.h"
#include "io/internal/number_text.h"
#include "kernel/core/error.h"
#include "kernel/mesh/crease_normals.h"
#include "kernel/mesh/weld.h"

namespace gestalt {
namespace {

// glTF and Draco hold one normal per vertex, so a writer (ours too: SplitAtCreases) copies a
// vertex for each side of a crease or seam; welding the copies (exactly equal positions) gives
// the closed mesh back. A welded vertex keeps its first copy's normal.
Mesh WeldCopies(const Mesh& mesh) { return Weld(mesh, 0.0, /*dropCollapsed=*/false).mesh; }

// `baseDir`: the directory of the file read (glTF external buffers); empty for memory.
Mesh Read(internal::ByteStream& in, MeshFormat format, const std::string& baseDir, const MeshReadOptions& options) {
  if (in.Size() == 0) in.FailAt(0, "empty file");
  switch (format) {
    case MeshFormat::kStl: return internal::ReadStl(in);
    case MeshFormat::kObj: return internal::ReadObj(in);
    case MeshFormat::kPly: return internal::ReadPly(in);
    case MeshFormat::kOff: return internal::ReadOff(in);
    case MeshFormat::k3mf: return internal::Read3mf(in, options.unit, options.limits);
    case MeshFormat::kGltf: return WeldCopies(internal::ReadGltf(in, false, baseDir, options.unit, options.limits));
    case MeshFormat::kGlb: return WeldCopies(internal::ReadGltf(in, true, baseDir, options.unit, options.limits));
    case MeshFormat::kDraco: return WeldCopies(internal::ReadDraco(in));
  }
  throw InvalidInput("ReadMesh: unknown MeshFormat value " + std::to_string(static_cast<int>(format)));
}

// Everything that can make a write fail except the I/O itself, checked before a file is touched.
void CheckWritable(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options) {
  mesh.CheckIndices("WriteMesh");
  if (format == MeshFormat::kStl) internal::CheckStlWritable(mesh, options.binary);
  if (format == MeshFormat::kGltf || format == MeshFormat::kGlb) internal::CheckFloat32Range(mesh, "glTF");
  if (format == MeshFormat::kDraco) {
    internal::CheckDracoOptions(options.dracoPositionBits, options.dracoNormalBits);
    internal::CheckFloat32Range(mesh, "Draco");
  }
}

bool StoresFloat32(MeshFormat format, const MeshWriteOptions& options) {
  return (format == MeshFormat::kStl && options.binary) || format == MeshFormat::kGltf || format == MeshFormat::kGlb ||
         format == MeshFormat::kDraco;
}

// The mesh the file will hold: a valid solid snapped to the format's values (SnapToGrid), or
// `mesh` itself. `box`: Draco's quantization box, from the mesh as given.
const Mesh& Prepare(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options, const internal::DracoBox& box,
                    SnapResult& snapped, MeshWriteReport& report) {
  if (!StoresFloat32(format, options) || mesh.Empty()) return mesh;
  const SnapGrid grid = format == MeshFormat::kDraco && options.dracoPositionBits > 0
                            ? SnapGrid::Quantized(box.origin, box.range, options.dracoPositionBits)
                            : SnapGrid::Float32();
  // Every float32 format is welded on read (STL is a soup; glTF and Draco copy vertices at creases).
  snapped = SnapToGrid(mesh, grid, {.weldsEqualPositions = true});
  report.snapped = snapped.report.inputWasSolid;
  report.snap = snapped.report;
  if (report.snapped && snapped.mesh.Empty() && format == MeshFormat::kDraco) {
    char spacing[32];
    std::snprintf(spacing, sizeof spacing, "%.3g", snapped.report.spacing);
    throw GeometryError(std::string("WriteMesh: every part of the solid is thinner than the Draco grid's spacing (") +
                        spacing + "): nothing is left, and Draco cannot hold an empty mesh");
  }
  return report.snapped ? snapped.mesh : mesh;
}

void Write(const Mesh& input, MeshFormat format, const MeshWriteOptions& options, const internal::DracoBox& box,
           internal::ByteSink& out) {
  // glTF and Draco carry one normal per vertex for viewers to shade with: vertices are split
  // where the surface has a crease (kernel/mesh/crease_normals.h), so a cap does not shade
  // like a dome with its rim's wall normals.
  const bool shaded = format == MeshFormat::kGltf || format == MeshFormat::kGlb || format == MeshFormat::kDraco;
  const Mesh split = shaded && !input.normals.empty() ? SplitAtCreases(input) : Mesh();
  const Mesh& mesh = shaded && !input.normals.empty() ? split : input;
  switch (format) {
    case MeshFormat::kStl: internal::WriteStl(mesh, options.binary, out); break;
    case MeshFormat::kObj: internal::WriteObj(mesh, out); break;
    case MeshFormat::kPly: internal::WritePly(mesh, options.binary, out); break;
    case MeshFormat::kOff: internal::WriteOff(mesh, out); break;
    case MeshFormat::k3mf: internal::Write3mf(mesh, options.unit, out); break;
    case MeshFormat::kGltf: internal::WriteGltf(mesh, false, options.unit, out); break;
    case MeshFormat::kGlb: internal::WriteGltf(mesh, true, options.unit, out); break;
    case MeshFormat::kDraco: internal::WriteDraco(mesh, options.dracoPositionBits, options.dracoNormalBits, box, out); break;
  }
  out.Finish();
}

}  // namespace

namespace internal {

void CheckPlacedPositions(const Mesh& mesh, const std::string& file) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!mesh.positions[i].allFinite()) {
      throw ParseError(FileLocation{.file = file}, "the file's transforms place vertex " + std::to_string(i) +
                                                       " at a non-finite position (overflow)");
    }
  }
}

void CheckFloat32Range(const Mesh& mesh, const std::string& format) {
  auto check = [&](const std::vector<Vec3>& points, const char* what) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        if (std::isfinite(static_cast<float>(points[i][c]))) continue;
        char number[kMaxDoubleChars];
        throw InvalidInput("WriteMesh: " + std::string(what) + " " + std::to_string(i) + " has coordinate " +
                           std::string(number, WriteDouble(number, points[i][c])) + ", beyond the float32 range of " + format);
      }
    }
  };
  check(mesh.positions, "vertex");
  check(mesh.normals, "normal");
}

}  // namespace internal

MeshFormat MeshFormatFromPath(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  std::string ext;
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == "stl") return MeshFormat::kStl;
  if (ext == "obj") return MeshFormat::kObj;
  if (ext == "ply") return MeshFormat::kPly;
  if (ext == "off") return MeshFormat::kOff;
  if (ext == "3mf") return MeshFormat::k3mf;
  if (ext == "gltf") return MeshFormat::kGltf;
  if (ext == "glb") return MeshFormat::kGlb;
  if (ext == "drc") return MeshFormat::kDraco;
  throw InvalidInput("unknown mesh file extension in '" + path +
                     "' (expected .stl, .obj, .ply, .off, .3mf, .gltf, .glb or .drc)");
}

Mesh ReadMesh(const std::string& path, const MeshReadOptions& options) {
  const MeshFormat format = MeshFormatFromPath(path);
  internal::ByteStream in(path);
  const std::size_t slash = path.find_last_of('/');
  return Read(in, format, slash == std::string::npos ? std::string("./") : path.substr(0, slash + 1), options);
}

Mesh ReadMeshFromMemory(std::string_view bytes, MeshFormat format, const std::string& name,
                        const MeshReadOptions& options) {
  internal::ByteStream in(bytes, name);
  return Read(in, format, "", options);
}

MeshWriteReport WriteMesh(const Mesh& mesh, const std::string& path, const MeshWriteOptions& options) {
  const MeshFormat format = MeshFormatFromPath(path);
  CheckWritable(mesh, format, options);
  MeshWriteReport report;
  SnapResult snapped;
  const internal::DracoBox box = format == MeshFormat::kDraco ? internal::DracoPositionBox(mesh) : internal::DracoBox{};
  const Mesh& written = Prepare(mesh, format, options, box, snapped, report);
  internal::ByteSink out(path, options.force);
  Write(written, format, options, box, out);
  return report;
}

std::string WriteMeshToMemory(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options,
                              MeshWriteReport* report) {
  CheckWritable(mesh, format, options);
  MeshWriteReport r;
  SnapResult snapped;
  const internal::DracoBox box = format == MeshFormat::kDraco ? internal::DracoPositionBox(mesh) : internal::DracoBox{};
  const Mesh& written = Prepare(mesh, format, options, box, snapped, r);
  std::string bytes;
  internal::ByteSink out(&bytes);
  Write(written, format, options, box, out);
  if (report) *report = r;
  return bytes;
}

}  // namespace gestalt
