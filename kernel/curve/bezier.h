// Bézier curves of any degree n (lecture 9.1.2 and 9.1.4): Q(t) = Σ P_i B_{i,n}(t), t ∈ [0, 1].
// Evaluated by de Casteljau (stable at any degree); subdivision at any t, degree elevation,
// the hodograph (derivative curve) and the convex-hull bounding box.
#pragma once

#include <utility>
#include <vector>

#include "kernel/curve/point.h"

namespace gestalt {

// B_{i,n}(t) = C(n,i) tⁱ (1−t)ⁿ⁻ⁱ; 0 outside 0 <= i <= n.
double Bernstein(int i, int n, double t);
// All n+1 Bernstein polynomials of degree n at t, by the lecture's recursion
// B_{i,n} = (1−t) B_{i,n−1} + t B_{i−1,n−1}.
std::vector<double> BernsteinBasis(int n, double t);

template <int D>
class Bezier {
 public:
  using P = Point<D>;

  // Degree = points.size() − 1. Throws InvalidInput on an empty or non-finite polygon.
  explicit Bezier(std::vector<P> points);

  int Degree() const { return static_cast<int>(points_.size()) - 1; }
  const std::vector<P>& ControlPoints() const { return points_; }

  // The curve point at t by de Casteljau (any real t; outside [0,1] it extrapolates).
  P Evaluate(double t) const;
  // The same point in Bernstein form, Σ P_i B_{i,n}(t) with the basis from BernsteinBasis:
  // O(n²) like de Casteljau, all terms non-negative on [0, 1], so equally stable there.
  P EvaluateBernstein(double t) const;
  // The k-th derivative at t (zero for k > degree).
  P Derivative(double t, int k = 1) const;
  // The hodograph: the derivative curve, degree n−1, points n(P_{i+1} − P_i).
  // For degree 0 it is the zero curve of degree 0.
  Bezier Hodograph() const;
  // The two halves [0,t] and [t,1], each reparametrized to [0,1] (lecture 9.1.4).
  std::pair<Bezier, Bezier> Split(double t) const;
  // The piece over [a, b] reparametrized to [0, 1] (a > b reverses it).
  Bezier Segment(double a, double b) const;
  // The same curve with degree n+1.
  Bezier Elevated() const;
  // The same curve traversed backwards.
  Bezier Reversed() const;
  // Box of the control points: it contains the curve on [0,1] (convex-hull property).
  Bounds<D> ControlBounds() const;

 private:
  std::vector<P> points_;
};

}  // namespace gestalt
