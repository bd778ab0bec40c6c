// Dispatch by format, and the checks every reader and writer shares.
#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>

#include "io/internal/byte_stream.h"
#include "io/internal/mesh_formats.h"
#include "kernel/core/error.h"

namespace gestalt {
namespace {

Mesh Read(internal::ByteStream& in, MeshFormat format) {
  if (in.Size() == 0) in.FailAt(0, "empty file");
  switch (format) {
    case MeshFormat::kStl: return internal::ReadStl(in);
    case MeshFormat::kObj: return internal::ReadObj(in);
    case MeshFormat::kPly: return internal::ReadPly(in);
    case MeshFormat::kOff: return internal::ReadOff(in);
  }
  throw InvalidInput("ReadMesh: unknown MeshFormat value " + std::to_string(static_cast<int>(format)));
}

// Everything that can make a write fail except the I/O itself, checked before a file is touched.
void CheckWritable(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options) {
  mesh.CheckIndices("WriteMesh");
  if (format == MeshFormat::kStl) internal::CheckStlWritable(mesh, options.binary);
}

void Write(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options, internal::ByteSink& out) {
  switch (format) {
    case MeshFormat::kStl: internal::WriteStl(mesh, options.binary, out); break;
    case MeshFormat::kObj: internal::WriteObj(mesh, out); break;
    case MeshFormat::kPly: internal::WritePly(mesh, options.binary, out); break;
    case MeshFormat::kOff: internal::WriteOff(mesh, out); break;
  }
  out.Finish();
}

}  // namespace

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
  throw InvalidInput("unknown mesh file extension in '" + path + "' (expected .stl, .obj, .ply or .off)");
}

Mesh ReadMesh(const std::string& path) {
  const MeshFormat format = MeshFormatFromPath(path);
  internal::ByteStream in(path);
  return Read(in, format);
}

Mesh ReadMeshFromMemory(std::string_view bytes, MeshFormat format, const std::string& name) {
  internal::ByteStream in(bytes, name);
  return Read(in, format);
}

void WriteMesh(const Mesh& mesh, const std::string& path, const MeshWriteOptions& options) {
  const MeshFormat format = MeshFormatFromPath(path);
  CheckWritable(mesh, format, options);
  internal::ByteSink out(path);
  Write(mesh, format, options, out);
}

std::string WriteMeshToMemory(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options) {
  CheckWritable(mesh, format, options);
  std::string bytes;
  internal::ByteSink out(&bytes);
  Write(mesh, format, options, out);
  return bytes;
}

}  // namespace gestalt
