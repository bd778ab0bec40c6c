#include "io/read_input.h"

#include <algorithm>
#include <cctype>

#include "io/csg_reader.h"
#include "io/mesh_io.h"

namespace gestalt {

bool IsCsgPath(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".csg";
}

Mesh ReadAnyMesh(const std::string& path, const InputOptions& options) {
  if (IsCsgPath(path)) return ReadCsgMesh(path, {.tolerance = options.tolerance});
  return ReadMesh(path);
}

}  // namespace gestalt
