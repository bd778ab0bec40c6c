// Repair of a mesh whose vertices were rounded from a valid solid (an exact one to doubles in
// kernel/csg/rounding.cpp, doubles to an output grid in kernel/mesh/snap.cpp): local edge
// collapses and edge flips that remove what rounding broke, with a bound on how far they move
// the surface (kernel/mesh/internal/rounding_repair.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

struct RoundingRepairReport {
  double epsilon = 0.0;        // the longest edge collapsed, the highest cap flipped
  int rounds = 0;              // rounds that changed the mesh (collapses or flips)
  std::size_t collapses = 0;   // edges collapsed
  std::size_t flips = 0;       // cap bases flipped
  std::vector<std::uint32_t> bad;  // triangles still degenerate or intersecting: empty = repaired
  // Per vertex of the input, its index in the repaired mesh (UINT32_MAX: collapsed away);
  // empty when no vertex was dropped (indices unchanged).
  std::vector<std::uint32_t> newIndex;
  // The Hausdorff distance between the repaired mesh and the rounded one is at most
  // rounds * epsilon: each round moves the surface by at most epsilon, in disjoint places.
};

// The triangles among `candidates` (sorted, distinct) that intersect any triangle of `m` or
// have exactly collinear corners, and the triangles they intersect; sorted, distinct (exact).
std::vector<std::uint32_t> BadTriangles(const Mesh& m, const std::vector<std::uint32_t>& candidates);

// The triangles with a corner marked in `moved` (per vertex), sorted.
std::vector<std::uint32_t> TrianglesWithMovedCorner(const Mesh& m, const std::vector<char>& moved);

// Repairs `m` in place, starting from `bad` = BadTriangles(m, candidates) for candidates that
// include every triangle that can be bad (after rounding: those with a moved corner; two
// triangles whose corners kept their positions are as valid as in the solid rounded).
// Repeats, around the bad triangles, until none is left or nothing applies (at most 64 rounds):
// collapse edges no longer than `epsilon` (link condition; the kept end keeps its position),
// or, where none is that short, flip the longest edge of each cap (a triangle whose third
// corner lies within `epsilon` of its longest edge) with the triangle across it. No vertex
// moves. The result is closed and 2-manifold by construction; unused vertices are dropped
// (normals follow their vertices, face ids their triangles).
// `maxStalledRounds`: stop early when that many rounds in a row have not lowered the smallest
// number of bad triangles seen (the caller has a better way out than waiting for the limit).
RoundingRepairReport RepairRounding(Mesh& m, std::vector<std::uint32_t> bad, double epsilon, int maxStalledRounds = 64);

}  // namespace gestalt::internal
