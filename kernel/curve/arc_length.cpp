#include "kernel/curve/arc_length.h"

#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/internal/gauss_legendre.h"
#include "kernel/curve/internal/rational_bezier.h"

namespace gestalt {
namespace {

void CheckOptions(const ArcLengthOptions& o) {
  if (!(o.relativeTolerance >= eps::kMinArcLengthRelativeTolerance) || o.maxDepth < 0 || o.maxDepth > 40) {
    throw InvalidInput("ArcLength: relativeTolerance must be >= " + std::to_string(eps::kMinArcLengthRelativeTolerance) +
                       " and maxDepth in 0..40, got " + std::to_string(o.relativeTolerance) + " and " +
                       std::to_string(o.maxDepth));
  }
}

template <int D>
double PolygonLength(const std::vector<Point<D>>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

void Add(ArcLengthResult& r, const internal::Quadrature& q) {
  r.length += q.value;
  r.errorEstimate += q.errorEstimate;
}

}  // namespace

template <int D>
ArcLengthResult ArcLength(const Bezier<D>& curve, const ArcLengthOptions& options) {
  CheckOptions(options);
  const Bezier<D> d = curve.Hodograph();
  ArcLengthResult r;
  const double tol = options.relativeTolerance * PolygonLength<D>(curve.ControlPoints());
  Add(r, internal::IntegrateAdaptive([&](double t) { return d.Evaluate(t).norm(); }, 0.0, 1.0, tol, options.maxDepth));
  return r;
}

template <int D>
ArcLengthResult ArcLength(const PiecewiseBezier<D>& curve, const ArcLengthOptions& options) {
  CheckOptions(options);
  ArcLengthResult r;
  for (const auto& s : curve.Segments()) {
    // The length does not depend on the parametrization: each segment on its own [0, 1].
    const ArcLengthResult part = ArcLength(s, options);
    r.length += part.length;
    r.errorEstimate += part.errorEstimate;
  }
  return r;
}

template <int D>
ArcLengthResult ArcLength(const BSpline<D>& curve, const ArcLengthOptions& options) {
  CheckOptions(options);
  ArcLengthResult r;
  for (const auto& piece : curve.BezierPieces()) {
    const ArcLengthResult part = ArcLength(piece.bezier, options);
    r.length += part.length;
    r.errorEstimate += part.errorEstimate;
  }
  return r;
}

template <int D>
ArcLengthResult ArcLength(const Nurbs<D>& curve, const ArcLengthOptions& options) {
  CheckOptions(options);
  ArcLengthResult r;
  // Piece by piece (the speed is smooth inside a piece), each over its local t in [0, 1]: the
  // length does not depend on the parametrization.
  for (const auto& piece : curve.BezierPieces()) {
    const internal::RationalBezierJet<D> jet(piece.homogeneous);
    std::vector<Point<D>> projected;
    for (const auto& h : piece.homogeneous.ControlPoints()) projected.push_back(h.template head<D>() / h[D]);
    const double tol = options.relativeTolerance * PolygonLength<D>(projected);
    Add(r, internal::IntegrateAdaptive([&](double t) { return jet.Evaluate(t, 1).norm(); }, 0.0, 1.0, tol,
                                       options.maxDepth));
  }
  return r;
}

#define GESTALT_CURVE_ARC(D)                                                             \
  template ArcLengthResult ArcLength(const Bezier<D>&, const ArcLengthOptions&);          \
  template ArcLengthResult ArcLength(const PiecewiseBezier<D>&, const ArcLengthOptions&); \
  template ArcLengthResult ArcLength(const BSpline<D>&, const ArcLengthOptions&);         \
  template ArcLengthResult ArcLength(const Nurbs<D>&, const ArcLengthOptions&);
GESTALT_CURVE_ARC(2)
GESTALT_CURVE_ARC(3)
#undef GESTALT_CURVE_ARC

}  // namespace gestalt
