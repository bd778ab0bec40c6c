// NURBS curves (lecture 9.1.3, "rationale Kurven"): a B-spline in homogeneous coordinates,
// (w_i P_i, w_i), projected by dividing by the last coordinate. Weights must be positive: then
// C(u) is a convex combination of the P_i (convex hull, a safe tessellation bound) and never
// passes through infinity. A projective map applied to the homogeneous control points gives
// exactly the mapped curve (projective invariance).
#pragma once

#include <utility>
#include <vector>

#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/point.h"

namespace gestalt {

template <int D>
class Nurbs {
 public:
  using P = Point<D>;
  using H = Point<D + 1>;
  using Projective = Eigen::Matrix<double, D + 1, D + 1>;

  // One rational Bézier piece over [u0, u1], in homogeneous form.
  struct Piece {
    Bezier<D + 1> homogeneous;
    double u0;
    double u1;
  };

  // Throws InvalidInput on a bad polygon or knot vector (as BSpline), a weight count that is
  // not the point count, or a weight that is not positive and finite (naming its index).
  Nurbs(int degree, const std::vector<P>& points, const std::vector<double>& weights,
        std::vector<double> knots);
  // From homogeneous control points (w P, w); every w must be positive.
  static Nurbs FromHomogeneous(BSpline<D + 1> homogeneous);
  // The B-spline with all weights 1.
  static Nurbs FromBSpline(const BSpline<D>& curve);

  int Degree() const { return h_.Degree(); }
  const BSpline<D + 1>& Homogeneous() const { return h_; }
  std::vector<P> ControlPoints() const;
  std::vector<double> Weights() const;
  const std::vector<double>& Knots() const { return h_.Knots(); }
  std::pair<double, double> Domain() const { return h_.Domain(); }
  std::vector<double> Breakpoints() const { return h_.Breakpoints(); }

  // C(u) = A(u) / w(u), with A, w evaluated together by de Boor on the homogeneous points.
  P Evaluate(double u) const;
  // The k-th derivative: C⁽ᵏ⁾ = (A⁽ᵏ⁾ − Σ_{i=1..k} C(k,i) w⁽ⁱ⁾ C⁽ᵏ⁻ⁱ⁾) / w.
  P Derivative(double u, int k = 1) const;
  Nurbs InsertKnot(double u, int times = 1) const;
  // The curve mapped by the projective matrix m acting on (x, 1): applied to the homogeneous
  // control points. Throws GeometryError if a weight would become <= 0 (the image would reach
  // the plane at infinity, or the weights change sign).
  Nurbs ProjectivelyTransformed(const Projective& m) const;
  // The rational Bézier pieces of the non-empty spans.
  std::vector<Piece> BezierPieces() const;
  // Box of the (Euclidean) control points: contains the curve since the weights are positive.
  Bounds<D> ControlBounds() const;

 private:
  explicit Nurbs(BSpline<D + 1> h) : h_(std::move(h)) {}
  BSpline<D + 1> h_;
};

}  // namespace gestalt
