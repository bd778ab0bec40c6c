#include "kernel/curve/power_basis.h"

#include <cmath>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

// Binomial coefficients C(n, k) as doubles; exact up to n = 56 or so (all we need).
double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  k = std::min(k, n - k);
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return std::round(c);
}

}  // namespace

template <int D>
Point<D> PowerCurve<D>::Evaluate(double t) const {
  if (coefficients.empty()) throw InvalidInput("PowerCurve::Evaluate: no coefficients");
  Point<D> r = coefficients.back();
  for (int j = Degree() - 1; j >= 0; --j) r = r * t + coefficients[j];
  return r;
}

template <int D>
PowerCurve<D> ToPowerBasis(const Bezier<D>& curve) {
  const int n = curve.Degree();
  const auto& p = curve.ControlPoints();
  PowerCurve<D> out;
  out.coefficients.assign(static_cast<std::size_t>(n) + 1, Point<D>::Zero());
  for (int j = 0; j <= n; ++j) {
    Point<D> sum = Point<D>::Zero();
    for (int i = 0; i <= j; ++i) sum += (((j - i) % 2) ? -1.0 : 1.0) * Binomial(j, i) * p[i];
    out.coefficients[j] = Binomial(n, j) * sum;
  }
  return out;
}

template <int D>
Bezier<D> FromPowerBasis(const PowerCurve<D>& curve) {
  if (curve.coefficients.empty()) throw InvalidInput("FromPowerBasis: no coefficients");
  const int n = curve.Degree();
  std::vector<Point<D>> p(static_cast<std::size_t>(n) + 1, Point<D>::Zero());
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= i; ++j) p[i] += (Binomial(i, j) / Binomial(n, j)) * curve.coefficients[j];
  }
  return Bezier<D>(std::move(p));
}

template struct PowerCurve<1>;
template struct PowerCurve<2>;
template struct PowerCurve<3>;
template PowerCurve<1> ToPowerBasis(const Bezier<1>&);
template PowerCurve<2> ToPowerBasis(const Bezier<2>&);
template PowerCurve<3> ToPowerBasis(const Bezier<3>&);
template Bezier<1> FromPowerBasis(const PowerCurve<1>&);
template Bezier<2> FromPowerBasis(const PowerCurve<2>&);
template Bezier<3> FromPowerBasis(const PowerCurve<3>&);

}  // namespace gestalt
