#include "kernel/curve/knot_vector.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

void CheckKnotVector(const std::vector<double>& knots, int degree, std::size_t numControl,
                     const char* where) {
  const std::string w(where);
  if (degree < 0) throw InvalidInput(w + ": degree must be >= 0, got " + std::to_string(degree));
  if (numControl < static_cast<std::size_t>(degree) + 1) {
    throw InvalidInput(w + ": degree " + std::to_string(degree) + " needs at least " +
                       std::to_string(degree + 1) + " control points, got " + std::to_string(numControl));
  }
  const std::size_t expected = numControl + static_cast<std::size_t>(degree) + 1;
  if (knots.size() != expected) {
    throw InvalidInput(w + ": wrong knot count: " + std::to_string(numControl) +
                       " control points of degree " + std::to_string(degree) + " need " +
                       std::to_string(expected) + " knots, got " + std::to_string(knots.size()));
  }
  int run = 1;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) throw InvalidInput(w + ": knot " + std::to_string(i) + " is not finite");
    if (i == 0) continue;
    if (knots[i] < knots[i - 1]) {
      throw InvalidInput(w + ": knot vector is not non-decreasing: knot " + std::to_string(i) + " (" +
                         std::to_string(knots[i]) + ") is less than knot " + std::to_string(i - 1) + " (" +
                         std::to_string(knots[i - 1]) + ")");
    }
    run = (knots[i] == knots[i - 1]) ? run + 1 : 1;
    if (run > degree + 1) {
      throw InvalidInput(w + ": knot " + std::to_string(i) + " (" + std::to_string(knots[i]) +
                         ") is repeated more than degree+1 = " + std::to_string(degree + 1) + " times");
    }
  }
  if (!(knots[degree] < knots[numControl])) {
    throw InvalidInput(w + ": empty domain: knot " + std::to_string(degree) + " equals knot " +
                       std::to_string(numControl));
  }
}

int FindSpan(const std::vector<double>& knots, int degree, double u) {
  const int n = static_cast<int>(knots.size()) - degree - 2;
  const double lo = knots[degree], hi = knots[n + 1];
  if (!(u >= lo && u <= hi)) {
    throw InvalidInput("B-spline parameter " + std::to_string(u) + " is outside the domain [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (u == hi) {
    int k = n;
    while (knots[k] == knots[k + 1]) --k;  // the domain is non-empty, so this stops at >= p
    return k;
  }
  // Largest k with U_k <= u; it is < n+1 because u < U_{n+1}, and >= p because u >= U_p.
  const auto it = std::upper_bound(knots.begin() + degree, knots.begin() + n + 1, u);
  return static_cast<int>(it - knots.begin()) - 1;
}

std::vector<double> BasisFunctions(const std::vector<double>& knots, int degree, int span, double u) {
  // Cox–de Boor in triangular form (Piegl & Tiller A2.2): only the p+1 functions that can be
  // non-zero in span k, every denominator U_{k+1+r−j}… − U_{k+1−j}… >= U_{k+1} − U_k > 0.
  const int p = degree;
  std::vector<double> n(static_cast<std::size_t>(p) + 1, 0.0), left(n.size()), right(n.size());
  n[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = n[r] / (right[r + 1] + left[j - r]);
      n[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    n[j] = saved;
  }
  return n;
}

double BasisFunction(const std::vector<double>& knots, int degree, int i, double u) {
  // The lecture's recursion B_{i,k} = (t − t_i)/(t_{i+k−1} − t_i) B_{i,k−1} + … (order k =
  // degree + 1); the order-1 functions follow FindSpan so exactly one is 1 in the domain.
  const int span = FindSpan(knots, degree, u);
  const int m = static_cast<int>(knots.size());
  std::vector<double> b(static_cast<std::size_t>(m - 1), 0.0);
  b[span] = 1.0;
  for (int p = 1; p <= degree; ++p) {
    for (int j = 0; j + p + 1 < m; ++j) {
      const double d1 = knots[j + p] - knots[j], d2 = knots[j + p + 1] - knots[j + 1];
      const double a = d1 > 0.0 ? (u - knots[j]) / d1 * b[j] : 0.0;
      const double c = d2 > 0.0 ? (knots[j + p + 1] - u) / d2 * b[j + 1] : 0.0;
      b[j] = a + c;
    }
  }
  return (i >= 0 && i < m - degree - 1) ? b[i] : 0.0;
}

int KnotMultiplicity(const std::vector<double>& knots, double u) {
  return static_cast<int>(std::count(knots.begin(), knots.end(), u));
}

std::vector<double> ClampedKnots(std::size_t numControl, int degree, double a, double b) {
  if (degree < 0 || numControl < static_cast<std::size_t>(degree) + 1 || !(a < b)) {
    throw InvalidInput("ClampedKnots: need degree >= 0, at least degree+1 control points and a < b");
  }
  const int n = static_cast<int>(numControl) - 1;
  const int spans = n - degree + 1;
  std::vector<double> u;
  for (int i = 0; i <= degree; ++i) u.push_back(a);
  for (int i = 1; i < spans; ++i) u.push_back(a + (b - a) * i / spans);
  for (int i = 0; i <= degree; ++i) u.push_back(b);
  return u;
}

std::vector<double> UniformKnots(std::size_t numControl, int degree) {
  if (degree < 0 || numControl < static_cast<std::size_t>(degree) + 1) {
    throw InvalidInput("UniformKnots: need degree >= 0 and at least degree+1 control points");
  }
  std::vector<double> u(numControl + static_cast<std::size_t>(degree) + 1);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<double>(i);
  return u;
}

}  // namespace gestalt
