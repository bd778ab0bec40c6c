// The cell raster of lecture 6.1.2 (namespace gestalt::internal): the image region divided
// into nx x ny cells, each holding the objects whose bounding box touches it (method II,
// "Bounding Box"). Built once in two passes (count, fill) into one flat array.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "kernel/core/vec.h"

namespace gestalt::internal {

class CellRaster {
 public:
  // Cells over [lo, hi] (pixels); boxes[i] = (min, max) of object i.
  CellRaster(const Vec2& lo, const Vec2& hi, int nx, int ny, const std::vector<std::pair<Vec2, Vec2>>& boxes)
      : lo_(lo), nx_(std::max(nx, 1)), ny_(std::max(ny, 1)) {
    const Vec2 size = (hi - lo).cwiseMax(Vec2(1e-300, 1e-300));
    inv_ = Vec2(nx_ / size.x(), ny_ / size.y());
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::uint32_t> fill;
      if (pass == 1) {
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (std::uint32_t i = 0; i < boxes.size(); ++i) {
        int x0, x1, y0, y1;
        if (!Range(boxes[i].first, boxes[i].second, x0, x1, y0, y1)) continue;
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
            if (pass == 0) ++start_[c + 1];
            else items_[fill[c]++] = i;
          }
      }
    }
  }

  // Cell index range covered by a box; false when it misses the raster.
  bool Range(const Vec2& mn, const Vec2& mx, int& x0, int& x1, int& y0, int& y1) const {
    const double fx0 = (mn.x() - lo_.x()) * inv_.x(), fx1 = (mx.x() - lo_.x()) * inv_.x();
    const double fy0 = (mn.y() - lo_.y()) * inv_.y(), fy1 = (mx.y() - lo_.y()) * inv_.y();
    if (!(fx1 >= 0 && fy1 >= 0 && fx0 <= nx_ && fy0 <= ny_)) return false;
    x0 = Clamp(fx0, nx_);
    x1 = Clamp(fx1, nx_);
    y0 = Clamp(fy0, ny_);
    y1 = Clamp(fy1, ny_);
    return true;
  }

  // Calls visit(objectIndex) for the objects of every cell the segment p -> q passes through
  // (row by row: the part of the segment inside each row's band gives its column range).
  // An object may be visited more than once.
  template <typename Visit>
  void ForSegment(const Vec2& p, const Vec2& q, Visit&& visit) const {
    int x0, x1, y0, y1;
    if (!Range(p.cwiseMin(q), p.cwiseMax(q), x0, x1, y0, y1)) return;
    const double dy = q.y() - p.y();
    for (int y = y0; y <= y1; ++y) {
      int cx0 = x0, cx1 = x1;
      if (y0 != y1 && dy != 0.0) {
        // Parameter range of the segment inside the band [y, y + 1) of cells.
        const double b0 = lo_.y() + y / inv_.y(), b1 = lo_.y() + (y + 1) / inv_.y();
        double t0 = (b0 - p.y()) / dy, t1 = (b1 - p.y()) / dy;
        if (t0 > t1) std::swap(t0, t1);
        t0 = std::clamp(t0, 0.0, 1.0);
        t1 = std::clamp(t1, 0.0, 1.0);
        const double xa = p.x() + t0 * (q.x() - p.x()), xb = p.x() + t1 * (q.x() - p.x());
        cx0 = std::max(x0, Clamp((std::min(xa, xb) - lo_.x()) * inv_.x(), nx_) - 1);
        cx1 = std::min(x1, Clamp((std::max(xa, xb) - lo_.x()) * inv_.x(), nx_) + 1);
      }
      for (int x = cx0; x <= cx1; ++x) {
        const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
        for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) visit(items_[k]);
      }
    }
  }

 private:
  static int Clamp(double f, int n) { return std::clamp(static_cast<int>(std::floor(f)), 0, n - 1); }
  Vec2 lo_;
  Vec2 inv_;
  int nx_;
  int ny_;
  std::vector<std::uint32_t> start_;  // CSR offsets, nx * ny + 1
  std::vector<std::uint32_t> items_;
};

}  // namespace gestalt::internal
