// Resource limits for untrusted input (docs/LIMITS.md). Every reader and evaluator of a file
// estimates what it will make before it allocates or works, and refuses past a limit with the
// estimate in the message (file and line): a small file cannot take the machine's memory, its
// stack or hours. The defaults fit a 24 GB machine with room to work on the result; a user with
// a larger legitimate input raises them (`--max-triangles` and friends, Python `limits=`).
#pragma once

#include <cstdint>
#include <string>

namespace gestalt {

struct Limits {
  // Triangles (and vertices) one read may produce: a mesh file, a 3MF build or glTF scene
  // with its placements, an accessor's count, a .bpt tessellation. 50M triangles are ~1.8 GB
  // as a Mesh.
  std::uint64_t triangles = 50'000'000;
  // Triangles of one .csg/.scad primitive or extrusion ($fn sphere ~n^2, cylinder, slices x
  // polygon corners, rotate_extrude fragments x corners, surface() cells), estimated before it
  // is made. Each costs ~500 B in the boolean engines, so 2M fit in 1 GB ($fn 2000 sphere). All
  // of a design's primitives together are held to `triangles`.
  std::uint64_t primitiveTriangles = 2'000'000;
  // Placed copies of meshes one read may make (3MF build items and components, glTF nodes):
  // each costs a transformed copy.
  std::uint64_t placements = 1'000'000;
  // Bytes one part of a file may expand to: a ZIP entry inflated, a data URI decoded, an
  // external buffer read.
  std::uint64_t bytes = std::uint64_t{1} << 30;
  // Nesting of .csg blocks, 3MF components and glTF nodes; walks deeper than this are refused
  // (and the walks are iterative or bounded far below the stack at this depth).
  std::uint32_t depth = 1000;
};

// "12,345,678": counts in limit messages.
std::string Grouped(std::uint64_t n);

// The message tail naming the limit and how to raise it, e.g. " (limit 50,000,000 triangles:
// --max-triangles, Python limits={'triangles': N})".
std::string LimitHint(std::uint64_t limit, const char* unit, const char* option, const char* key);

}  // namespace gestalt
