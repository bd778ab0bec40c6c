// Octree construction by exact classification, and its queries (octree.h; lecture 8.2.3).
//
// Build: a node's candidate triangles are those of its parent that meet the parent's box, so
// every triangle is tested only against the cells along its way down. A child no triangle
// meets lies entirely on one side of the surface; face-adjacent such siblings lie on the same
// side (their union is connected and misses the surface), so one point-in-solid query decides
// each face-connected group of them.
#include "kernel/volume/octree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/csg/solid.h"
#include "kernel/volume/internal/solid_classifier.h"

namespace gestalt {
namespace {

using Lattice = std::array<std::uint32_t, 3>;

// Index of child c's lattice corner: parent's corner + (bit of c per axis) * half the span.
Lattice ChildCorner(const Lattice& corner, std::uint32_t half, int c) {
  return {corner[0] + ((c & 1) ? half : 0), corner[1] + ((c & 2) ? half : 0), corner[2] + ((c & 4) ? half : 0)};
}


class Builder {
 public:
  Builder(const Octree& tree, const internal::SolidClassifier& classifier, std::vector<OctreeNode>& nodes,
          std::size_t maxNodes)
      : tree_(tree), classifier_(classifier), nodes_(nodes), maxNodes_(maxNodes) {}

  void BuildRoot() {
    std::vector<std::uint32_t> all(classifier_.TriangleCount());
    std::iota(all.begin(), all.end(), 0u);
    std::vector<std::uint32_t> crossing;
    classifier_.Overlapping(Box({0, 0, 0}, Span(0)), all, crossing);
    nodes_.push_back({});
    if (crossing.empty()) {
      nodes_[0].state = classifier_.Inside(Box({0, 0, 0}, Span(0)).Center()) ? OctreeState::kFull : OctreeState::kEmpty;
    } else {
      Subdivide(0, {0, 0, 0}, 0, crossing);
    }
  }

 private:
  std::uint32_t Span(int depth) const { return std::uint32_t{1} << (tree_.MaxDepth() - depth); }

  BBox Box(const Lattice& corner, std::uint32_t span) const {
    BBox b;
    for (int a = 0; a < 3; ++a) {
      b.min[a] = tree_.LatticeCoordinate(a, corner[a]);
      b.max[a] = tree_.LatticeCoordinate(a, corner[a] + span);
    }
    return b;
  }

  // Node `index` is met by `crossing`: partial, and split unless at maxDepth.
  void Subdivide(std::size_t index, const Lattice& corner, int depth, const std::vector<std::uint32_t>& crossing) {
    Checkpoint();  // kernel/core/progress.h
    nodes_[index].state = OctreeState::kPartial;
    if (depth == tree_.MaxDepth()) return;
    const std::uint32_t first = static_cast<std::uint32_t>(nodes_.size());
    if (nodes_.size() + 8 > maxNodes_) {
      throw GeometryError("Octree::FromSolid: the octree would exceed maxNodes = " + std::to_string(maxNodes_) +
                          " nodes (kMaxOctreeNodes = " + std::to_string(kMaxOctreeNodes) + "); use a smaller maxDepth");
    }
    nodes_[index].children = first;
    nodes_.resize(nodes_.size() + 8);
    const std::uint32_t half = Span(depth + 1);
    std::array<std::vector<std::uint32_t>, 8> childCrossing;
    for (int c = 0; c < 8; ++c) {
      classifier_.Overlapping(Box(ChildCorner(corner, half, c), half), crossing, childCrossing[c]);
    }
    ClassifyUncrossed(first, corner, half, childCrossing);
    for (int c = 0; c < 8; ++c) {
      if (!childCrossing[c].empty()) Subdivide(first + c, ChildCorner(corner, half, c), depth + 1, childCrossing[c]);
    }
  }

  // One inside test per face-connected group of children no triangle meets.
  void ClassifyUncrossed(std::uint32_t first, const Lattice& corner, std::uint32_t half,
                         const std::array<std::vector<std::uint32_t>, 8>& crossing) {
    std::array<bool, 8> done{};
    for (int c = 0; c < 8; ++c) {
      if (done[c] || !crossing[c].empty()) continue;
      const OctreeState state =
          classifier_.Inside(Box(ChildCorner(corner, half, c), half).Center()) ? OctreeState::kFull : OctreeState::kEmpty;
      std::array<int, 8> stack{};
      int top = 0;
      stack[top++] = c;
      done[c] = true;
      while (top > 0) {
        const int k = stack[--top];
        nodes_[first + k].state = state;
        for (int bit : {1, 2, 4}) {
          const int n = k ^ bit;
          if (!done[n] && crossing[n].empty()) {
            done[n] = true;
            stack[top++] = n;
          }
        }
      }
    }
  }

