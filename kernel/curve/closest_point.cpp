#include "kernel/curve/closest_point.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/curve/internal/rational_bezier.h"

namespace gestalt {
namespace {

template <int D>
using Eval = std::function<Point<D>(double, int)>;  // (u, derivative order)

template <int D>
void Consider(ClosestPointResult<D>& best, const Eval<D>& c, const Point<D>& q, double u) {
  const Point<D> p = c(u, 0);
  const double d = (p - q).norm();
  if (d < best.distance) best = {u, p, d};
}

// Safeguarded Newton (Numerical Recipes' rtsafe idea) on g(u) = (C − q)·C' in [lo, hi].
template <int D>
void Refine(ClosestPointResult<D>& best, const Eval<D>& c, const Point<D>& q, double lo, double hi, double u) {
  auto g = [&](double t, double* dg) {
    const Point<D> e = c(t, 0) - q, d1 = c(t, 1), d2 = c(t, 2);
    if (dg) *dg = d1.squaredNorm() + e.dot(d2);
    return e.dot(d1);
  };
  const double glo = g(lo, nullptr), ghi = g(hi, nullptr);
  if (!(glo < 0.0 && ghi > 0.0)) {
    // No sign change from − to +: the distance has no interior minimum we can bracket here;
    // the ends (and the sample) are the candidates.
    Consider(best, c, q, lo);
    Consider(best, c, q, hi);
    return;
  }
  for (int it = 0; it < 100; ++it) {
    double dg = 0.0;
    const double gu = g(u, &dg);
    if (gu == 0.0) break;
    if (gu < 0.0) lo = u; else hi = u;
    double next = (dg > 0.0) ? u - gu / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - u) <= 4e-16 * std::max(1.0, std::abs(u)) || !(hi > lo);
    u = next;
    if (done) break;
  }
  Consider(best, c, q, u);
}

// Sample each span [a, b] at `samples`+1 points, refine around every sampled local minimum.
template <int D>
ClosestPointResult<D> Search(const Eval<D>& c, const std::vector<double>& breaks, int samples, const Point<D>& q) {
  if (!q.allFinite()) throw InvalidInput("ClosestPoint: the query point is not finite");
  ClosestPointResult<D> best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double a = breaks[s], b = breaks[s + 1];
    std::vector<double> t(static_cast<std::size_t>(samples) + 1), d(t.size());
    for (int i = 0; i <= samples; ++i) {
      t[i] = (i == samples) ? b : a + (b - a) * i / samples;
      d[i] = (c(t[i], 0) - q).squaredNorm();
    }
    for (int i = 0; i <= samples; ++i) {
      const bool leftOk = i == 0 || d[i] <= d[i - 1];
      const bool rightOk = i == samples || d[i] <= d[i + 1];
      if (!(leftOk && rightOk)) continue;
      Consider(best, c, q, t[i]);
      Refine(best, c, q, t[std::max(i - 1, 0)], t[std::min(i + 1, samples)], t[i]);
    }
  }
  return best;
}

int SamplesFor(int degree) { return std::max(8, 4 * (degree + 1)); }

}  // namespace

template <int D>
ClosestPointResult<D> ClosestPoint(const Bezier<D>& curve, const Point<D>& q) {
  const Bezier<D> d1 = curve.Hodograph(), d2 = d1.Hodograph();
  const Eval<D> c = [&](double u, int k) { return k == 0 ? curve.Evaluate(u) : k == 1 ? d1.Evaluate(u) : d2.Evaluate(u); };
  return Search<D>(c, {0.0, 1.0}, SamplesFor(curve.Degree()), q);
}

template <int D>
ClosestPointResult<D> ClosestPoint(const PiecewiseBezier<D>& curve, const Point<D>& q) {
  ClosestPointResult<D> best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < curve.SegmentCount(); ++i) {
    ClosestPointResult<D> r = ClosestPoint(curve.Segments()[i], q);
    if (r.distance < best.distance) {
      const double a = curve.Breaks()[i], b = curve.Breaks()[i + 1];
      best = {a + (b - a) * r.parameter, r.point, r.distance};
    }
  }
  return best;
}

template <int D>
ClosestPointResult<D> ClosestPoint(const BSpline<D>& curve, const Point<D>& q) {
  ClosestPointResult<D> best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& piece : curve.BezierPieces()) {
    ClosestPointResult<D> r = ClosestPoint(piece.bezier, q);
    if (r.distance < best.distance) best = {piece.u0 + (piece.u1 - piece.u0) * r.parameter, r.point, r.distance};
  }
  return best;
}

template <int D>
ClosestPointResult<D> ClosestPoint(const Nurbs<D>& curve, const Point<D>& q) {
  ClosestPointResult<D> best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const auto& piece : curve.BezierPieces()) {
    const internal::RationalBezierJet<D> jet(piece.homogeneous);
    const Eval<D> c = [&](double t, int k) { return jet.Evaluate(t, k); };
    ClosestPointResult<D> r = Search<D>(c, {0.0, 1.0}, SamplesFor(curve.Degree()), q);
    if (r.distance < best.distance) best = {piece.u0 + (piece.u1 - piece.u0) * r.parameter, r.point, r.distance};
  }
  return best;
}

#define GESTALT_CURVE_CLOSEST(D)                                                                 \
  template ClosestPointResult<D> ClosestPoint(const Bezier<D>&, const Point<D>&);                \
  template ClosestPointResult<D> ClosestPoint(const PiecewiseBezier<D>&, const Point<D>&);       \
  template ClosestPointResult<D> ClosestPoint(const BSpline<D>&, const Point<D>&);               \
  template ClosestPointResult<D> ClosestPoint(const Nurbs<D>&, const Point<D>&);
GESTALT_CURVE_CLOSEST(2)
GESTALT_CURVE_CLOSEST(3)
#undef GESTALT_CURVE_CLOSEST

}  // namespace gestalt
