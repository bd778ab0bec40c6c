#include "kernel/curve/uniform_bspline.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/basis_matrix.h"

namespace gestalt {

template <int D>
UniformCubicBSpline<D>::UniformCubicBSpline(std::vector<P> points) : points_(std::move(points)) {
  if (points_.size() < 4) {
    throw InvalidInput("UniformCubicBSpline: need at least 4 control points, got " + std::to_string(points_.size()));
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite()) {
      throw InvalidInput("UniformCubicBSpline: control point " + std::to_string(i) + " is not finite");
    }
  }
}

template <int D>
typename UniformCubicBSpline<D>::P UniformCubicBSpline<D>::Evaluate(double t, int derivative) const {
  const int segs = SegmentCount();
  if (!(t >= 0.0 && t <= segs)) {
    throw InvalidInput("UniformCubicBSpline: parameter " + std::to_string(t) + " outside [0, " +
                       std::to_string(segs) + "]");
  }
  const int i = std::min(static_cast<int>(std::floor(t)), segs - 1);
  Eigen::Matrix<double, D, 4> g;
  for (int j = 0; j < 4; ++j) g.col(j) = points_[i + j];
  return EvaluateCubicMatrixForm<D>(g, UniformBSplineBasisMatrix(), t - i, derivative);
}

template <int D>
std::array<typename UniformCubicBSpline<D>::P, 5> UniformCubicBSpline<D>::SubdivideSegment(const P& a, const P& b,
                                                                                         const P& c, const P& d) {
  return {(4.0 * a + 4.0 * b) / 8.0, (a + 6.0 * b + c) / 8.0, (4.0 * b + 4.0 * c) / 8.0,
          (b + 6.0 * c + d) / 8.0, (4.0 * c + 4.0 * d) / 8.0};
}

template <int D>
UniformCubicBSpline<D> UniformCubicBSpline<D>::Subdivided() const {
  // Segment by segment with the lecture's five points; neighbouring segments share three of
  // them, so each segment adds the last two (the first segment all five).
  std::vector<P> out;
  for (int i = 0; i < SegmentCount(); ++i) {
    const auto five = SubdivideSegment(points_[i], points_[i + 1], points_[i + 2], points_[i + 3]);
    for (int j = (i == 0 ? 0 : 3); j < 5; ++j) out.push_back(five[j]);
  }
  return UniformCubicBSpline(std::move(out));
}

template <int D>
BSpline<D> UniformCubicBSpline<D>::ToBSpline() const {
  std::vector<double> knots(points_.size() + 4);
  for (std::size_t i = 0; i < knots.size(); ++i) knots[i] = static_cast<double>(i) - 3.0;
  return BSpline<D>(3, points_, std::move(knots));
}

template class UniformCubicBSpline<2>;
template class UniformCubicBSpline<3>;

}  // namespace gestalt
