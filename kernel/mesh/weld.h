// Welding: merging vertices that share a position.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// Assigns one index per distinct position, in order of first appearance; exact comparison
// (+0.0 and -0.0 are the same position). Used by readers of triangle soups (STL) to weld
// while streaming, so the soup is never held in memory.
class PositionWelder {
 public:
  explicit PositionWelder(std::size_t expectedUnique = 0);
  std::uint32_t Insert(const Vec3& p);
  std::size_t Size() const { return positions_.size(); }
  std::vector<Vec3> TakePositions() { return std::move(positions_); }

 private:
  struct Hash {
    std::size_t operator()(const Vec3& p) const;
  };
  std::unordered_map<Vec3, std::uint32_t, Hash> index_;
  std::vector<Vec3> positions_;
};

struct WeldResult {
  Mesh mesh;
  std::vector<std::uint32_t> remap;   // old vertex index -> new vertex index
  std::size_t mergedVertices = 0;     // how many vertices disappeared
  std::size_t droppedTriangles = 0;   // triangles that collapsed (two equal indices)
};

// Merges vertices whose positions are equal (epsilon = 0) or, for epsilon > 0, lie within
// epsilon of a kept vertex (greedy, in index order, so the result does not depend on hashing).
// Triangles that end with a repeated index are dropped when `dropCollapsed` is set. Normals
// of merged vertices keep the first one's value; face ids follow their triangles.
WeldResult Weld(const Mesh& mesh, double epsilon = 0.0, bool dropCollapsed = true);

}  // namespace gestalt
