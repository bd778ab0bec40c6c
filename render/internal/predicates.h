// Orientation predicates for the renderer (namespace gestalt::internal): a floating-point
// filter with Shewchuk's static error bounds ("Adaptive Precision Floating-Point Arithmetic
// and Fast Robust Geometric Predicates", 1997, the A bounds), falling back to CGAL's exact
// Epick predicates (render/internal/exact_geometry.cpp) only when the filter cannot decide.
// The sign is therefore always the sign of the exact determinant of the double inputs.
#pragma once

#include <cmath>

#include "kernel/core/vec.h"

namespace gestalt::internal {

// Exact fallbacks (CGAL), defined in exact_geometry.cpp.
int Orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c);
int Orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Sign of (b - a) x (c - a): +1 when a, b, c turn counter-clockwise (in a y-up frame), 0 when
// collinear, exactly.
inline int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  constexpr double kErrBound = 3.3306690738754716e-16;  // (3 + 16 eps) eps
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  const double bound = kErrBound * (std::abs(detLeft) + std::abs(detRight));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  if (detLeft == 0.0 && detRight == 0.0) return 0;
  return Orient2dExact(a, b, c);
}

// Sign of det[b - a, c - a, d - a] (CGAL's orientation): +1 when d lies on the side of the
// plane a, b, c that (b - a) x (c - a) points to, 0 when coplanar, exactly.
inline int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  constexpr double kErrBound = 7.7715611723761027e-16;  // (7 + 56 eps) eps
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  // Shewchuk's orient3d(a, b, c, d) = det[a - d, b - d, c - d] = -det[b - a, c - a, d - a].
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  const double bound = kErrBound * permanent;
  if (det > bound) return -1;
  if (-det > bound) return 1;
  if (permanent == 0.0) return 0;
  return Orient3dExact(a, b, c, d);
}

}  // namespace gestalt::internal
