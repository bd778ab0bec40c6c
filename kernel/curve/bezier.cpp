#include "kernel/curve/bezier.h"

#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

double Bernstein(int i, int n, double t) {
  if (n < 0 || i < 0 || i > n) return 0.0;
  return BernsteinBasis(n, t)[static_cast<std::size_t>(i)];
}

std::vector<double> BernsteinBasis(int n, double t) {
  if (n < 0) throw InvalidInput("BernsteinBasis: degree must be >= 0, got " + std::to_string(n));
  // Lecture 9.1.2: B_{0,0} = 1; B_{i,k} = (1−t) B_{i,k−1} + t B_{i−1,k−1}, built in place from
  // the top index down so each step reads the previous degree's values.
  std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
  b[0] = 1.0;
  const double s = 1.0 - t;
  for (int k = 1; k <= n; ++k) {
    for (int i = k; i >= 1; --i) b[i] = s * b[i] + t * b[i - 1];
    b[0] *= s;
  }
  return b;
}

template <int D>
Bezier<D>::Bezier(std::vector<P> points) : points_(std::move(points)) {
  if (points_.empty()) throw InvalidInput("Bezier: the control polygon is empty (need at least one point)");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw InvalidInput("Bezier: control point " + std::to_string(i) + " is not finite");
    }
  }
}

template <int D>
typename Bezier<D>::P Bezier<D>::Evaluate(double t) const {
  // de Casteljau (lecture 9.1.4): P_i^r = (1−t) P_i^{r−1} + t P_{i+1}^{r−1}; Q(t) = P_0^n.
  // Convex combinations only, so the rounding error is O(n·u) times the polygon's size for
  // t in [0,1], at any degree (the power basis loses ~2ⁿ·u there; tests/hard measure it).
  std::vector<P> q = points_;
  const double s = 1.0 - t;
  for (std::size_t r = 1; r < q.size(); ++r) {
    for (std::size_t i = 0; i + r < q.size(); ++i) q[i] = s * q[i] + t * q[i + 1];
  }
  return q[0];
}

template <int D>
typename Bezier<D>::P Bezier<D>::EvaluateBernstein(double t) const {
  const std::vector<double> b = BernsteinBasis(Degree(), t);
  P sum = P::Zero();
  for (std::size_t i = 0; i < points_.size(); ++i) sum += b[i] * points_[i];
  return sum;
}

template <int D>
Bezier<D> Bezier<D>::Hodograph() const {
  const int n = Degree();
  if (n == 0) return Bezier(std::vector<P>{P::Zero()});
  std::vector<P> d(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) d[i] = static_cast<double>(n) * (points_[i + 1] - points_[i]);
  return Bezier(std::move(d));
}

template <int D>
typename Bezier<D>::P Bezier<D>::Derivative(double t, int k) const {
  if (k < 0) throw InvalidInput("Bezier::Derivative: order must be >= 0");
  if (k > Degree()) return P::Zero();
  Bezier c = *this;
  for (int i = 0; i < k; ++i) c = c.Hodograph();
  return c.Evaluate(t);
}

template <int D>
std::pair<Bezier<D>, Bezier<D>> Bezier<D>::Split(double t) const {
  // The intermediate points of de Casteljau are the two halves' polygons (lecture 9.1.4,
  // example 9.6): left P_i^L = P_0^i, right P_i^R = P_i^{n−i}.
  const std::size_t m = points_.size();
  std::vector<P> q = points_;
  std::vector<P> left(m), right(m);
  left[0] = q[0];
  right[m - 1] = q[m - 1];
  const double s = 1.0 - t;
  for (std::size_t r = 1; r < m; ++r) {
    for (std::size_t i = 0; i + r < m; ++i) q[i] = s * q[i] + t * q[i + 1];
    left[r] = q[0];
    right[m - 1 - r] = q[m - 1 - r];
  }
  return {Bezier(std::move(left)), Bezier(std::move(right))};
}

template <int D>
Bezier<D> Bezier<D>::Segment(double a, double b) const {
  if (a == b) return Bezier(std::vector<P>(points_.size(), Evaluate(a)));
  if (a > b) return Segment(b, a).Reversed();
  // [a, 1] first, then the part of it up to b (relative parameter (b − a)/(1 − a)).
  Bezier right = (a == 0.0) ? *this : Split(a).second;
  if (b == 1.0) return right;
  return right.Split((b - a) / (1.0 - a)).first;
}

template <int D>
Bezier<D> Bezier<D>::Elevated() const {
  // Q_i = (i/(n+1)) P_{i−1} + (1 − i/(n+1)) P_i, i = 0..n+1: convex combinations.
  const int n = Degree();
  std::vector<P> q(static_cast<std::size_t>(n) + 2);
  q[0] = points_[0];
  q[n + 1] = points_[n];
  for (int i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) / (n + 1);
    q[i] = a * points_[i - 1] + (1.0 - a) * points_[i];
  }
  return Bezier(std::move(q));
}

template <int D>
Bezier<D> Bezier<D>::Reversed() const {
  return Bezier(std::vector<P>(points_.rbegin(), points_.rend()));
}

template <int D>
Bounds<D> Bezier<D>::ControlBounds() const {
  Bounds<D> b;
  for (const P& p : points_) b.Add(p);
  return b;
}

template class Bezier<1>;
template class Bezier<2>;
template class Bezier<3>;
template class Bezier<4>;

}  // namespace gestalt
