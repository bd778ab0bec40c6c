// A double with a bound on its distance from the exact value of the expression that produced
// it: each sum carries its two-sum residual, each product its fma residual and the propagated
// bounds of its factors (a running forward error analysis, as a dynamic filter). The sign of
// the exact value is known when the value is farther from zero than the bound, and the exact
// value is the double itself when the bound is zero (the axis-aligned and dyadic inputs that
// make most degenerate predicates). The middle stage of the exact predicates
// (exact_predicates.h, kernel/csg/fast/predicates.cpp), between a static filter and exact
// arithmetic.
#pragma once

#include <cmath>
#include <limits>

namespace gestalt::internal {

struct BoundedDouble {
  double v = 0.0;
  double err = 0.0;  // |exact - v| <= err; infinity: nothing known
  BoundedDouble() = default;
  BoundedDouble(double value) : v(value) {}  // NOLINT(google-explicit-constructor): inputs are exact
  BoundedDouble(double value, double bound) : v(value), err(bound) {}
};

namespace bounded_detail {
constexpr double kUp = 1.0 + 8.0 * 1.1102230246251565e-16;  // covers the rounding of the bound's own sums
constexpr double kInf = std::numeric_limits<double>::infinity();
// An upper bound of x * y for x, y >= 0 (zero only when a factor is zero, also on underflow).
inline double MulUp(double x, double y) {
  if (x == 0.0 || y == 0.0) return 0.0;
  return x * y * kUp + std::numeric_limits<double>::denorm_min();
}
// Results this small or not finite: the residual tests do not see what underflow loses.
inline bool Unreliable(double r) { return !std::isfinite(r) || (r != 0.0 && std::abs(r) < 1e-280); }
}  // namespace bounded_detail

inline BoundedDouble operator+(BoundedDouble a, BoundedDouble b) {
  using namespace bounded_detail;
  const double r = a.v + b.v;
  if (Unreliable(r)) return {r, kInf};
  const double bv = r - a.v, av = r - bv;
  const double tail = (a.v - av) + (b.v - bv);
  const double err = a.err + b.err + std::abs(tail);
  return {r, err == 0.0 ? 0.0 : err * kUp};
}
inline BoundedDouble operator-(BoundedDouble a, BoundedDouble b) { return a + BoundedDouble(-b.v, b.err); }
inline BoundedDouble operator*(BoundedDouble a, BoundedDouble b) {
  using namespace bounded_detail;
  const double r = a.v * b.v;
  if (Unreliable(r) || (r == 0.0 && a.v != 0.0 && b.v != 0.0)) return {r, kInf};
  const double tail = std::fma(a.v, b.v, -r);
  const double err = MulUp(std::abs(a.v), b.err) + MulUp(std::abs(b.v), a.err) + MulUp(a.err, b.err) + std::abs(tail);
  return {r, err == 0.0 ? 0.0 : err * kUp};
}

// Whether the sign of the exact value is known (then it is the sign of v).
inline bool SignKnown(const BoundedDouble& a) { return a.err == 0.0 || std::abs(a.v) > a.err; }

}  // namespace gestalt::internal
