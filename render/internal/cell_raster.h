// The cell raster of lecture 6.1.2 (namespace gestalt::internal): the image region divided
// into nx x ny cells, each holding the convex polygons that touch it (method II with the
// polygon's own row extents instead of its bounding box, so long thin triangles take few
// cells). Built once in two passes (count, fill) into one flat array.
//
// Queries are known before the objects: Mark(p, q) notes the cells a segment will visit, and
// Fill then stores objects only in marked cells (an object touching no marked cell is never
// a candidate, so it is not stored at all). Without marks every cell is kept.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "kernel/core/vec.h"

namespace gestalt::internal {

class CellRaster {
 public:
  // Cells over [lo, hi] (pixels), no objects yet.
  CellRaster(const Vec2& lo, const Vec2& hi, int nx, int ny) : lo_(lo), nx_(std::max(nx, 1)), ny_(std::max(ny, 1)) {
    const Vec2 size = (hi - lo).cwiseMax(Vec2(1e-300, 1e-300));
    inv_ = Vec2(nx_ / size.x(), ny_ / size.y());
  }

  // Marks the cells ForSegment(p, q) visits.
  void Mark(const Vec2& p, const Vec2& q) {
    if (marked_.empty()) marked_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
    ForSegmentCells(p, q, [&](std::size_t c) { marked_[c] = 1; });
  }

  // Stores object i, the convex polygon polygonOf(i) (a std::span<const Vec2>), in the
  // (marked) cells it touches, i < count.
  template <typename PolygonOf>
  void Fill(std::size_t count, PolygonOf&& polygonOf) {
    // (cell, object) pairs in one traversal, then grouped by cell (counting sort, objects
    // ascending within a cell).
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    pairs.reserve(4 * count);
    for (std::uint32_t i = 0; i < count; ++i)
      ForPolygonCells(polygonOf(i), [&](std::size_t c) {
        if (marked_.empty() || marked_[c]) pairs.emplace_back(static_cast<std::uint32_t>(c), i);
      });
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const auto& [c, i] : pairs) ++start_[c + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(pairs.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (const auto& [c, i] : pairs) items_[fill[c]++] = i;
  }

  // Whether Fill would store the convex polygon in some cell (it touches a marked cell, or
  // any cell when nothing is marked): an occluder for which this is false is never a
  // candidate, so it need not be made at all.
  bool Touches(std::span<const Vec2> polygon) const {
    bool touches = false;
    ForPolygonCells(polygon, [&](std::size_t c) { touches = touches || marked_.empty() || marked_[c]; });
    return touches;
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
    ForSegmentCells(p, q, [&](std::size_t c) {
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) visit(items_[k]);
    });
  }

 private:
  // Calls visit(cell) for every cell the segment p -> q passes through (with one column of
  // slack on each side of the segment's part in each row).
  template <typename Visit>
  void ForSegmentCells(const Vec2& p, const Vec2& q, Visit&& visit) const {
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
      for (int x = cx0; x <= cx1; ++x) visit(static_cast<std::size_t>(y) * nx_ + x);
    }
  }

  // Calls visit(cell) for every cell a convex polygon overlaps, row by row: the polygon's
  // part in a row's band is bounded by its edges' parts in it, whose x range (with one column
  // of slack for rounding) gives the columns. A long thin triangle thus takes the cells along
  // it, not those of its bounding box.
  template <typename Visit>
  void ForPolygonCells(std::span<const Vec2> polygon, Visit&& visit) const {
    Vec2 mn = polygon[0], mx = polygon[0];
    for (const Vec2& p : polygon) mn = mn.cwiseMin(p), mx = mx.cwiseMax(p);
    int x0, x1, y0, y1;
    if (!Range(mn, mx, x0, x1, y0, y1)) return;
    const bool small = (x1 - x0 + 1) * (y1 - y0 + 1) <= 16;  // its box is about as good
    for (int y = y0; y <= y1; ++y) {
      int cx0 = x0, cx1 = x1;
      if (!small) {
        const double b0 = lo_.y() + y / inv_.y(), b1 = lo_.y() + (y + 1) / inv_.y();
        double xmin = INFINITY, xmax = -INFINITY;
        for (std::size_t k = 0; k < polygon.size(); ++k) {
          const Vec2& p = polygon[k];
          const Vec2& q = polygon[(k + 1) % polygon.size()];
          const double dy = q.y() - p.y();
          double t0 = 0.0, t1 = 1.0;
          if (dy != 0.0) {
            t0 = (b0 - p.y()) / dy, t1 = (b1 - p.y()) / dy;
            if (t0 > t1) std::swap(t0, t1);
            t0 = std::max(t0, 0.0);
            t1 = std::min(t1, 1.0);
            if (t0 > t1) continue;
          } else if (p.y() < b0 || p.y() > b1) {
            continue;
          }
          const double xa = p.x() + t0 * (q.x() - p.x()), xb = p.x() + t1 * (q.x() - p.x());
          xmin = std::min({xmin, xa, xb});
          xmax = std::max({xmax, xa, xb});
        }
        if (xmin > xmax) {  // rounding at a band border: keep the whole row of the box
          xmin = mn.x();
          xmax = mx.x();
        }
        cx0 = std::max(x0, Clamp((xmin - lo_.x()) * inv_.x(), nx_) - 1);
        cx1 = std::min(x1, Clamp((xmax - lo_.x()) * inv_.x(), nx_) + 1);
      }
      for (int x = cx0; x <= cx1; ++x) visit(static_cast<std::size_t>(y) * nx_ + x);
    }
  }

  static int Clamp(double f, int n) { return std::clamp(static_cast<int>(std::floor(f)), 0, n - 1); }
  Vec2 lo_;
  Vec2 inv_;
  int nx_;
  int ny_;
  std::vector<std::uint8_t> marked_;  // nx * ny, empty: all cells
  std::vector<std::uint32_t> start_;  // CSR offsets, nx * ny + 1
  std::vector<std::uint32_t> items_;
};

}  // namespace gestalt::internal
