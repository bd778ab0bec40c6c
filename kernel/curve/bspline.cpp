#include "kernel/curve/bspline.h"

#include <algorithm>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/knot_vector.h"

namespace gestalt {

template <int D>
BSpline<D>::BSpline(int degree, std::vector<P> points, std::vector<double> knots)
    : degree_(degree), points_(std::move(points)), knots_(std::move(knots)) {
  if (points_.empty()) throw InvalidInput("BSpline: the control polygon is empty (need at least one point)");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) throw InvalidInput("BSpline: control point " + std::to_string(i) + " is not finite");
  }
  CheckKnotVector(knots_, degree_, points_.size(), "BSpline");
}

template <int D>
BSpline<D> BSpline<D>::Clamped(int degree, std::vector<P> points) {
  if (degree < 0 || points.size() < static_cast<std::size_t>(degree) + 1) {
    throw InvalidInput("BSpline::Clamped: degree " + std::to_string(degree) + " needs at least " +
                       std::to_string(degree + 1) + " control points, got " + std::to_string(points.size()));
  }
  std::vector<double> knots = ClampedKnots(points.size(), degree);
  return BSpline(degree, std::move(points), std::move(knots));
}

template <int D>
BSpline<D> BSpline<D>::Periodic(int degree, std::vector<P> points) {
  if (degree < 1 || points.size() < static_cast<std::size_t>(degree) + 1) {
    throw InvalidInput("BSpline::Periodic: degree >= 1 and at least degree+1 points needed, got degree " +
                       std::to_string(degree) + " and " + std::to_string(points.size()) + " points");
  }
  for (int i = 0; i < degree; ++i) points.push_back(points[static_cast<std::size_t>(i)]);
  std::vector<double> knots(points.size() + static_cast<std::size_t>(degree) + 1);
  for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = static_cast<double>(i) - degree;
  return BSpline(degree, std::move(points), std::move(knots));
}

template <int D>
std::pair<double, double> BSpline<D>::Domain() const {
  return {knots_[degree_], knots_[points_.size()]};
}

template <int D>
std::vector<double> BSpline<D>::Breakpoints() const {
  const auto [a, b] = Domain();
  std::vector<double> out;
  for (double k : knots_) {
    if (k >= a && k <= b && (out.empty() || k != out.back())) out.push_back(k);
  }
  return out;
}

template <int D>
typename BSpline<D>::P BSpline<D>::Evaluate(double u) const {
  // de Boor: d_j = P_{k−p+j}; for r = 1..p, j = p..r:
  // α = (u − U_{k−p+j}) / (U_{k+1+j−r} − U_{k−p+j}), d_j = (1 − α) d_{j−1} + α d_j.
  // Every denominator spans [U_k, U_{k+1}] of a non-empty span, so none is zero.
  const int p = degree_;
  const int k = FindSpan(knots_, p, u);
  std::vector<P> d(static_cast<std::size_t>(p) + 1);
  for (int j = 0; j <= p; ++j) d[j] = points_[k - p + j];
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const double lo = knots_[k - p + j], hi = knots_[k + 1 + j - r];
      const double a = (u - lo) / (hi - lo);
      d[j] = (1.0 - a) * d[j - 1] + a * d[j];
    }
  }
  return d[p];
}

template <int D>
BSpline<D> BSpline<D>::DerivativeCurve() const {
  const int p = degree_;
  if (p == 0) {
    return BSpline(Unchecked{}, 0, std::vector<P>(points_.size(), P::Zero()), knots_);
  }
  std::vector<P> q(points_.size() - 1);
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double h = knots_[i + p + 1] - knots_[i + 1];
    q[i] = h > 0.0 ? P(p * (points_[i + 1] - points_[i]) / h) : P::Zero();
  }
  std::vector<double> k(knots_.begin() + 1, knots_.end() - 1);
  // Degree p−1 with knots that may repeat p+1 times where the curve is discontinuous: the
  // zero-length spans carry zero points and are never selected by FindSpan.
  return BSpline(Unchecked{}, p - 1, std::move(q), std::move(k));
}

