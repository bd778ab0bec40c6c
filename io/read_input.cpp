#include "io/read_input.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <filesystem>

#include "io/bpt_reader.h"
#include "io/csg_reader.h"
#include "io/file_error.h"
#include "io/mesh_io.h"
#include "io/scad_input.h"
#include "kernel/core/error.h"

namespace gestalt {
namespace {

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

bool IsCsgPath(const std::string& path) { return LowerExtension(path) == ".csg"; }

Mesh ReadAnyMesh(const std::string& path, const InputOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError("read", path, EISDIR);
  const BooleanEngine engine = options.fast ? BooleanEngine::kFast : BooleanEngine::kExact;
  if (IsCsgPath(path)) return ReadCsgMesh(path, {.tolerance = options.tolerance, .engine = engine, .limits = options.limits});
  if (IsScadPath(path)) {
    return ReadScadSolid(path, {.defines = options.defines}, {.tolerance = options.tolerance, .engine = engine, .limits = options.limits})
        .ToMesh();
  }
  // .bpt Bézier patches: tessellated crack-free to the chordal tolerance (1e-3 by default).
  if (LowerExtension(path) == ".bpt") {
    return ReadBptAsMesh(path, Tolerance::Chordal(options.tolerance > 0.0 ? options.tolerance : 1e-3), options.limits);
  }
  try {
    MeshFormatFromPath(path);
  } catch (const InvalidInput&) {
    throw InvalidInput("unknown input file extension in '" + path + "' (expected a mesh .stl, .obj, .ply, .off, "
                       ".3mf, .gltf, .glb or .drc, an OpenSCAD .csg or .scad, or Bézier patches .bpt)");
  }
  return ReadMesh(path, {.unit = options.unit, .limits = options.limits});
}

}  // namespace gestalt
