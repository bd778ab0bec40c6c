// Uniform cubic B-splines (lecture 9.1.3): m+1 >= 4 control points, m−2 segments; segment i
// (0-based) is Q_i(t) = G_BS_i · M_BS · T with G_BS_i = (P_i, …, P_{i+3}) over t ∈ [i, i+1].
// C² everywhere; the curve approximates, it does not interpolate, its control points.
#pragma once

#include <array>
#include <vector>

#include "kernel/curve/bspline.h"
#include "kernel/curve/point.h"

namespace gestalt {

template <int D>
class UniformCubicBSpline {
 public:
  using P = Point<D>;

  // Throws InvalidInput on fewer than 4 points or a non-finite one.
  explicit UniformCubicBSpline(std::vector<P> points);

  const std::vector<P>& ControlPoints() const { return points_; }
  int SegmentCount() const { return static_cast<int>(points_.size()) - 3; }
  // The k-th derivative at t ∈ [0, SegmentCount()] by the matrix form (t = SegmentCount() uses
  // the end of the last segment). Throws InvalidInput outside.
  P Evaluate(double t, int derivative = 0) const;
  // The five points that replace the four of one segment, lecture remark 9.7:
  // (P_{i−3}, P_{i−2}, P_{i−1}, P_i) · ⅛ [[4,1,0,0,0], [4,6,4,1,0], [0,1,4,6,4], [0,0,0,1,4]].
  static std::array<P, 5> SubdivideSegment(const P& a, const P& b, const P& c, const P& d);
  // The whole curve refined (every segment halved): edge points (P_i + P_{i+1})/2 and vertex
  // points (P_{i−1} + 6 P_i + P_{i+1})/8. The new curve at 2t is the old one at t.
  UniformCubicBSpline Subdivided() const;
  // The same curve as a general B-spline with knots −3, −2, …: domain [0, SegmentCount()].
  BSpline<D> ToBSpline() const;

 private:
  std::vector<P> points_;
};

}  // namespace gestalt