template <int D>
typename BSpline<D>::P BSpline<D>::Derivative(double u, int k) const {
  if (k < 0) throw InvalidInput("BSpline::Derivative: order must be >= 0");
  if (k > degree_) {
    FindSpan(knots_, degree_, u);  // still refuse a parameter outside the domain
    return P::Zero();
  }
  BSpline c = *this;
  for (int i = 0; i < k; ++i) c = c.DerivativeCurve();
  return c.Evaluate(u);
}

template <int D>
BSpline<D> BSpline<D>::InsertKnot(double u, int times) const {
  if (times < 0) throw InvalidInput("BSpline::InsertKnot: times must be >= 0");
  const auto [a, b] = Domain();
  if (!(u >= a && u <= b)) {
    throw InvalidInput("BSpline::InsertKnot: u = " + std::to_string(u) + " is outside the domain [" +
                       std::to_string(a) + ", " + std::to_string(b) + "]");
  }
  const int p = degree_;
  if (KnotMultiplicity(knots_, u) + times > p + 1) {
    throw InvalidInput("BSpline::InsertKnot: u = " + std::to_string(u) + " would get multiplicity above p+1 = " +
                       std::to_string(p + 1));
  }
  // Boehm's insertion in its global form: Q_i = α_i P_i + (1 − α_i) P_{i−1}, i = 0..n+1, with
  // α_i = (u − U_i)/(U_{i+p} − U_i) clamped to [0, 1] (1 where U_{i+p} <= u, 0 where U_i >= u).
  // It equals the local form of Piegl & Tiller (5.15) for any span containing u, so the end of
  // an unclamped domain needs no special case. Convex combinations: no digits lost.
  std::vector<P> pts = points_;
  std::vector<double> kn = knots_;
  for (int t = 0; t < times; ++t) {
    const std::size_t n1 = pts.size();  // n + 1
    std::vector<P> q(n1 + 1);
    for (std::size_t i = 0; i <= n1; ++i) {
      double alpha;
      if (kn[i] >= u) alpha = 0.0;
      else if (kn[i + p] <= u) alpha = 1.0;
      else alpha = (u - kn[i]) / (kn[i + p] - kn[i]);
      const P pi = i < n1 ? pts[i] : P::Zero();
      const P pm = i > 0 ? pts[i - 1] : P::Zero();
      q[i] = (alpha == 1.0) ? pi : (alpha == 0.0) ? pm : P(alpha * pi + (1.0 - alpha) * pm);
    }
    kn.insert(std::upper_bound(kn.begin(), kn.end(), u), u);
    pts = std::move(q);
  }
  return BSpline(Unchecked{}, p, std::move(pts), std::move(kn));
}

template <int D>
std::vector<typename BSpline<D>::Piece> BSpline<D>::BezierPieces() const {
  // Raise every breakpoint (domain ends included) to multiplicity p; then span k's Bézier
  // points are P_{k−p} … P_k, since U_{k−p+1..k} = U_k and U_{k+1..k+p} = U_{k+1}.
  const int p = degree_;
  BSpline c = *this;
  for (double v : Breakpoints()) {
    const int s = KnotMultiplicity(c.knots_, v);
    if (s < p) c = c.InsertKnot(v, p - s);
  }
  std::vector<Piece> out;
  const int n = static_cast<int>(c.points_.size()) - 1;
  for (int k = p; k <= n; ++k) {
    if (!(c.knots_[k] < c.knots_[k + 1])) continue;
    std::vector<P> seg(c.points_.begin() + (k - p), c.points_.begin() + k + 1);
    out.push_back({Bezier<D>(std::move(seg)), c.knots_[k], c.knots_[k + 1]});
  }
  return out;
}

template <int D>
Bounds<D> BSpline<D>::ControlBounds() const {
  Bounds<D> b;
  for (const P& p : points_) b.Add(p);
  return b;
}

template class BSpline<1>;
template class BSpline<2>;
template class BSpline<3>;
template class BSpline<4>;

}  // namespace gestalt
