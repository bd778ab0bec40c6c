// Cycles of polygon vertices as doubly linked lists in one arena, shared by the hole bridging
// (hole_bridge.cpp) and the ear clipping (ear_clip.cpp) of the polygon triangulation
// (polygon_triangulation.h). Internal to kernel/csg/fast.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/core/vec.h"
#include "kernel/csg/fast/orient2d.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// One occurrence of a vertex in a cycle: its projected position, its index into the caller's
// positions, and its neighbours in the cycle (arena positions). A vertex index can occur in
// several nodes (a bridge's two ends, loops touching at a vertex).
struct CycleNode {
  Vec2 p;
  std::uint32_t index = 0;
  int prev = -1;
  int next = -1;
};

using CycleArena = std::vector<CycleNode>;

// Directed edges seen so far (loop edges, bridges, output triangles' edges), as a -> b keys in
// an open-addressing hash table. A triangle is only cut off when the edge it adds is new in
// both directions: that keeps every directed edge of the output unique whatever the geometry.
class EdgeSet {
 public:
  // Empties the set, sized for about `expected` edges (it grows as needed).
  void Reset(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.assign(capacity, kEmpty);
    used_ = 0;
  }
  void Add(std::uint32_t a, std::uint32_t b) {
    if (2 * (used_ + 1) > slots_.size()) Grow();
    if (Insert(Key(a, b))) ++used_;
  }
  bool HasEither(std::uint32_t a, std::uint32_t b) const {
    return Find(Key(a, b)) || Find(Key(b, a));
  }

 private:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // a -> a is never an edge
  static std::uint64_t Key(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{a} << 32) | b;
  }
  std::size_t Slot(std::uint64_t key) const {  // MurmurHash3's 64-bit finalizer
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdull;
    key ^= key >> 33;
    key *= 0xc4ceb9fe1a85ec53ull;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & (slots_.size() - 1);
  }
  bool Find(std::uint64_t key) const {
    if (slots_.empty()) return false;
    for (std::size_t i = Slot(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == key) return true;
      if (slots_[i] == kEmpty) return false;
    }
  }
  bool Insert(std::uint64_t key) {  // false when present already
    for (std::size_t i = Slot(key);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i] == key) return false;
      if (slots_[i] == kEmpty) {
        slots_[i] = key;
        return true;
      }
    }
  }
  void Grow() {
    std::vector<std::uint64_t> old(std::max<std::size_t>(16, 2 * slots_.size()), kEmpty);
    old.swap(slots_);
    for (const std::uint64_t key : old) {
      if (key != kEmpty) Insert(key);
    }
  }

  std::vector<std::uint64_t> slots_;
  std::size_t used_ = 0;
};

// Exact orientation of three nodes' positions.
inline int Orient(const CycleArena& nodes, int a, int b, int c) {
  return Orient2dSign(nodes[a].p, nodes[b].p, nodes[c].p);
}

// Whether the direction from node `a` towards point `q` enters the region's side at `a` (the
// region lies left of prev -> a -> next): inside the wedge between the two edges, measured
// counter-clockwise from a -> next to a -> prev. Boundary directions count as inside.
inline bool LocallyInside(const CycleArena& nodes, int a, const Vec2& q) {
  const Vec2& pa = nodes[a].p;
  const Vec2& prev = nodes[nodes[a].prev].p;
  const Vec2& next = nodes[nodes[a].next].p;
  const int leftOfIn = Orient2dSign(prev, pa, q);   // q left of prev -> a
  const int leftOfOut = Orient2dSign(pa, next, q);  // q left of a -> next
  if (Orient2dSign(prev, pa, next) > 0) return leftOfIn >= 0 && leftOfOut >= 0;  // convex
  return leftOfIn >= 0 || leftOfOut >= 0;                                        // reflex
}

// Joins hole cycle `hole` into the cycle containing `outer` (whose region lies left of it).
// When the hole shares a vertex index with that cycle they are joined at that vertex, adding
// no edge; otherwise by a bridge (two new nodes, the edges m -> p and p -> m) from the hole's
// vertex of largest x to a vertex it sees (Eberly, "Triangulation by Ear Clipping", 2.2).
// `sharedIndices`: look for a shared vertex index first. New edges go into `edges` (if not
// null). False when no bridge with new edges exists (the hole is then left alone).
// hole_bridge.cpp.
// `pending`: the holes still to be joined after this one (a fallback bridge avoids them).
bool JoinHole(CycleArena& nodes, int outer, int hole, std::span<const int> pending,
              bool sharedIndices, EdgeSet* edges);

}  // namespace gestalt::internal
