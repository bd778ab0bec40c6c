#include "kernel/curve/nurbs.h"

#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

template <int D>
std::vector<Point<D + 1>> Lift(const std::vector<Point<D>>& points, const std::vector<double>& weights) {
  if (weights.size() != points.size()) {
    throw InvalidInput("Nurbs: " + std::to_string(points.size()) + " control points need as many weights, got " +
                       std::to_string(weights.size()));
  }
  std::vector<Point<D + 1>> h(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double w = weights[i];
    if (!(std::isfinite(w) && w > 0.0)) {
      throw InvalidInput("Nurbs: weight " + std::to_string(i) + " must be positive and finite, got " + std::to_string(w));
    }
    h[i].template head<D>() = w * points[i];
    h[i][D] = w;
  }
  return h;
}

}  // namespace

template <int D>
Nurbs<D>::Nurbs(int degree, const std::vector<P>& points, const std::vector<double>& weights,
                std::vector<double> knots)
    : h_(degree, Lift<D>(points, weights), std::move(knots)) {}

template <int D>
Nurbs<D> Nurbs<D>::FromHomogeneous(BSpline<D + 1> homogeneous) {
  const auto& h = homogeneous.ControlPoints();
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (!(h[i][D] > 0.0)) {
      throw InvalidInput("Nurbs::FromHomogeneous: weight " + std::to_string(i) + " must be positive, got " +
                         std::to_string(h[i][D]));
    }
  }
  return Nurbs(std::move(homogeneous));
}

template <int D>
Nurbs<D> Nurbs<D>::FromBSpline(const BSpline<D>& curve) {
  return Nurbs(curve.Degree(), curve.ControlPoints(), std::vector<double>(curve.ControlPoints().size(), 1.0),
               curve.Knots());
}

template <int D>
std::vector<typename Nurbs<D>::P> Nurbs<D>::ControlPoints() const {
  std::vector<P> out;
  for (const H& h : h_.ControlPoints()) out.push_back(h.template head<D>() / h[D]);
  return out;
}

template <int D>
std::vector<double> Nurbs<D>::Weights() const {
  std::vector<double> out;
  for (const H& h : h_.ControlPoints()) out.push_back(h[D]);
  return out;
}

template <int D>
typename Nurbs<D>::P Nurbs<D>::Evaluate(double u) const {
  const H h = h_.Evaluate(u);
  return h.template head<D>() / h[D];
}

template <int D>
typename Nurbs<D>::P Nurbs<D>::Derivative(double u, int k) const {
  if (k < 0) throw InvalidInput("Nurbs::Derivative: order must be >= 0");
  // Homogeneous derivatives A⁽ʲ⁾, w⁽ʲ⁾ for j = 0..k, then the recurrence (Piegl & Tiller 4.8).
  std::vector<H> hd(static_cast<std::size_t>(k) + 1);
  BSpline<D + 1> c = h_;
  for (int j = 0; j <= k; ++j) {
    hd[j] = (j <= h_.Degree()) ? c.Evaluate(u) : H::Zero();
    if (j < k && j < h_.Degree()) c = c.DerivativeCurve();
  }
  std::vector<P> cd(static_cast<std::size_t>(k) + 1);
  const double w = hd[0][D];
  for (int j = 0; j <= k; ++j) {
    P v = hd[j].template head<D>();
    double binom = 1.0;
    for (int i = 1; i <= j; ++i) {
      binom = binom * (j - i + 1) / i;
      v -= binom * hd[i][D] * cd[j - i];
    }
    cd[j] = v / w;
  }
  return cd[k];
}

template <int D>
Nurbs<D> Nurbs<D>::InsertKnot(double u, int times) const {
  return Nurbs(h_.InsertKnot(u, times));
}

template <int D>
Nurbs<D> Nurbs<D>::ProjectivelyTransformed(const Projective& m) const {
  std::vector<H> pts = h_.ControlPoints();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = m * pts[i];
    if (!(pts[i][D] > 0.0) || !pts[i].allFinite()) {
      throw GeometryError("Nurbs::ProjectivelyTransformed: control point " + std::to_string(i) +
                          " gets weight " + std::to_string(pts[i][D]) +
                          " <= 0: the image reaches the plane at infinity");
    }
  }
  return Nurbs(BSpline<D + 1>(h_.Degree(), std::move(pts), h_.Knots()));
}

template <int D>
std::vector<typename Nurbs<D>::Piece> Nurbs<D>::BezierPieces() const {
  std::vector<Piece> out;
  for (auto& piece : h_.BezierPieces()) out.push_back({piece.bezier, piece.u0, piece.u1});
  return out;
}

template <int D>
Bounds<D> Nurbs<D>::ControlBounds() const {
  Bounds<D> b;
  for (const P& p : ControlPoints()) b.Add(p);
  return b;
}

template class Nurbs<2>;
template class Nurbs<3>;

}  // namespace gestalt
