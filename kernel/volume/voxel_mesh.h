// Meshing a voxel region: the boundary faces of its occupied voxels, a closed 2-manifold by
// construction (lecture 8.2.3, Bemerkung 8.3.4: the walls of the boundary cells, the "Lego"
// picture; kernel/volume/README.md, "Meshing").
#pragma once

#include "kernel/mesh/mesh.h"
#include "kernel/volume/voxel_grid.h"

namespace gestalt {

// The boundary of the occupied voxels: one square (2 triangles) per face between an occupied
// and an empty voxel (outside the grid counts as empty), outward. Where occupied voxels meet
// only along an edge or in a corner, the contact is duplicated (one vertex copy per sheet,
// and a midpoint per sheet on a shared edge, those faces then fanned from their centre), so
// the result is closed, outward, 2-manifold by its indices and free of self-intersections;
// its volume is exactly grid.Volume() up to rounding. An empty grid gives an empty mesh.
Mesh BoundaryMesh(const VoxelGrid& grid);

// The boundary of the octree's full cells (an inner approximation of the solid):
// BoundaryMesh(VoxelGrid::FromOctree(tree, VoxelSelect::kFull)).
Mesh FullRegionMesh(const Octree& tree);

}  // namespace gestalt
