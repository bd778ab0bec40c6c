// A bounding-box hierarchy over boxes (the triangles of one boolean operand): all boxes that
// overlap a query box, and all boxes that a vertical ray upwards from a point can meet.
// Closed boxes: touching counts as overlapping (the perturbed geometry may cross there).
// Built once (median splits on the longest axis of the centres, leaves of up to 4 boxes),
// then queried concurrently.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "kernel/core/bbox.h"

namespace gestalt::internal {

class BoxTree {
 public:
  explicit BoxTree(std::span<const BBox> boxes);

  const BBox& Bounds() const { return nodes_.empty() ? empty_ : nodes_.front().box; }

  // Calls f(index) for every box that overlaps `query`.
  template <class F>
  void Overlapping(const BBox& query, F&& f) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!n.box.Overlaps(query)) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.index; i < n.index + n.count; ++i)
          if (boxes_[i].Overlaps(query)) f(order_[i]);
      } else {
        stack[top++] = n.index;
        stack[top++] = static_cast<std::uint32_t>(&n - nodes_.data()) + 1;
      }
    }
  }

  // Calls f(index) for every box whose xy extent contains (x, y) and whose top is at or above z.
  template <class F>
  void AboveColumn(double x, double y, double z, F&& f) const {
    if (nodes_.empty()) return;
    auto hit = [x, y, z](const BBox& b) {
      return b.min.x() <= x && x <= b.max.x() && b.min.y() <= y && y <= b.max.y() && z <= b.max.z();
    };
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[stack[--top]];
      if (!hit(n.box)) continue;
      if (n.count > 0) {
        for (std::uint32_t i = n.index; i < n.index + n.count; ++i)
          if (hit(boxes_[i])) f(order_[i]);
      } else {
        stack[top++] = n.index;
        stack[top++] = static_cast<std::uint32_t>(&n - nodes_.data()) + 1;
      }
    }
  }

 private:
  struct Node {
    BBox box;
    std::uint32_t index = 0;  // leaf: first box (tree order); inner: right child (left is next)
    std::uint32_t count = 0;  // leaf: box count; inner: 0
  };
  void Build(std::vector<std::uint32_t>& order, const std::vector<Vec3>& centres, std::uint32_t begin, std::uint32_t end,
             int depth);

  std::vector<Node> nodes_;
  std::vector<BBox> boxes_;           // in tree order
  std::vector<std::uint32_t> order_;  // tree order -> input index
  BBox empty_;
};

}  // namespace gestalt::internal
