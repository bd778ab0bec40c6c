#include "kernel/csg/fast/box_tree.h"

#include <algorithm>

namespace gestalt::internal {

BoxTree::BoxTree(std::span<const BBox> boxes) {
  if (boxes.empty()) return;
  std::vector<std::uint32_t> order(boxes.size());
  std::vector<Vec3> centres(boxes.size());
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    order[i] = i;
    centres[i] = boxes[i].Center();
  }
  boxes_.assign(boxes.begin(), boxes.end());
  nodes_.reserve(2 * boxes.size() / 4 + 2);
  Build(order, centres, 0, static_cast<std::uint32_t>(boxes.size()), 0);
  std::vector<BBox> sorted(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = boxes[order[i]];
  boxes_ = std::move(sorted);
  order_ = std::move(order);
}

// Depth stays below the query stacks' 64 entries: median splits halve the range, and a range
// of equal centres (no spread) becomes one leaf whatever its size.
void BoxTree::Build(std::vector<std::uint32_t>& order, const std::vector<Vec3>& centres, std::uint32_t begin,
                    std::uint32_t end, int depth) {
  const std::uint32_t self = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  BBox box, spread;
  for (std::uint32_t i = begin; i < end; ++i) {
    box.Add(boxes_[order[i]]);
    spread.Add(centres[order[i]]);
  }
  nodes_[self].box = box;
  const Vec3 size = spread.Size();
  int axis = 0;
  if (size.y() > size[axis]) axis = 1;
  if (size.z() > size[axis]) axis = 2;
  if (end - begin <= 4 || size[axis] == 0.0 || depth >= 60) {
    nodes_[self].index = begin;
    nodes_[self].count = end - begin;
    return;
  }
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                   [&](std::uint32_t a, std::uint32_t b) { return centres[a][axis] < centres[b][axis]; });
  Build(order, centres, begin, mid, depth + 1);
  nodes_[self].index = static_cast<std::uint32_t>(nodes_.size());
  Build(order, centres, mid, end, depth + 1);
}

}  // namespace gestalt::internal
