// Drawing a curve (lecture 9.1.5): (1) uniform parameter steps, evaluated by de Casteljau,
// Horner or forward differences; (2) adaptive recursive subdivision until each piece is flat
// enough, which returns a polyline with a GUARANTEED chordal bound.
//
// The bound (why it holds is in draw.cpp): for a Bézier piece with control points P_0…P_n,
// ε = max_i dist(P_i, [P_0, P_n]) bounds the distance between the curve piece and its chord
// [P_0, P_n] in both directions (Hausdorff), because the piece lies in the convex hull of its
// control points. For a rational piece with positive weights the curve is a convex combination
// of the projected control points P_i = (w_i P_i)/w_i, so the same ε (on projected points) holds.
// For (rational) quadratic pieces — conics — the exact maximum, w/(1+w) times the middle
// point's distance from the chord (w the normalized middle weight), is used when it applies:
// about half the hull bound, so half the edges for circles.
#pragma once

#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/nurbs.h"
#include "kernel/curve/piecewise_bezier.h"
#include "kernel/curve/point.h"

namespace gestalt {

enum class UniformMethod {
  kDeCasteljau,         // stable reference: O(n²) per point
  kHorner,              // power basis, O(n) per point
  kForwardDifferences,  // n additions per point; the differences start from the power basis
};

// The points at t = i / segments, i = 0..segments (segments >= 1; InvalidInput otherwise).
template <int D>
std::vector<Point<D>> SampleUniform(const Bezier<D>& curve, int segments, UniformMethod method);

// A polyline approximating a curve, and what it guarantees.
template <int D>
struct CurvePolyline {
  std::vector<Point<D>> points;    // the first is the curve's start, the last its end
  std::vector<double> parameters;  // curve parameter of each point
  double chordalBound = 0.0;       // proven: Hausdorff distance curve <-> polyline <= this
                                   // (a curve with a jump, a knot of multiplicity p+1, gets
                                   // a bridging edge there whose ends share one parameter)
  double angleBound = 0.0;         // measured: largest turning angle between consecutive edges
};

// Adaptive recursive subdivision until every piece has ε <= tol.chordal and,
// when tol.angle > 0, its first and last control legs make at most tol.angle/2 with the chord
// (so neighbouring edges inside a smooth piece turn by at most tol.angle). chordalBound is the
// largest ε met (<= tol.chordal). Throws InvalidInput on a bad tolerance or one below
// eps::kMinRelativeChordal of the control polygon's size, and GeometryError if more than
// eps::kMaxSegments edges would be needed.
template <int D>
CurvePolyline<D> Tessellate(const Bezier<D>& curve, const Tolerance& tol);
template <int D>
CurvePolyline<D> Tessellate(const PiecewiseBezier<D>& curve, const Tolerance& tol);
template <int D>
CurvePolyline<D> Tessellate(const BSpline<D>& curve, const Tolerance& tol);
template <int D>
CurvePolyline<D> Tessellate(const Nurbs<D>& curve, const Tolerance& tol);

// Distance from p to the segment [a, b] (to a when a == b).
template <int D>
double DistanceToSegment(const Point<D>& p, const Point<D>& a, const Point<D>& b);

}  // namespace gestalt
