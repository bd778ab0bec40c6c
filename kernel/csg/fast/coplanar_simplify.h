// Fewer triangles on planar regions, for the fast boolean engine's output: removing the
// vertices a boolean leaves inside a plane region or on a straight edge between two regions,
// without moving any vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

struct CoplanarSimplifyReport {
  std::size_t interiorRemoved = 0;  // vertices inside one region (one plane id, one face id)
  std::size_t boundaryRemoved = 0;  // vertices on a straight boundary between two regions
  // The surface moved by at most this: the largest distance of a removed vertex from the
  // plane of the triangles that replaced its fan (interior; rounding of intersection points)
  // or from the line of its two boundary edges' far ends (boundary: at most epsilon).
  double maxDistance = 0.0;
  // The triangles a collapse re-attached (indices into the simplified mesh, sorted): the only
  // ones that can intersect another triangle where the input did not (kernel/mesh/validate.h's
  // FindSelfIntersections with these candidates checks that).
  std::vector<std::uint32_t> changed;
};

// `planeIds[t]`: triangles with equal ids are coplanar by construction (up to rounding of
// intersection points); `mesh.faceIds`, when present, must also agree for two triangles to be
// one region. Removes, by half-edge collapses onto a neighbour:
//  - every vertex whose triangles all belong to one region (a closed fan of one plane id and
//    one face id), and
//  - every vertex whose fan has exactly two regions, meeting along two edges (v, a) and (v, b)
//    with v within `epsilon` of the segment ab (v collapses onto a or b along the boundary),
// wherever a collapse keeps the link condition (the two ends share exactly the two opposite
// vertices, so the mesh stays a 2-manifold) and flips no triangle: each changed triangle keeps
// its orientation in its own plane, decided exactly (Orient2dSign on the projection along its
// normal's largest axis). No vertex moves. Triangles, planeIds and faceIds are compacted
// together; vertices no triangle uses are dropped (normals follow). Vertices are visited in
// order of increasing degree, each collapse re-queues its neighbours: O(n log n) for bounded
// degrees. Throws InvalidInput when planeIds does not have one id per triangle.
// Vertices marked in `keep` (per vertex, or empty) are never removed.
CoplanarSimplifyReport SimplifyCoplanar(Mesh& mesh, std::vector<std::uint32_t>& planeIds, double epsilon,
                                        const std::vector<char>& keep = {});

}  // namespace gestalt::internal
