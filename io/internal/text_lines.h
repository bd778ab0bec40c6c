// The vertex and face lines the OBJ and OFF writers share (namespace gestalt::internal): one line
// per vertex ("<prefix>x y z") and per triangle ("<prefix> a b c", indices from `base`).
#pragma once

#include <cstdint>
#include <string_view>

#include "io/internal/byte_stream.h"
#include "io/internal/number_text.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

inline void WriteVertexLines(const Mesh& mesh, std::string_view prefix, ByteSink& out) {
  for (const Vec3& p : mesh.positions) {
    char* to = out.Reserve(prefix.size() + 3 * kMaxDoubleChars + 4);
    for (char c : prefix) *to++ = c;
    to = WriteTriple(to, p);
    *to++ = '\n';
    out.Commit(to);
  }
}

inline void WriteTriangleLines(const Mesh& mesh, std::string_view prefix, std::uint64_t base, ByteSink& out) {
  for (const Triangle& t : mesh.triangles) {
    char* to = out.Reserve(prefix.size() + 3 * kMaxIntegerChars + 4);
    for (char c : prefix) *to++ = c;
    for (std::uint32_t v : t) {
      *to++ = ' ';
      to = WriteInteger(to, std::uint64_t{v} + base);
    }
    *to++ = '\n';
    out.Commit(to);
  }
}

}  // namespace gestalt::internal
