// Axis-aligned bounding box. Empty until a point is added.
#pragma once

#include <limits>

#include "kernel/core/vec.h"

namespace gestalt {

struct BBox {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

  bool Empty() const { return !(min.x() <= max.x() && min.y() <= max.y() && min.z() <= max.z()); }
  void Add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Add(const BBox& b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  Vec3 Size() const { return Empty() ? Vec3::Zero() : Vec3(max - min); }
  Vec3 Center() const { return 0.5 * (min + max); }
  double Diagonal() const { return Size().norm(); }
  bool Contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  // True when the closed boxes share at least one point.
  bool Overlaps(const BBox& b) const {
    return (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all();
  }
};

}  // namespace gestalt
