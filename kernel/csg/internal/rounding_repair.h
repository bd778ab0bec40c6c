// Repair of a mesh whose vertices were rounded from a valid exact solid: local edge collapses
// and edge flips that remove what rounding broke, with a bound on how far they move the
// surface (kernel/csg/rounding_repair.cpp). Internal to kernel/csg.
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
  // The Hausdorff distance between the repaired mesh and the rounded one is at most
  // rounds * epsilon: each round moves the surface by at most epsilon, in disjoint places.
};

// Repairs `m` in place. `moved[v]`: rounding changed vertex v (the other vertices are exact, so
// two triangles with unmoved corners are as valid as in the exact solid and are not tested).
// Finds the triangles that intersect others or are degenerate (exact tests on the doubles),
// then repeats, around them, until none is left or nothing applies (at most 64 rounds):
// collapse edges no longer than `epsilon` (link condition; the kept end keeps its position),
// or, where none is that short, flip the longest edge of each cap (a triangle whose third
// corner lies within `epsilon` of its longest edge) with the triangle across it. No vertex
// moves. The result is closed and 2-manifold by construction; unused vertices are dropped.
RoundingRepairReport RepairRounding(Mesh& m, const std::vector<char>& moved, double epsilon);

}  // namespace gestalt::internal
