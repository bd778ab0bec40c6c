// Set operations on octrees by walking both trees (octree.h; lecture 8.2.3: "Mengenoperationen
// einfach durchführbar (Durchlaufen der beiden Bäume)").
//
// At a pair of nodes the operation is decided by the states where one side is a full or empty
// leaf (union with full is full, with empty the other operand, ...); two partial nodes with
// children recurse, and 8 children that come back as equal full or empty leaves collapse into
// one leaf. A partial leaf meeting a partial node gives a partial leaf: nothing finer is known.
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/volume/octree.h"

namespace gestalt {
namespace {

enum class Op { kUnion, kIntersection, kDifference };

class Combiner {
 public:
  Combiner(const Octree& a, const Octree& b, Op op) : a_(a.Nodes()), b_(b.Nodes()), op_(op) {}

  std::vector<OctreeNode> Run() {
    out_.push_back({});
    Combine(0, 0, 0);
    return std::move(out_);
  }

 private:
  enum class Side { kA, kB };

  // Copies the subtree of `side` at `from` into out_[to], complemented when `invert`.
  void Copy(Side side, std::uint32_t from, std::size_t to, bool invert) {
    const OctreeNode& n = (side == Side::kA ? a_ : b_)[from];
    out_[to].state = !invert || n.state == OctreeState::kPartial
                         ? n.state
                         : (n.state == OctreeState::kFull ? OctreeState::kEmpty : OctreeState::kFull);
    if (n.Leaf()) return;
    const std::uint32_t first = Allocate();
    out_[to].children = first;
    for (std::uint32_t c = 0; c < 8; ++c) Copy(side, n.children + c, first + c, invert);
  }

  std::uint32_t Allocate() {
    const std::size_t first = out_.size();
    if (first + 8 > kMaxOctreeNodes) {
      throw GeometryError("Octree set operation: the result would exceed kMaxOctreeNodes = " +
                          std::to_string(kMaxOctreeNodes) + " nodes");
    }
    out_.resize(first + 8);
    return static_cast<std::uint32_t>(first);
  }

  void Leaf(std::size_t to, OctreeState s) { out_[to] = {s, 0}; }

  void Combine(std::uint32_t ia, std::uint32_t ib, std::size_t to) {
    const OctreeNode& na = a_[ia];
    const OctreeNode& nb = b_[ib];
    const bool aLeaf = na.Leaf(), bLeaf = nb.Leaf();
    const bool aFull = aLeaf && na.state == OctreeState::kFull, aEmpty = aLeaf && na.state == OctreeState::kEmpty;
    const bool bFull = bLeaf && nb.state == OctreeState::kFull, bEmpty = bLeaf && nb.state == OctreeState::kEmpty;
    switch (op_) {
      case Op::kUnion:
        if (aFull || bFull) return Leaf(to, OctreeState::kFull);
        if (aEmpty) return Copy(Side::kB, ib, to, false);
        if (bEmpty) return Copy(Side::kA, ia, to, false);
        break;
      case Op::kIntersection:
        if (aEmpty || bEmpty) return Leaf(to, OctreeState::kEmpty);
        if (aFull) return Copy(Side::kB, ib, to, false);
        if (bFull) return Copy(Side::kA, ia, to, false);
        break;
      case Op::kDifference:
        if (aEmpty || bFull) return Leaf(to, OctreeState::kEmpty);
        if (bEmpty) return Copy(Side::kA, ia, to, false);
        if (aFull) return Copy(Side::kB, ib, to, true);
        break;
    }
    // Both partial.
    if (aLeaf || bLeaf) return Leaf(to, OctreeState::kPartial);
    if ((++visited_ & 0xfff) == 0) Checkpoint();  // kernel/core/progress.h
    const std::uint32_t first = Allocate();
    for (std::uint32_t c = 0; c < 8; ++c) Combine(na.children + c, nb.children + c, first + c);
    out_[to] = {OctreeState::kPartial, first};
    // Collapse 8 equal full or empty leaves (they are then the last 8 nodes: leaves allocate nothing).
    const OctreeNode& c0 = out_[first];
    if (c0.state == OctreeState::kPartial || !c0.Leaf()) return;
    for (std::uint32_t c = 1; c < 8; ++c) {
      if (!out_[first + c].Leaf() || out_[first + c].state != c0.state) return;
    }
    const OctreeState s = c0.state;
    out_.resize(first);
    Leaf(to, s);
  }

  std::span<const OctreeNode> a_, b_;
  Op op_;
  std::vector<OctreeNode> out_;
  std::size_t visited_ = 0;
};

Octree Run(const Octree& a, const Octree& b, Op op, const char* name) {
  if (!(a.Domain() == b.Domain())) {
    throw InvalidInput(std::string(name) + ": the octrees have different cubes (build both over the same Cube)");
  }
  return Octree::FromNodes(a.Domain(), std::max(a.MaxDepth(), b.MaxDepth()), Combiner(a, b, op).Run());
}

}  // namespace

Octree Union(const Octree& a, const Octree& b) { return Run(a, b, Op::kUnion, "Union(Octree)"); }
Octree Intersection(const Octree& a, const Octree& b) { return Run(a, b, Op::kIntersection, "Intersection(Octree)"); }
Octree Difference(const Octree& a, const Octree& b) { return Run(a, b, Op::kDifference, "Difference(Octree)"); }

}  // namespace gestalt
