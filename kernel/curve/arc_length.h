// Arc length ∫|C'(u)| du by adaptive Gauss–Legendre quadrature, span by span (the speed is
// smooth inside a span; at knots it may have kinks).
#pragma once

#include "kernel/core/tolerance.h"
#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/nurbs.h"
#include "kernel/curve/piecewise_bezier.h"

namespace gestalt {

struct ArcLengthOptions {
  // Target error relative to the control polygon's length (an upper bound of a Bézier's length);
  // at least eps::kMinArcLengthRelativeTolerance.
  double relativeTolerance = 1e-12;
  int maxDepth = 20;  // halvings per span, 0..40
};

struct ArcLengthResult {
  double length = 0.0;
  double errorEstimate = 0.0;  // estimated absolute error (pessimistic for smooth curves)
};

template <int D>
ArcLengthResult ArcLength(const Bezier<D>& curve, const ArcLengthOptions& options = {});
template <int D>
ArcLengthResult ArcLength(const PiecewiseBezier<D>& curve, const ArcLengthOptions& options = {});
template <int D>
ArcLengthResult ArcLength(const BSpline<D>& curve, const ArcLengthOptions& options = {});
template <int D>
ArcLengthResult ArcLength(const Nurbs<D>& curve, const ArcLengthOptions& options = {});

}  // namespace gestalt
