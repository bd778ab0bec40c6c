// VoxelGrid: the cell raster of lecture 8.2.3 ("Zellraster-Unterteilung"), stored as a bitfield.
//
// n x n x n equal cubic voxels over a Cube, one bit each (1 = occupied), x fastest. Set
// operations are bitwise on the words. A grid is exported from an octree at its maxDepth,
// choosing which cells count as occupied: only the full ones (an inner approximation) or full
// and partial ones (an outer one); BoundaryMesh (voxel_mesh.h) turns it into a closed solid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/volume/octree.h"

namespace gestalt {

// Largest voxel count (bits) a grid may have: 2^27 bits = 16 MiB, a 512^3 grid (octree depth 9).
inline constexpr std::size_t kMaxVoxels = std::size_t{1} << 27;

enum class VoxelSelect { kFull, kFullOrPartial };

class VoxelGrid {
 public:
  // All voxels empty. InvalidInput for resolution < 1 or a bad cube; GeometryError naming
  // kMaxVoxels when resolution^3 exceeds it.
  VoxelGrid(const Cube& cube, int resolution);
  // The octree's cells at its maxDepth (resolution 2^maxDepth) that `select` counts.
  static VoxelGrid FromOctree(const Octree& tree, VoxelSelect select);

  const Cube& Domain() const { return cube_; }
  int Resolution() const { return n_; }
  double VoxelSize() const;
  // Coordinate of lattice plane `index` (0..n) on `axis`, as the octree computes it.
  double LatticeCoordinate(int axis, int index) const;

  // False outside [0, n) on any axis.
  bool Get(int i, int j, int k) const;
  void Set(int i, int j, int k, bool value);  // InvalidInput outside the grid
  std::size_t Count() const;                  // occupied voxels
  double Volume() const;                      // Count() voxel volumes
  const std::vector<std::uint64_t>& Words() const { return bits_; }

 private:
  std::size_t Index(int i, int j, int k) const;
  friend VoxelGrid BitwiseCombine(const VoxelGrid&, const VoxelGrid&, int);
  Cube cube_;
  int n_ = 1;
  std::vector<std::uint64_t> bits_;
};

// Bitwise set operations; both grids must have the same cube and resolution (InvalidInput).
VoxelGrid operator|(const VoxelGrid& a, const VoxelGrid& b);
VoxelGrid operator&(const VoxelGrid& a, const VoxelGrid& b);
VoxelGrid operator-(const VoxelGrid& a, const VoxelGrid& b);

}  // namespace gestalt
