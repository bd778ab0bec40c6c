// Orientation predicates with symbolic perturbation for the fast boolean engine
// (kernel/csg/fast/README.md, "Perturbation").
//
// The first operand of a boolean is moved symbolically: each of its points p becomes
//   p' = p + e * P(p) + (h, h^2, h^3)        with 0 < h << e^3 << e << 1,
// where P(p) is the point's direction of motion (its vertex normal, outward for a union,
// inward otherwise) and (h, h^2, h^3) a common translation that breaks the ties P leaves.
// The second operand stays. Every predicate returns the exact sign of the perturbed
// determinant: the exact unperturbed value when it is not zero, else the sign of the
// lowest-order non-zero coefficient (pure e terms first, then the translation). So all
// decisions describe one configuration in general position, and are consistent with each
// other, whatever the input's degeneracies (coplanar faces, touching vertices).
// The filter decides in doubles with a static error bound; undecided cases are evaluated in
// doubles whose every operation is checked to be exact (axis-aligned and dyadic inputs), and
// only then in GMP rationals.
#pragma once

#include <cmath>

#include "kernel/core/vec.h"

namespace gestalt::internal {

// A point as the predicates see it: its position and, for the moved operand, its direction of
// motion (`moved` false: the point stays; `dir` is then ignored).
struct PerturbedPoint {
  const Vec3* p;
  const Vec3* dir;
  bool moved;
};

namespace predicates_detail {
int Orient3dExact(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, const PerturbedPoint& e);
int Orient2dExact(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c);
inline constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
inline constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
inline constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;
}  // namespace predicates_detail

// Sign (+1, -1; 0 only when no perturbation separates the points, e.g. four points of the
// same operand on one plane) of det[b' - a', c' - a', e' - a']: positive when e' lies on the
// side of the plane a'b'c' that (b' - a') x (c' - a') points to.
inline int Orient3d(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, const PerturbedPoint& e) {
  const Vec3& pa = *a.p;
  const double x0 = b.p->x() - pa.x(), x1 = b.p->y() - pa.y(), x2 = b.p->z() - pa.z();
  const double y0 = c.p->x() - pa.x(), y1 = c.p->y() - pa.y(), y2 = c.p->z() - pa.z();
  const double z0 = e.p->x() - pa.x(), z1 = e.p->y() - pa.y(), z2 = e.p->z() - pa.z();
  const double m0 = y1 * z2 - y2 * z1, m1 = y0 * z2 - y2 * z0, m2 = y0 * z1 - y1 * z0;
  const double det = x0 * m0 - x1 * m1 + x2 * m2;
  const double permanent = std::abs(x0) * (std::abs(y1 * z2) + std::abs(y2 * z1)) +
                           std::abs(x1) * (std::abs(y0 * z2) + std::abs(y2 * z0)) +
                           std::abs(x2) * (std::abs(y0 * z1) + std::abs(y1 * z0));
  const double bound = predicates_detail::kOrient3dBound * permanent;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return predicates_detail::Orient3dExact(a, b, c, e);
}

// Sign of the 2D orientation of the points' xy projections, det[b' - a', c' - a'] (positive:
// counter-clockwise seen from +z), perturbed as above.
inline int Orient2dXY(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c) {
  const Vec3& pa = *a.p;
  const double x0 = b.p->x() - pa.x(), x1 = b.p->y() - pa.y();
  const double y0 = c.p->x() - pa.x(), y1 = c.p->y() - pa.y();
  const double l = x0 * y1, r = x1 * y0;
  const double det = l - r;
  const double bound = predicates_detail::kOrient2dBound * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return predicates_detail::Orient2dExact(a, b, c);
}

// The coefficient of e in the perturbed det[b' - a', c' - a', e' - a'] (c1 of predicates.cpp),
// in doubles: where an edge lies in a face's plane, the ratio of its ends' coefficients places
// the perturbed crossing along it.
double Orient3dFirstOrder(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, const PerturbedPoint& e);

}  // namespace gestalt::internal
