// Edge and vertex topology of an indexed triangle mesh, shared by measures and validation.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// One use of an undirected edge {lo, hi} by a triangle; `forward` when the triangle runs
// lo -> hi. Edges with equal ends (from degenerate triangles) are left out.
struct EdgeUse {
  std::uint64_t key;  // lo << 32 | hi
  std::uint32_t face;
  bool forward;
};

// All edge uses sorted by key; the uses of edge e are uses[start[e] .. start[e + 1]).
struct EdgeTable {
  std::vector<EdgeUse> uses;
  std::vector<std::uint32_t> start;
  std::size_t EdgeCount() const { return start.empty() ? 0 : start.size() - 1; }
  std::uint32_t Lo(std::size_t e) const { return static_cast<std::uint32_t>(uses[start[e]].key >> 32); }
  std::uint32_t Hi(std::size_t e) const { return static_cast<std::uint32_t>(uses[start[e]].key); }
  std::size_t Uses(std::size_t e) const { return start[e + 1] - start[e]; }
};
EdgeTable BuildEdgeTable(const Mesh& mesh);

// Vertices whose incident triangles form more than one edge-connected fan (a "bow tie").
std::vector<std::uint32_t> NonManifoldVertices(const Mesh& mesh);

// Component id (0..count-1) of every triangle, components connected through shared vertices.
struct Components {
  std::vector<std::uint32_t> ofTriangle;
  std::size_t count = 0;
};
Components TriangleComponents(const Mesh& mesh);

}  // namespace gestalt::internal
