// Points of a D-dimensional curve, and a box around them. D is 2 or 3 (3 and 4 for the
// homogeneous control points of rational curves).
#pragma once

#include <limits>

#include "kernel/core/vec.h"

namespace gestalt {

// A point (or vector) in D dimensions.
template <int D>
using Point = Eigen::Matrix<double, D, 1>;

// Axis-aligned box in D dimensions; empty until a point is added.
template <int D>
struct Bounds {
  Point<D> min = Point<D>::Constant(std::numeric_limits<double>::infinity());
  Point<D> max = Point<D>::Constant(-std::numeric_limits<double>::infinity());

  bool Empty() const { return !(min.array() <= max.array()).all(); }
  void Add(const Point<D>& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  // True when p lies in the box grown by `slack` on every side.
  bool Contains(const Point<D>& p, double slack = 0.0) const {
    return (p.array() >= min.array() - slack).all() && (p.array() <= max.array() + slack).all();
  }
  double Diagonal() const { return Empty() ? 0.0 : (max - min).norm(); }
};

}  // namespace gestalt
