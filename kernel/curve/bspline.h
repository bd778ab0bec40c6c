// Non-uniform B-spline curves of any degree (lecture 9.1.3): C(u) = Σ P_i N_{i,p}(u) on the
// domain [U_p, U_{n+1}] (knot conventions in kernel/curve/knot_vector.h). Evaluation by de Boor,
// derivatives as B-splines of lower degree, knot insertion (Boehm), and the decomposition into
// Bézier segments. Clamped, unclamped (uniform) and periodic (closed) knot vectors.
#pragma once

#include <utility>
#include <vector>

#include "kernel/curve/bezier.h"
#include "kernel/curve/point.h"

namespace gestalt {

template <int D>
class BSpline {
 public:
  using P = Point<D>;

  // One polynomial piece: the Bézier form of the span [u0, u1].
  struct Piece {
    Bezier<D> bezier;
    double u0;
    double u1;
  };

  // Throws InvalidInput on an empty or non-finite polygon or a bad knot vector
  // (see CheckKnotVector: count, order — with the offending index —, multiplicity, domain).
  BSpline(int degree, std::vector<P> points, std::vector<double> knots);
  // Clamped knots on [0, 1], uniform inside: the curve starts at the first and ends at the last
  // control point.
  static BSpline Clamped(int degree, std::vector<P> points);
  // A closed curve, C^{p−1} everywhere: the first p points are repeated at the end and the knots
  // are uniform; the domain is [0, points.size()]. Needs at least p+1 points.
  static BSpline Periodic(int degree, std::vector<P> points);

  int Degree() const { return degree_; }
  const std::vector<P>& ControlPoints() const { return points_; }
  const std::vector<double>& Knots() const { return knots_; }
  // [U_p, U_{n+1}].
  std::pair<double, double> Domain() const;
  // The distinct knot values inside the domain, ends included, increasing.
  std::vector<double> Breakpoints() const;

  // de Boor's algorithm in span FindSpan(u). Throws InvalidInput for u outside the domain.
  P Evaluate(double u) const;
  // The k-th derivative at u (from the derivative curve, right-continuous at knots).
  P Derivative(double u, int k = 1) const;
  // The derivative curve: degree p−1, Q_i = p (P_{i+1} − P_i) / (U_{i+p+1} − U_{i+1}) (zero where
  // that span is empty), knots without the first and the last. Degree 0 gives the zero curve.
  BSpline DerivativeCurve() const;
  // The same curve with u inserted `times` more times (Boehm). Throws InvalidInput if u is
  // outside the domain or its multiplicity would exceed p+1.
  BSpline InsertKnot(double u, int times = 1) const;
  // The Bézier pieces of all non-empty spans, in order (knots raised to multiplicity p first).
  std::vector<Piece> BezierPieces() const;
  // The box of the control points; it contains the curve (convex-hull property).
  Bounds<D> ControlBounds() const;

 private:
  struct Unchecked {};
  BSpline(Unchecked, int degree, std::vector<P> points, std::vector<double> knots)
      : degree_(degree), points_(std::move(points)), knots_(std::move(knots)) {}

  int degree_;
  std::vector<P> points_;
  std::vector<double> knots_;
};

}  // namespace gestalt
