// Meshes of a terrain height grid (kernel/procedural/terrain.h): the surface, and the walls and
// flat bottom that close it into a block.
#pragma once

#include "kernel/core/vec.h"
#include "kernel/mesh/mesh.h"
#include "kernel/procedural/terrain.h"

namespace gestalt::internal {

// The grid's points at origin + (i, j) h with their heights; each lattice cell split by the
// diagonal (i, j)-(i+1, j+1) into two triangles, counter-clockwise seen from +z; faceIds 0.
// Vertex (i, j) has index (j - j0) nx + (i - i0).
Mesh TerrainSurface(const HeightGrid& grid, const Vec2& origin, double h);

// The largest angle (radians) between the normals of two surface triangles sharing an edge,
// over the grid's own neighbours (no edge map: the lattice says who is next to whom).
double TerrainMaxNormalAngle(const Mesh& surface, int nx, int ny);

// Adds walls down to z = base (faceIds 1) and a flat bottom (faceIds 2, a fan from its centre,
// so no triangle has three collinear corners): a closed, outward, 2-manifold block. Throws
// InvalidInput unless base is finite and below every height of the grid.
void CloseTerrainBlock(Mesh& surface, const HeightGrid& grid, double base);

}  // namespace gestalt::internal
