// Puts a mesh in a canonical order that depends on its geometry only: vertices sorted by
// position, each triangle rotated to start at its smallest index, triangles sorted. Both
// engines visit intersections in an order that depends on their inputs' order (CGAL's
// corefinement on memory addresses), so without this the same boolean gives the same triangles
// in a different order from call to call. Coincident vertices (where the solid touches itself,
// one per fan) are ordered by the sorted positions of their neighbours, which differ between
// the copies. Internal to kernel/csg.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// Reorders m (faceIds follow their triangles; `moved`, when given, its vertices). Returns, for
// each new triangle, its old index (so other per-triangle data can follow).
std::vector<std::uint32_t> CanonicalizeOrder(Mesh& m, std::vector<char>* moved);

}  // namespace gestalt::internal
