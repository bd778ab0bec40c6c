// Hermite cubics (lecture 9.1.1): end points P1, P4 and end tangents R1, R4,
// Q(t) = G_H · M_H · T with G_H = (P1, P4, R1, R4) and T = (t³, t², t, 1)ᵀ, t ∈ [0, 1].
#pragma once

#include "kernel/curve/bezier.h"
#include "kernel/curve/point.h"
#include "kernel/curve/power_basis.h"

namespace gestalt {

template <int D>
struct HermiteCubic {
  Point<D> p1;  // Q(0)
  Point<D> p4;  // Q(1)
  Point<D> r1;  // Q'(0)
  Point<D> r4;  // Q'(1)

  // The geometry matrix G_H (D x 4).
  Eigen::Matrix<double, D, 4> Geometry() const;
  // The k-th derivative (k = 0 the point) at t, by the matrix form G_H · M_H · T⁽ᵏ⁾.
  Point<D> Evaluate(double t, int derivative = 0) const;
  // The same cubic as a Bézier curve: P2 = P1 + R1/3, P3 = P4 − R4/3 (lecture 9.1.2).
  Bezier<D> ToBezier() const;
  // Coefficients a_0..a_3 from the columns of G_H · M_H (reversed: T starts with t³).
  PowerCurve<D> ToPowerBasis() const;
  // A cubic Bézier as Hermite: R1 = 3(P2 − P1), R4 = 3(P4 − P3). Throws InvalidInput if the
  // Bézier is not of degree 3.
  static HermiteCubic FromBezier(const Bezier<D>& cubic);
};

}  // namespace gestalt
