// Cycles of polygon vertices as doubly linked lists in one arena, shared by the hole bridging
// (hole_bridge.cpp) and the ear clipping (ear_clip.cpp) of the polygon triangulation
// (polygon_triangulation.h). Internal to kernel/csg/fast.
#pragma once

#include <cstdint>
#include <unordered_set>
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

// Directed edges seen so far (loop edges, bridges, output triangles' edges), as a -> b keys.
// A triangle is only cut off when the edge it adds is new in both directions: that keeps
// every directed edge of the output unique whatever the geometry says.
class EdgeSet {
 public:
  static std::uint64_t Key(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t{a} << 32) | b;
  }
  void Add(std::uint32_t a, std::uint32_t b) { edges_.insert(Key(a, b)); }
  bool HasEither(std::uint32_t a, std::uint32_t b) const {
    return edges_.count(Key(a, b)) != 0 || edges_.count(Key(b, a)) != 0;
  }
  void Clear() { edges_.clear(); }

 private:
  std::unordered_set<std::uint64_t> edges_;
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
bool JoinHole(CycleArena& nodes, int outer, int hole, bool sharedIndices, EdgeSet* edges);

// Cuts the cycles listed in `starts` into triangles appended to `out` (ear clipping, best ear
// first; ear_clip.cpp). `guardEdges`: check each new edge against it (needed when vertex
// indices repeat), or null. Consumes the cycles.
void ClipEars(CycleArena& nodes, const std::vector<int>& starts, double epsilon,
              EdgeSet* guardEdges, std::vector<Triangle>& out);

}  // namespace gestalt::internal
