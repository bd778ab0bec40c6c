// Curves through given points: the lecture's C¹ piecewise-cubic Bézier construction (9.1.2)
// and C² cubic spline interpolation with natural or clamped ends.
#pragma once

#include <optional>
#include <vector>

#include "kernel/curve/piecewise_bezier.h"
#include "kernel/curve/point.h"

namespace gestalt {

// C¹ interpolation of Q_1 … Q_l (l >= 2) by cubic Bézier segments (lecture 9.1.2): segment i
// has control points (Q_i, Q_i + (Q_{i+1} − Q_{i−1})/6, Q_{i+1} − (Q_{i+2} − Q_i)/6, Q_{i+1}), the
// free end points halfway (P_2 = (Q_1 + P_3)/2, P_{3l−3} = (P_{3l−4} + Q_l)/2). Segment i covers
// the parameter interval [i, i+1]. Two points give the straight segment.
// Throws InvalidInput on fewer than two points or a non-finite point.
template <int D>
PiecewiseBezier<D> InterpolateC1Bezier(const std::vector<Point<D>>& points);

enum class SplineEnd {
  kNatural,  // second derivative zero at both ends
  kClamped,  // first derivative given at both ends
};

enum class SplineParameters {
  kUniform,      // u_i = i
  kChordLength,  // u_{i+1} − u_i = |Q_{i+1} − Q_i|
  kCentripetal,  // u_{i+1} − u_i = |Q_{i+1} − Q_i|^½
};

template <int D>
struct CubicSplineOptions {
  SplineEnd end = SplineEnd::kNatural;
  SplineParameters parameters = SplineParameters::kChordLength;
  // For kClamped: dC/du at the first and last point (u the chosen parameter); required then.
  std::optional<Point<D>> startTangent = std::nullopt;
  std::optional<Point<D>> endTangent = std::nullopt;
};

// The C² cubic spline through the points (>= 2, consecutive points distinct unless uniform
// parameters), by the tridiagonal system for the second derivatives at the points; returned as
// cubic Bézier segments over [u_0, u_l]. Throws InvalidInput on bad input (naming it).
template <int D>
PiecewiseBezier<D> InterpolateCubicSpline(const std::vector<Point<D>>& points,
                                          const CubicSplineOptions<D>& options = {});

}  // namespace gestalt
