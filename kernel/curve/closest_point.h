// The point of a curve closest to a given point: dense sampling per span, then Newton on
// g(u) = (C(u) − q)·C'(u) safeguarded by a bracket (a step that would leave the bracket, or
// a non-positive g', becomes a bisection), so it never diverges. Every local minimum of the
// samples is refined; the best result wins (ends included).
#pragma once

#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/nurbs.h"
#include "kernel/curve/piecewise_bezier.h"
#include "kernel/curve/point.h"

namespace gestalt {

template <int D>
struct ClosestPointResult {
  double parameter = 0.0;
  Point<D> point = Point<D>::Zero();
  double distance = 0.0;
};

// Throws InvalidInput on a non-finite query point.
template <int D>
ClosestPointResult<D> ClosestPoint(const Bezier<D>& curve, const Point<D>& q);
template <int D>
ClosestPointResult<D> ClosestPoint(const PiecewiseBezier<D>& curve, const Point<D>& q);
template <int D>
ClosestPointResult<D> ClosestPoint(const BSpline<D>& curve, const Point<D>& q);
template <int D>
ClosestPointResult<D> ClosestPoint(const Nurbs<D>& curve, const Point<D>& q);

}  // namespace gestalt
