#include "kernel/curve/interpolate.h"

#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

template <int D>
void CheckPoints(const std::vector<Point<D>>& q, const char* where) {
  if (q.size() < 2) {
    throw InvalidInput(std::string(where) + ": need at least 2 points, got " + std::to_string(q.size()));
  }
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!q[i].allFinite()) throw InvalidInput(std::string(where) + ": point " + std::to_string(i) + " is not finite");
  }
}

}  // namespace

template <int D>
PiecewiseBezier<D> InterpolateC1Bezier(const std::vector<Point<D>>& q) {
  CheckPoints<D>(q, "InterpolateC1Bezier");
  const std::size_t l = q.size();
  std::vector<Bezier<D>> segs;
  std::vector<double> breaks;
  if (l == 2) {
    const Point<D> d = q[1] - q[0];
    segs.push_back(Bezier<D>({q[0], q[0] + d / 3.0, q[0] + 2.0 * d / 3.0, q[1]}));
    return PiecewiseBezier<D>(std::move(segs), {0.0, 1.0});
  }
  // Inner tangent points at each interior Q_i (0-based i = 1..l−2), lecture 9.1.2:
  // after = Q_i + (Q_{i+1} − Q_{i−1})/6, before = Q_i − (Q_{i+1} − Q_{i−1})/6. Equal and opposite
  // offsets make the joins C¹ (segment lengths in the parameter are all 1).
  std::vector<Point<D>> before(l), after(l);
  for (std::size_t i = 1; i + 1 < l; ++i) {
    const Point<D> t = (q[i + 1] - q[i - 1]) / 6.0;
    after[i] = q[i] + t;
    before[i] = q[i] - t;
  }
  after[0] = 0.5 * (q[0] + before[1]);
  before[l - 1] = 0.5 * (after[l - 2] + q[l - 1]);
  for (std::size_t i = 0; i + 1 < l; ++i) {
    segs.push_back(Bezier<D>({q[i], after[i], before[i + 1], q[i + 1]}));
    breaks.push_back(static_cast<double>(i));
  }
  breaks.push_back(static_cast<double>(l - 1));
  return PiecewiseBezier<D>(std::move(segs), std::move(breaks));
}

template <int D>
PiecewiseBezier<D> InterpolateCubicSpline(const std::vector<Point<D>>& q, const CubicSplineOptions<D>& options) {
  CheckPoints<D>(q, "InterpolateCubicSpline");
  const bool clamped = options.end == SplineEnd::kClamped;
  if (clamped && (!options.startTangent || !options.endTangent)) {
    throw InvalidInput("InterpolateCubicSpline: clamped ends need startTangent and endTangent");
  }
  if (clamped && (!options.startTangent->allFinite() || !options.endTangent->allFinite())) {
    throw InvalidInput("InterpolateCubicSpline: clamped end tangents must be finite");
  }
  const std::size_t l = q.size();
  const std::size_t n = l - 1;  // number of segments
  std::vector<double> u(l, 0.0), h(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (q[i + 1] - q[i]).norm();
    switch (options.parameters) {
      case SplineParameters::kUniform: h[i] = 1.0; break;
      case SplineParameters::kChordLength: h[i] = d; break;
      case SplineParameters::kCentripetal: h[i] = std::sqrt(d); break;
    }
    if (!(h[i] > 0.0)) {
      throw InvalidInput("InterpolateCubicSpline: points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                         " coincide (their parameter interval would be empty)");
    }
    u[i + 1] = u[i] + h[i];
  }
  // Moments M_i = S''(u_i) (the second derivatives at the points) solve, for interior i,
  //   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (s_i − s_{i−1}),
  // s_i = (Q_{i+1} − Q_i) / h_i; natural ends: M_0 = M_n = 0; clamped ends:
  //   2 h_0 M_0 + h_0 M_1 = 6 (s_0 − T_0),  h_{n−1} M_{n−1} + 2 h_{n−1} M_n = 6 (T_n − s_{n−1}).
  // Strictly diagonally dominant tridiagonal: the Thomas algorithm needs no pivoting.
  std::vector<Point<D>> s(n);
  for (std::size_t i = 0; i < n; ++i) s[i] = (q[i + 1] - q[i]) / h[i];
  std::vector<double> sub(l, 0.0), diag(l, 1.0), sup(l, 0.0);
  std::vector<Point<D>> rhs(l, Point<D>::Zero());
  for (std::size_t i = 1; i < n; ++i) {
    sub[i] = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    sup[i] = h[i];
    rhs[i] = 6.0 * (s[i] - s[i - 1]);
  }
  if (clamped) {
    diag[0] = 2.0 * h[0];
    sup[0] = h[0];
    rhs[0] = 6.0 * (s[0] - *options.startTangent);
    sub[n] = h[n - 1];
    diag[n] = 2.0 * h[n - 1];
    rhs[n] = 6.0 * (*options.endTangent - s[n - 1]);
  }
  for (std::size_t i = 1; i < l; ++i) {
    const double m = sub[i] / diag[i - 1];
    diag[i] -= m * sup[i - 1];
    rhs[i] -= m * rhs[i - 1];
  }
  std::vector<Point<D>> mom(l);
  mom[n] = rhs[n] / diag[n];
  for (std::size_t i = n; i-- > 0;) mom[i] = (rhs[i] - sup[i] * mom[i + 1]) / diag[i];
  // Each segment as a Hermite cubic turned Bézier: S'(u_i) = s_i − h_i (2 M_i + M_{i+1}) / 6,
  // S'(u_{i+1}) = s_i + h_i (M_i + 2 M_{i+1}) / 6; inner points Q_i + h S'/3, Q_{i+1} − h S'/3.
  std::vector<Bezier<D>> segs;
  for (std::size_t i = 0; i < n; ++i) {
    const Point<D> d0 = s[i] - h[i] * (2.0 * mom[i] + mom[i + 1]) / 6.0;
    const Point<D> d1 = s[i] + h[i] * (mom[i] + 2.0 * mom[i + 1]) / 6.0;
    segs.push_back(Bezier<D>({q[i], q[i] + h[i] * d0 / 3.0, q[i + 1] - h[i] * d1 / 3.0, q[i + 1]}));
  }
  return PiecewiseBezier<D>(std::move(segs), std::move(u));
}

template PiecewiseBezier<2> InterpolateC1Bezier(const std::vector<Point<2>>&);
template PiecewiseBezier<3> InterpolateC1Bezier(const std::vector<Point<3>>&);
template PiecewiseBezier<2> InterpolateCubicSpline(const std::vector<Point<2>>&, const CubicSplineOptions<2>&);
template PiecewiseBezier<3> InterpolateCubicSpline(const std::vector<Point<3>>&, const CubicSplineOptions<3>&);

}  // namespace gestalt
