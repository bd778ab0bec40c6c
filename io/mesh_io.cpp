#include "io/mesh_io.h"

#include "kernel/core/error.h"

namespace gestalt {

MeshFormat MeshFormatFromPath(const std::string& path) {
  throw InvalidInput("MeshFormatFromPath: not written yet: " + path);
}

}  // namespace gestalt
