// Adaptive Gauss–Legendre quadrature with an error estimate (for arc length).
#pragma once

#include <functional>

namespace gestalt::internal {

struct Quadrature {
  double value = 0.0;
  double errorEstimate = 0.0;  // Σ over accepted intervals of |G(a,b) − G(a,m) − G(m,b)|
  int intervals = 0;
};

// ∫_a^b f by 10-point Gauss–Legendre, halving each interval until the one-level estimate
// |G(a,b) − (G(a,m) + G(m,b))| is below its share of absTol (or maxDepth is reached).
// The value returned is the finer sum; the estimate is pessimistic for smooth f (the finer
// rule is far more accurate than the difference of the two levels).
Quadrature IntegrateAdaptive(const std::function<double(double)>& f, double a, double b, double absTol,
                             int maxDepth);

}  // namespace gestalt::internal
