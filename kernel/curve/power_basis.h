// The power (monomial) basis Q(t) = Σ a_j t^j, and conversions to and from Bézier form.
// Horner evaluation is cheap but loses digits as the degree grows (the Bézier coefficients'
// alternating binomial sums cancel); tests/hard/curve_power_basis_test.cpp measures where.
#pragma once

#include <vector>

#include "kernel/curve/bezier.h"
#include "kernel/curve/point.h"

namespace gestalt {

template <int D>
struct PowerCurve {
  std::vector<Point<D>> coefficients;  // a_0, a_1, …, a_n (a_j multiplies t^j)

  int Degree() const { return static_cast<int>(coefficients.size()) - 1; }
  // Horner: ((a_n t + a_{n−1}) t + …) t + a_0.
  Point<D> Evaluate(double t) const;
};

// a_j = C(n,j) Σ_{i<=j} (−1)^{j−i} C(j,i) P_i (the rows of the basis matrix M_B for n = 3).
template <int D>
PowerCurve<D> ToPowerBasis(const Bezier<D>& curve);
// P_i = Σ_{j<=i} C(i,j)/C(n,j) a_j. Throws InvalidInput on no coefficients.
template <int D>
Bezier<D> FromPowerBasis(const PowerCurve<D>& curve);

}  // namespace gestalt
