// A proven test of a NURBS path's curvature against a limit (the sweep's local
// self-intersection check, sweep.h): per interval of a path piece the curvature
// κ = |O' x O''| / |O'|³ is at most min(|O'|max |O''|max, |O' x O''|(mid) + h/2 |O'|max |O'''|max)
// / min|O'|³ (internal/path_bounds.h; O' x O'' has derivative O' x O'''). Intervals whose bound
// reaches the limit are halved, depth first from the path's start, until the exact curvature at
// an interval's midpoint reaches the limit (found) or every interval's bound is below it (none).
// A corner comes first: where the unit tangents at the two sides of a knot (or, on a closed path,
// of its seam) differ by more than kCornerAngle, the curvature is unbounded (found, at the knot).
#pragma once

#include <optional>
#include <vector>

#include "kernel/curve/nurbs.h"

namespace gestalt::internal {

struct CurvatureExcess {
  double parameter = 0.0;  // where the exact curvature is >= the limit (or not a number)
  double curvature = 0.0;  // infinite at a corner
  double corner = 0.0;     // at a corner: the angle between the tangents at its two sides (radians)
};

inline constexpr int kMaxCurvatureIntervals = 1 << 16;
inline constexpr double kCornerAngle = 1e-9;  // radians; above rounding of C1 / G1 joins

// Empty when the curvature is proven below `limit` everywhere on the path. Throws GeometryError
// when neither is settled after maxIntervals intervals (the curvature touches the limit, or the
// interval bounds cannot be made tight: never an accept by default).
// closed: the path's ends meet (its seam is checked for a corner too).
std::optional<CurvatureExcess> FindCurvatureAtLeast(const Nurbs<3>& path, const std::vector<Nurbs<3>::Piece>& pieces,
                                                    double limit, bool closed = false,
                                                    int maxIntervals = kMaxCurvatureIntervals);

}  // namespace gestalt::internal
