// The node grid (node_grid.h): counting sort of nodes into cells, row-major, so the cells of
// one row between two columns hold one contiguous range of items.
#include "kernel/csg/fast/node_grid.h"

namespace gestalt::internal {

void NodeGrid::Build(const CycleArena& nodes, const std::vector<int>& ids) {
  items_.clear();
  start_.clear();
  if (ids.empty()) return;
  lo_ = hi_ = nodes[ids[0]].p;
  for (const int id : ids) {
    lo_ = lo_.cwiseMin(nodes[id].p);
    hi_ = hi_.cwiseMax(nodes[id].p);
  }
  const double w = hi_.x() - lo_.x();
  const double h = hi_.y() - lo_.y();
  nx_ = ny_ = 1;
  if (ids.size() > 12 && w > 0.0 && h > 0.0 && std::isfinite(w * h)) {
    const double cells = static_cast<double>(ids.size()) / 2.0;
    nx_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(cells * w / h))), 1, 1024);
    ny_ = std::clamp(static_cast<int>(std::ceil(cells / nx_)), 1, 1024);
  } else if (ids.size() > 12 && w > 0.0 && std::isfinite(w)) {
    nx_ = std::min(1024, static_cast<int>(ids.size() / 2));
  } else if (ids.size() > 12 && h > 0.0 && std::isfinite(h)) {
    ny_ = std::min(1024, static_cast<int>(ids.size() / 2));
  }
  cellW_ = nx_ > 1 ? w / nx_ : w;
  cellH_ = ny_ > 1 ? h / ny_ : h;
  invW_ = nx_ > 1 ? nx_ / w : 0.0;
  invH_ = ny_ > 1 ? ny_ / h : 0.0;
  start_.assign(nx_ * ny_ + 1, 0);
  cellOf_.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const Vec2& p = nodes[ids[i]].p;
    cellOf_[i] = Cell(p.y(), lo_.y(), invH_, ny_) * nx_ + Cell(p.x(), lo_.x(), invW_, nx_);
    ++start_[cellOf_[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(ids.size());
  next_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < ids.size(); ++i) items_[next_[cellOf_[i]]++] = ids[i];
}

}  // namespace gestalt::internal
