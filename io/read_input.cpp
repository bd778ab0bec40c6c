#include "io/read_input.h"

#include <algorithm>
#include <cctype>

#include "io/bpt_reader.h"
#include "io/csg_reader.h"
#include "io/mesh_io.h"
#include "io/scad_input.h"

namespace gestalt {

bool IsCsgPath(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".csg";
}

Mesh ReadAnyMesh(const std::string& path, const InputOptions& options) {
  if (IsCsgPath(path)) return ReadCsgMesh(path, {.tolerance = options.tolerance});
  if (IsScadPath(path)) return ReadScadSolid(path, {.defines = options.defines}, {.tolerance = options.tolerance}).ToMesh();
  // .bpt Bézier patches: tessellated crack-free to the chordal tolerance (1e-3 by default).
  if (path.size() >= 4) {
    std::string ext = path.substr(path.size() - 4);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".bpt") return ReadBptAsMesh(path, Tolerance::Chordal(options.tolerance > 0.0 ? options.tolerance : 1e-3));
  }
  return ReadMesh(path);
}

}  // namespace gestalt
