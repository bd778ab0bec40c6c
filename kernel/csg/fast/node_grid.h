// A uniform grid of cycle nodes for the ear clipper's emptiness test (ear_clip.h): which nodes
// may lie in or near a triangle. Internal to kernel/csg/fast.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "kernel/csg/fast/polygon_cycles.h"

namespace gestalt::internal {

class NodeGrid {
 public:
  // Sorts `ids` into about ids.size() / 2 square-ish cells over their bounding box (one cell
  // for up to 12 nodes).
  void Build(const CycleArena& nodes, const std::vector<int>& ids);

  // Calls visit(id) for each node in the cells the triangle a, b, c expanded by `margin` may
  // reach, until visit returns true; returns whether one did. Row by row of cells, only the
  // cells between the triangle's extremes in that row (widened by the margin and by a bound on
  // the rounding of that clipping, 1e-12 of the triangle's size) are visited.
  template <class Visit>
  bool Any(const Vec2& a, const Vec2& b, const Vec2& c, double margin, Visit&& visit) const {
    if (items_.empty()) return false;
    const double minX = std::min({a.x(), b.x(), c.x()}) - margin;
    const double maxX = std::max({a.x(), b.x(), c.x()}) + margin;
    const double minY = std::min({a.y(), b.y(), c.y()}) - margin;
    const double maxY = std::max({a.y(), b.y(), c.y()}) + margin;
    if (maxX < lo_.x() || maxY < lo_.y() || minX > hi_.x() || minY > hi_.y()) return false;
    const int x0 = Cell(minX, lo_.x(), invW_, nx_), x1 = Cell(maxX, lo_.x(), invW_, nx_);
    const int y0 = Cell(minY, lo_.y(), invH_, ny_), y1 = Cell(maxY, lo_.y(), invH_, ny_);
    const double slack = margin + 1e-12 * ((maxX - minX) + (maxY - minY));
    for (int y = y0; y <= y1; ++y) {
      int from = x0, to = x1;
      if (x1 > x0 && y1 > y0) {  // the triangle's x extent within this row of cells
        const double bandLo = std::max(minY, lo_.y() + y * cellH_ - slack);
        const double bandHi = std::min(maxY, lo_.y() + (y + 1) * cellH_ + slack);
        double rowMin = std::numeric_limits<double>::infinity(), rowMax = -rowMin;
        ClipToBand(a, b, bandLo, bandHi, rowMin, rowMax);
        ClipToBand(b, c, bandLo, bandHi, rowMin, rowMax);
        ClipToBand(c, a, bandLo, bandHi, rowMin, rowMax);
        if (rowMin > rowMax) continue;
        from = std::max(x0, Cell(rowMin - slack, lo_.x(), invW_, nx_));
        to = std::min(x1, Cell(rowMax + slack, lo_.x(), invW_, nx_));
      }
      for (int i = start_[y * nx_ + from]; i < start_[y * nx_ + to + 1]; ++i) {
        if (visit(items_[i])) return true;
      }
    }
    return false;
  }

 private:
  static int Cell(double v, double lo, double inv, int count) {
    const double f = (v - lo) * inv;
    if (!(f > 0.0)) return 0;
    return std::min(count - 1, static_cast<int>(f));
  }

  // Widens [rowMin, rowMax] by the x extent of segment p-q within bandLo <= y <= bandHi.
  static void ClipToBand(const Vec2& p, const Vec2& q, double bandLo, double bandHi, double& rowMin,
                         double& rowMax) {
    const double lo = std::max(std::min(p.y(), q.y()), bandLo);
    const double hi = std::min(std::max(p.y(), q.y()), bandHi);
    if (lo > hi) return;
    const double dy = q.y() - p.y();
    for (const double y : {lo, hi}) {
      const double x =
          dy != 0.0 ? p.x() + (q.x() - p.x()) * std::clamp((y - p.y()) / dy, 0.0, 1.0) : 0.0;
      if (dy != 0.0) {
        rowMin = std::min(rowMin, x);
        rowMax = std::max(rowMax, x);
      } else {
        rowMin = std::min({rowMin, p.x(), q.x()});
        rowMax = std::max({rowMax, p.x(), q.x()});
      }
    }
  }

  Vec2 lo_ = Vec2::Zero(), hi_ = Vec2::Zero();
  double invW_ = 0.0, invH_ = 0.0;
  double cellW_ = 0.0, cellH_ = 0.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_;  // cell i holds items_[start_[i], start_[i + 1])
  std::vector<int> items_;
  std::vector<int> cellOf_, next_;  // Build's scratch
};

}  // namespace gestalt::internal
