// Octree: volume enumeration by a hierarchy of cells (lecture 8.2.3, "Octrees").
//
// The domain is a cube split recursively into 8 children down to a maximum depth. Every node
// is full (entirely inside the solid), empty (entirely outside) or partial (the surface meets
// the closed cell). Built from a closed solid, the decision is exact: a cell is partial when a
// triangle meets the closed box (exact box-triangle predicate), otherwise the whole cell lies
// on one side of the surface and its centre decides (exact point-in-solid test). So
//   full volume <= exact volume of (solid ∩ cube) <= full + partial volume,
// and partial cells are subdivided until maxDepth. Set operations walk both trees at once and
// collapse 8 equal leaf children; they keep the bounds (a partial leaf of a result stands for
// "unknown" and is counted on the outer side).
//
// Nodes are stored in one contiguous array: node 0 is the root, the 8 children of a node are
// contiguous (child c has x = c & 1, y = c >> 1 & 1, z = c >> 2 & 1). Values: immutable, cheap
// to move. Cell corners are computed from their integer lattice index at maxDepth, so
// neighbouring cells share exactly the same face coordinates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/core/bbox.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

class Solid;

// Largest maxDepth accepted (lattice indices stay exact in 32 bits) and largest node count a
// build or a set operation may create; asking for more throws GeometryError naming the limit.
inline constexpr int kMaxOctreeDepth = 16;
inline constexpr std::size_t kMaxOctreeNodes = std::size_t{1} << 25;

// An axis-aligned cube: [min, min + size] on each axis.
struct Cube {
  Vec3 min = Vec3::Zero();
  double size = 1.0;
  bool operator==(const Cube&) const = default;
  // The smallest cube centred on the box's centre that contains it, grown by `margin` times
  // its size on every side (so the surface does not run along the root's faces).
  static Cube Around(const BBox& box, double margin = 0.05);
};

enum class OctreeState : std::uint8_t { kEmpty, kFull, kPartial };
const char* ToString(OctreeState state);

struct OctreeNode {
  OctreeState state = OctreeState::kEmpty;
  std::uint32_t children = 0;  // index of the first of 8 children; 0 for a leaf
  bool Leaf() const { return children == 0; }
};

// Bounds of the enclosed volume: inner (full cells) <= exact <= outer (full + partial cells).
struct VolumeBounds {
  double inner = 0.0;
  double outer = 0.0;
};

class Octree {
 public:
  // The empty octree over `cube` (InvalidInput for a non-positive or non-finite size, or a
  // maxDepth outside [0, kMaxOctreeDepth]).
  Octree(const Cube& cube, int maxDepth);

  // The octree of solid ∩ cube, classified exactly against the solid's (rounded) triangles.
  // GeometryError naming the limit when it would need more than maxNodes nodes (at most
  // kMaxOctreeNodes; a smaller limit bounds the memory further).
  static Octree FromSolid(const Solid& solid, const Cube& cube, int maxDepth, std::size_t maxNodes = kMaxOctreeNodes);
  // The same for a mesh that must be a valid closed solid (checked: GeometryError naming the
  // first defect, e.g. "open mesh: 3 open edges").
  static Octree FromMesh(const Mesh& mesh, const Cube& cube, int maxDepth, std::size_t maxNodes = kMaxOctreeNodes);

  const Cube& Domain() const { return cube_; }
  int MaxDepth() const { return maxDepth_; }
  std::span<const OctreeNode> Nodes() const { return nodes_; }
  std::size_t NodeCount() const { return nodes_.size(); }
  // Leaves in the given state.
  std::size_t LeafCount(OctreeState state) const;
  VolumeBounds Volume() const;
  // The state of the leaf containing p (kEmpty outside the cube; on a face between cells the
  // cell with the larger index wins).
  OctreeState StateAt(const Vec3& p) const;

  // Coordinate of lattice plane `index` (0..2^maxDepth) on `axis`: min + size * index / 2^maxDepth.
  double LatticeCoordinate(int axis, std::uint32_t index) const;

  // For the set operations (octree.cpp): a tree from its parts, already checked.
  static Octree FromNodes(const Cube& cube, int maxDepth, std::vector<OctreeNode> nodes);

 private:
  Cube cube_;
  int maxDepth_ = 0;
  std::vector<OctreeNode> nodes_;
};

// Set operations by walking both trees (lecture 8.2.3). Both octrees must have the same cube
// (InvalidInput otherwise); the result has the larger maxDepth. Equal leaf children collapse.
Octree Union(const Octree& a, const Octree& b);
Octree Intersection(const Octree& a, const Octree& b);
Octree Difference(const Octree& a, const Octree& b);

}  // namespace gestalt
