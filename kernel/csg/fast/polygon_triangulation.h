// Triangulation of the planar polygons a boolean cuts out of an input triangle (fast engine,
// issue 11). Internal to kernel/csg; the algorithm note is in polygon_triangulation.cpp.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "kernel/core/vec.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// Triangulates the planar region bounded by `loops`. Each loop is a closed cycle of vertex
// indices into `positions` (last connects to first). Loops are directed so the region lies to
// their left seen from the side `normal` points to (outer boundaries counter-clockwise, holes
// clockwise). `epsilon` is the geometric tolerance of the caller (the positions are rounded
// intersection points: loops may be epsilon-invalid — slightly self-crossing, collinear runs,
// coincident positions with distinct indices, zero-area slivers).
//
// Combinatorial guarantee, for any finite positions: every output triangle has three distinct
// indices, all taken from the loops; a loop edge a->b whose reverse b->a is not also a loop
// edge is an edge of exactly one output triangle, traversed a->b; a loop edge whose reverse is
// a loop edge too (a slit, a spike a, b, a, a 2-vertex loop, loops touching along an edge)
// cancels with it: the pair appears in the output together or not at all; every other output
// edge appears together with its reverse; no directed edge occurs twice. So the pieces of all
// faces glue into a closed 2-manifold by indices. Triangle count: V + 2H - 2 per region of V
// loop vertices and H holes (each lobe of a loop touching itself is a region; a hole sharing
// a vertex index with its outer is joined there and counts as no hole).
// This holds for every index pattern that disjoint regions produce (loops touching at
// vertices, sharing indices, slits, nesting), whatever the positions. An index pattern no set
// of regions produces (a directed edge in two loops; a loop whose every chord is an edge of
// another loop) may admit no such triangulation at all; the output then still has the loops'
// boundary chain exactly, but may repeat an edge.
//
// Geometric guarantee, when the loops are simple, pairwise disjoint, holes inside outers and
// features well above `epsilon` apart: every triangle has positive area seen from `normal`
// (exact orientation decisions on the projection, orient2d.h) and the areas sum to the
// region's. Epsilon-invalid input gives inverted triangles only where it is inverted itself.
//
// Throws InvalidInput for an index outside `positions`, a loop with fewer than 2 entries, a
// non-finite position used by a loop, a non-finite `normal`, or a negative or non-finite
// `epsilon`. A zero `normal` projects onto the xy-plane.
std::vector<Triangle> TriangulateLoops(std::span<const Vec3> positions,
                                       std::span<const std::vector<std::uint32_t>> loops,
                                       const Vec3& normal, double epsilon);

}  // namespace gestalt::internal
