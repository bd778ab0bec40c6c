// A curve made of Bézier segments joined end to end: segment i covers the parameter interval
// [breaks[i], breaks[i+1]] and is evaluated at the local parameter (u − breaks[i]) / h_i.
// What the interpolants return.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/point.h"

namespace gestalt {

template <int D>
class PiecewiseBezier {
 public:
  using P = Point<D>;

  // breaks.size() must be segments.size() + 1 and strictly increasing; throws InvalidInput.
  PiecewiseBezier(std::vector<Bezier<D>> segments, std::vector<double> breaks);

  std::size_t SegmentCount() const { return segments_.size(); }
  const std::vector<Bezier<D>>& Segments() const { return segments_; }
  const std::vector<double>& Breaks() const { return breaks_; }
  double Start() const { return breaks_.front(); }
  double End() const { return breaks_.back(); }

  // The point at u in [Start(), End()] (right-continuous at breaks; End() in the last segment).
  // Throws InvalidInput outside.
  P Evaluate(double u) const { return Derivative(u, 0); }
  // The k-th derivative with respect to u (the chain rule divides by h_i^k).
  P Derivative(double u, int k = 1) const;
  // The k-th derivative at the end (side = −1, limit from the left) or start (side = +1) of the
  // segments meeting at break i; for continuity checks.
  P DerivativeAtBreak(std::size_t i, int side, int k) const;
  // The same curve as a B-spline: the segments' control points chained, each break a knot of
  // multiplicity p (p + 1 at the ends). Throws InvalidInput if the segments' degrees differ or
  // consecutive segments do not meet exactly.
  BSpline<D> ToBSpline() const;

 private:
  std::size_t SegmentOf(double u) const;
  std::vector<Bezier<D>> segments_;
  std::vector<double> breaks_;
};

}  // namespace gestalt
