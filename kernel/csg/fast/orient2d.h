// The exact sign of the 2D orientation determinant, for the fast boolean engine's planar work
// (polygon triangulation). A floating-point filter (Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997, the A bound) decides
// almost every call; the rest go to an exact evaluation on the same doubles (orient2d.cpp).
// The sign returned is always the sign of the exact determinant of the double inputs.
#pragma once

#include <cmath>

#include "kernel/core/vec.h"

namespace gestalt::internal {

// Exact sign of (b - a) x (c - a), never rounded: expansion arithmetic (error-free sums and
// fused-multiply-add products) when every coordinate is 0 or within [2^-400, 2^500] in
// magnitude, GMP rationals otherwise. Defined in orient2d.cpp.
int Orient2dSignExact(const Vec2& a, const Vec2& b, const Vec2& c);

// Sign of (b - a) x (c - a): +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 when
// collinear (or two of them coincide), exactly.
inline int Orient2dSign(const Vec2& a, const Vec2& b, const Vec2& c) {
  constexpr double kErrBound = 3.3306690738754716e-16;  // (3 + 16 eps) eps
  constexpr double kSmallest = 1e-280;                  // below this the bound may underflow
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  const double bound = kErrBound * (std::abs(detLeft) + std::abs(detRight));
  if (bound > kSmallest) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return Orient2dSignExact(a, b, c);
}

}  // namespace gestalt::internal
