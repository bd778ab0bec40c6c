// Welding: merging vertices that share a position.
#pragma once

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// Assigns one index per distinct position, in order of first appearance; exact comparison
// (+0.0 and -0.0 are the same position; the first one seen is kept). Used by readers of
// triangle soups (STL) to weld while streaming, so the soup is never held in memory.
// An open-addressing table of 32-bit indices into the position array (load <= 1/2): 8 bytes
// per distinct vertex on top of the positions; a node-based std::unordered_map measured 52 MB
// against 16 MB for 500k vertices, and slower (bench/mesh_io_bench.cpp).
class PositionWelder {
 public:
  // Sizes the table for `expectedUnique` distinct positions (it grows beyond that).
  explicit PositionWelder(std::size_t expectedUnique = 0) {
    positions_.reserve(expectedUnique);
    std::size_t capacity = 16;
    while (capacity < 2 * expectedUnique) capacity *= 2;
    slots_.assign(capacity, kEmpty);
  }

  // The index of `p`, a new one if no equal position was inserted before. At most 2^32-2 distinct positions.
  std::uint32_t Insert(const Vec3& p) { return Insert(p, Hash(p)); }
  // Insert(p) with `hash` == Hash(p) computed before (e.g. for Prefetch).
  std::uint32_t Insert(const Vec3& p, std::uint64_t hash) {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = hash & mask;
    for (;;) {
      const std::uint32_t k = slots_[i];
      if (k == kEmpty) break;
      const Vec3& q = positions_[k];
      if (q.x() == p.x() && q.y() == p.y() && q.z() == p.z()) return k;
      i = (i + 1) & mask;
    }
    const auto k = static_cast<std::uint32_t>(positions_.size());
    positions_.push_back(p);
    slots_[i] = k;
    if (2 * positions_.size() > slots_.size()) Rehash(2 * slots_.size());
    return k;
  }
  // Starts loading the table slot of a position with this hash into the cache. A reader that
  // hashes a batch of positions and prefetches them all before inserting overlaps the cache
  // misses, which are the cost of welding (the table is larger than the cache).
  void Prefetch(std::uint64_t hash) const { __builtin_prefetch(slots_.data() + (hash & (slots_.size() - 1))); }
  // The hash of a position (equal for +0.0 and -0.0).
  static std::uint64_t Hash(const Vec3& p) { return Mix(Bits(p.x()) ^ Mix(Bits(p.y()) ^ Mix(Bits(p.z())))); }
  // How many distinct positions were inserted.
  std::size_t Size() const { return positions_.size(); }
  // The distinct positions, in order of first appearance (the welder is empty afterwards).
  std::vector<Vec3> TakePositions() {
    std::vector<std::uint32_t>().swap(slots_);
    slots_.assign(16, kEmpty);
    return std::move(positions_);
  }

 private:
  static constexpr std::uint32_t kEmpty = UINT32_MAX;

  static std::uint64_t Mix(std::uint64_t h) {  // splitmix64 finalizer
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    return h ^ (h >> 31);
  }
  static std::uint64_t Bits(double d) {
    d += 0.0;  // -0.0 + 0.0 is +0.0: both zeros hash alike
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
  }
  void Rehash(std::size_t capacity) {
    std::vector<std::uint32_t>(capacity, kEmpty).swap(slots_);
    const std::size_t mask = capacity - 1;
    for (std::uint32_t k = 0; k < positions_.size(); ++k) {
      std::size_t i = Hash(positions_[k]) & mask;
      while (slots_[i] != kEmpty) i = (i + 1) & mask;
      slots_[i] = k;
    }
  }

  std::vector<Vec3> positions_;
  std::vector<std::uint32_t> slots_;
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
