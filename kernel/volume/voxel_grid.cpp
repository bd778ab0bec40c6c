// VoxelGrid: bitfield storage, export from an octree, bitwise set operations (voxel_grid.h).
#include "kernel/volume/voxel_grid.h"

#include <bit>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

VoxelGrid::VoxelGrid(const Cube& cube, int resolution) : cube_(cube), n_(resolution) {
  if (!(cube.size > 0.0) || !std::isfinite(cube.size) || !cube.min.allFinite()) {
    throw InvalidInput("VoxelGrid: the cube needs a finite min and a finite size > 0");
  }
  if (resolution < 1) throw InvalidInput("VoxelGrid: resolution must be >= 1, got " + std::to_string(resolution));
  const double count = std::pow(static_cast<double>(resolution), 3);
  if (count > static_cast<double>(kMaxVoxels)) {
    throw GeometryError("VoxelGrid: resolution " + std::to_string(resolution) + " needs " +
                        std::to_string(static_cast<long long>(count)) + " voxels, above kMaxVoxels = " +
                        std::to_string(kMaxVoxels));
  }
  bits_.assign((static_cast<std::size_t>(count) + 63) / 64, 0);
}

double VoxelGrid::VoxelSize() const { return cube_.size / n_; }

double VoxelGrid::LatticeCoordinate(int axis, int index) const {
  // For a power-of-two resolution this is the octree's min + size * index / 2^depth, exactly.
  return cube_.min[axis] + cube_.size * (static_cast<double>(index) / n_);
}

std::size_t VoxelGrid::Index(int i, int j, int k) const {
  return (static_cast<std::size_t>(k) * n_ + static_cast<std::size_t>(j)) * n_ + static_cast<std::size_t>(i);
}

bool VoxelGrid::Get(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= n_ || j >= n_ || k >= n_) return false;
  const std::size_t b = Index(i, j, k);
  return (bits_[b >> 6] >> (b & 63)) & 1u;
}

void VoxelGrid::Set(int i, int j, int k, bool value) {
  if (i < 0 || j < 0 || k < 0 || i >= n_ || j >= n_ || k >= n_) {
    throw InvalidInput("VoxelGrid::Set: voxel (" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                       std::to_string(k) + ") is outside the " + std::to_string(n_) + "^3 grid");
  }
  const std::size_t b = Index(i, j, k);
  const std::uint64_t mask = std::uint64_t{1} << (b & 63);
  bits_[b >> 6] = value ? (bits_[b >> 6] | mask) : (bits_[b >> 6] & ~mask);
}

std::size_t VoxelGrid::Count() const {
  std::size_t c = 0;
  for (std::uint64_t w : bits_) c += static_cast<std::size_t>(std::popcount(w));
  return c;
}

double VoxelGrid::Volume() const {
  const double h = VoxelSize();
  return static_cast<double>(Count()) * h * h * h;
}

VoxelGrid VoxelGrid::FromOctree(const Octree& tree, VoxelSelect select) {
  VoxelGrid grid(tree.Domain(), 1 << tree.MaxDepth());
  const auto nodes = tree.Nodes();
  struct Item {
    std::uint32_t node;
    int depth, x, y, z;
  };
  std::vector<Item> stack{{0, 0, 0, 0, 0}};
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const OctreeNode& n = nodes[it.node];
    if (!n.Leaf()) {
      const int half = 1 << (tree.MaxDepth() - it.depth - 1);
      for (int c = 0; c < 8; ++c) {
        stack.push_back({n.children + static_cast<std::uint32_t>(c), it.depth + 1, it.x + ((c & 1) ? half : 0),
                         it.y + ((c & 2) ? half : 0), it.z + ((c & 4) ? half : 0)});
      }
      continue;
    }
    const bool on = n.state == OctreeState::kFull || (select == VoxelSelect::kFullOrPartial && n.state == OctreeState::kPartial);
    if (!on) continue;
    const int span = 1 << (tree.MaxDepth() - it.depth);
    for (int k = it.z; k < it.z + span; ++k)
      for (int j = it.y; j < it.y + span; ++j)
        for (int i = it.x; i < it.x + span; ++i) grid.Set(i, j, k, true);
  }
  return grid;
}

VoxelGrid BitwiseCombine(const VoxelGrid& a, const VoxelGrid& b, int op) {
  if (!(a.cube_ == b.cube_) || a.n_ != b.n_) {
    throw InvalidInput("VoxelGrid set operation: the grids differ in cube or resolution");
  }
  VoxelGrid out = a;
  for (std::size_t w = 0; w < out.bits_.size(); ++w) {
    out.bits_[w] = op == 0 ? (a.bits_[w] | b.bits_[w]) : op == 1 ? (a.bits_[w] & b.bits_[w]) : (a.bits_[w] & ~b.bits_[w]);
  }
  return out;
}

VoxelGrid operator|(const VoxelGrid& a, const VoxelGrid& b) { return BitwiseCombine(a, b, 0); }
VoxelGrid operator&(const VoxelGrid& a, const VoxelGrid& b) { return BitwiseCombine(a, b, 1); }
VoxelGrid operator-(const VoxelGrid& a, const VoxelGrid& b) { return BitwiseCombine(a, b, 2); }

}  // namespace gestalt