  const Octree& tree_;
  const internal::SolidClassifier& classifier_;
  std::vector<OctreeNode>& nodes_;
  std::size_t maxNodes_;
};

}  // namespace

const char* ToString(OctreeState state) {
  switch (state) {
    case OctreeState::kEmpty: return "empty";
    case OctreeState::kFull: return "full";
    case OctreeState::kPartial: return "partial";
  }
  return "?";
}

Cube Cube::Around(const BBox& box, double margin) {
  if (box.Empty()) throw InvalidInput("Cube::Around: the box is empty");
  if (!(margin >= 0.0) || !std::isfinite(margin)) throw InvalidInput("Cube::Around: margin must be finite and >= 0");
  const double size = box.Size().maxCoeff() * (1.0 + 2.0 * margin);
  const double s = size > 0.0 ? size : 1.0;
  return {box.Center() - Vec3::Constant(0.5 * s), s};
}

Octree::Octree(const Cube& cube, int maxDepth) : cube_(cube), maxDepth_(maxDepth), nodes_(1) {
  if (!(cube.size > 0.0) || !std::isfinite(cube.size) || !cube.min.allFinite()) {
    throw InvalidInput("Octree: the cube needs a finite min and a finite size > 0");
  }
  if (maxDepth < 0 || maxDepth > kMaxOctreeDepth) {
    throw InvalidInput("Octree: maxDepth " + std::to_string(maxDepth) + " is outside [0, kMaxOctreeDepth = " +
                       std::to_string(kMaxOctreeDepth) + "]");
  }
}

Octree Octree::FromSolid(const Solid& solid, const Cube& cube, int maxDepth, std::size_t maxNodes) {
  Octree tree(cube, maxDepth);
  maxNodes = std::min(maxNodes, kMaxOctreeNodes);
  if (solid.Empty()) return tree;
  const internal::SolidClassifier classifier(solid.ToMesh());
  tree.nodes_.clear();
  Builder(tree, classifier, tree.nodes_, maxNodes).BuildRoot();
  return tree;
}

Octree Octree::FromMesh(const Mesh& mesh, const Cube& cube, int maxDepth, std::size_t maxNodes) {
  mesh.CheckIndices("Octree::FromMesh");
  Solid solid;
  try {
    solid = Solid(mesh);
  } catch (const GeometryError& e) {
    throw GeometryError(std::string("Octree::FromMesh: the mesh is not a closed solid: ") + e.what());
  }
  return FromSolid(solid, cube, maxDepth, maxNodes);
}

Octree Octree::FromNodes(const Cube& cube, int maxDepth, std::vector<OctreeNode> nodes) {
  Octree tree(cube, maxDepth);
  tree.nodes_ = std::move(nodes);
  return tree;
}

double Octree::LatticeCoordinate(int axis, std::uint32_t index) const {
  return cube_.min[axis] + cube_.size * std::ldexp(static_cast<double>(index), -maxDepth_);
}

std::size_t Octree::LeafCount(OctreeState state) const {
  return static_cast<std::size_t>(std::count_if(nodes_.begin(), nodes_.end(), [&](const OctreeNode& n) {
    return n.Leaf() && n.state == state;
  }));
}

VolumeBounds Octree::Volume() const {
  // Leaves per depth and state, then volumes (each depth's cell volume is exact: size^3 / 8^d).
  std::vector<std::array<std::size_t, 2>> perDepth(maxDepth_ + 1, {0, 0});
  std::vector<std::pair<std::uint32_t, int>> stack{{0u, 0}};
  while (!stack.empty()) {
    const auto [i, depth] = stack.back();
    stack.pop_back();
    const OctreeNode& n = nodes_[i];
    if (!n.Leaf()) {
      for (std::uint32_t c = 0; c < 8; ++c) stack.push_back({n.children + c, depth + 1});
    } else if (n.state != OctreeState::kEmpty) {
      ++perDepth[depth][n.state == OctreeState::kFull ? 0 : 1];
    }
  }
  VolumeBounds v;
  const double cubeVolume = cube_.size * cube_.size * cube_.size;
  for (int d = 0; d <= maxDepth_; ++d) {
    const double cell = std::ldexp(cubeVolume, -3 * d);
    v.inner += cell * static_cast<double>(perDepth[d][0]);
    v.outer += cell * static_cast<double>(perDepth[d][0] + perDepth[d][1]);
  }
  return v;
}

OctreeState Octree::StateAt(const Vec3& p) const {
  const Vec3 local = (p - cube_.min) / cube_.size;
  if (!((local.array() >= 0.0).all() && (local.array() <= 1.0).all())) return OctreeState::kEmpty;
  std::uint32_t i = 0;
  Vec3 f = local;
  while (!nodes_[i].Leaf()) {
    int c = 0;
    for (int a = 0; a < 3; ++a) {
      f[a] *= 2.0;
      if (f[a] >= 1.0) {
        c |= 1 << a;
        f[a] -= 1.0;
      }
    }
    i = nodes_[i].children + static_cast<std::uint32_t>(c);
  }
  return nodes_[i].state;
}

}  // namespace gestalt
