// Planar caps for open meshes: boundary chains closed and triangulated by ear clipping.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// Triangulates the simple polygon `loop` (vertex indices into mesh.positions, roughly planar)
// by ear clipping in the plane of its Newell normal, appending triangles that traverse the loop
// in the given order (so a loop listed opposite to the mesh's boundary edges closes the mesh).
// Throws GeometryError when no ear can be found (a self-intersecting polygon).
void EarClip(Mesh& mesh, const std::vector<std::uint32_t>& loop, std::uint32_t faceId);

// The boundary edges (used once) of the mesh as directed edges (a, b) in triangle order.
std::vector<std::pair<std::uint32_t, std::uint32_t>> BoundaryEdges(const Mesh& mesh);

// Chains the directed boundary edges whose both ends satisfy `keep` into loops / open chains,
// each listed in the opposite direction (ready to cap). Open chains are returned as they are.
std::vector<std::vector<std::uint32_t>> ReversedBoundaryChains(
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges);

}  // namespace gestalt::internal
