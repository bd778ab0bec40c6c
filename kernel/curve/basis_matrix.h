// The 4x4 basis matrices of the cubic curves (lecture 9.1): Q(t) = G · M · T with the
// geometry matrix G (D x 4, columns are the geometry vectors) and T = (t³, t², t, 1)ᵀ.
#pragma once

#include "kernel/core/vec.h"
#include "kernel/curve/point.h"

namespace gestalt {

// M_H for G_H = (P1, P4, R1, R4), lecture 9.1.1.
Mat4 HermiteBasisMatrix();
// M_HB with G_H = G_B · M_HB: R1 = 3(P2 − P1), R4 = 3(P4 − P3), lecture 9.1.2.
Mat4 HermiteFromBezierMatrix();
// M_B = M_HB · M_H for G_B = (P1, P2, P3, P4): the Bernstein polynomials.
Mat4 BezierBasisMatrix();
// M_BS of the uniform cubic B-spline, segment G_BS = (P_{i−3}, …, P_i), lecture 9.1.3.
Mat4 UniformBSplineBasisMatrix();

// Q(t) = G · M · T for a D x 4 geometry matrix, with its k-th derivative (k = 0..3).
template <int D>
Point<D> EvaluateCubicMatrixForm(const Eigen::Matrix<double, D, 4>& g, const Mat4& m, double t,
                                 int derivative = 0) {
  Vec4 tv;
  switch (derivative) {
    case 0: tv = Vec4(t * t * t, t * t, t, 1.0); break;
    case 1: tv = Vec4(3.0 * t * t, 2.0 * t, 1.0, 0.0); break;
    case 2: tv = Vec4(6.0 * t, 2.0, 0.0, 0.0); break;
    case 3: tv = Vec4(6.0, 0.0, 0.0, 0.0); break;
    default: tv = Vec4::Zero(); break;
  }
  return g * (m * tv);
}

}  // namespace gestalt
