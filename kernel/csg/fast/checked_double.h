// A double that knows whether it is the exact value of the expression that produced it: each
// sum is checked by its two-sum residual, each product by its fma residual. Decides exactly
// the axis-aligned and dyadic cases that make most degenerate predicates (predicates.cpp),
// and whether a transformed point kept its exact position (solid.cpp).
#pragma once

#include <cmath>

namespace gestalt::internal {

struct CheckedDouble {
  double v = 0.0;
  bool exact = true;
  CheckedDouble() = default;
  CheckedDouble(double value) : v(value) {}  // NOLINT(google-explicit-constructor): inputs are exact
  CheckedDouble(double value, bool e) : v(value), exact(e) {}
};

namespace checked_detail {
// Underflow loses bits that the residual tests cannot see: results that small are not trusted.
inline bool Tiny(double r) { return r != 0.0 && std::abs(r) < 1e-280; }
}  // namespace checked_detail

inline CheckedDouble operator+(CheckedDouble a, CheckedDouble b) {
  const double r = a.v + b.v;
  const double bv = r - a.v, av = r - bv;
  const double tail = (a.v - av) + (b.v - bv);
  return {r, a.exact && b.exact && tail == 0.0 && std::isfinite(r) && !checked_detail::Tiny(r)};
}
inline CheckedDouble operator-(CheckedDouble a, CheckedDouble b) { return a + CheckedDouble(-b.v, b.exact); }
inline CheckedDouble operator*(CheckedDouble a, CheckedDouble b) {
  const double r = a.v * b.v;
  const bool zeroOk = r != 0.0 || a.v == 0.0 || b.v == 0.0;
  return {r, a.exact && b.exact && std::fma(a.v, b.v, -r) == 0.0 && std::isfinite(r) && !checked_detail::Tiny(r) && zeroOk};
}

}  // namespace gestalt::internal
