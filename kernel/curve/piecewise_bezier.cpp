#include "kernel/curve/piecewise_bezier.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

template <int D>
PiecewiseBezier<D>::PiecewiseBezier(std::vector<Bezier<D>> segments, std::vector<double> breaks)
    : segments_(std::move(segments)), breaks_(std::move(breaks)) {
  if (segments_.empty()) throw InvalidInput("PiecewiseBezier: no segments");
  if (breaks_.size() != segments_.size() + 1) {
    throw InvalidInput("PiecewiseBezier: " + std::to_string(segments_.size()) + " segments need " +
                       std::to_string(segments_.size() + 1) + " breaks, got " + std::to_string(breaks_.size()));
  }
  for (std::size_t i = 0; i + 1 < breaks_.size(); ++i) {
    if (!(breaks_[i] < breaks_[i + 1]) || !std::isfinite(breaks_[i + 1])) {
      throw InvalidInput("PiecewiseBezier: breaks must increase strictly: break " + std::to_string(i + 1));
    }
  }
}

template <int D>
std::size_t PiecewiseBezier<D>::SegmentOf(double u) const {
  if (!(u >= breaks_.front() && u <= breaks_.back())) {
    throw InvalidInput("PiecewiseBezier: parameter " + std::to_string(u) + " outside [" +
                       std::to_string(breaks_.front()) + ", " + std::to_string(breaks_.back()) + "]");
  }
  const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), u);
  const std::size_t i = static_cast<std::size_t>(it - breaks_.begin());
  return std::min(i == 0 ? 0 : i - 1, segments_.size() - 1);
}

template <int D>
typename PiecewiseBezier<D>::P PiecewiseBezier<D>::Derivative(double u, int k) const {
  const std::size_t i = SegmentOf(u);
  const double h = breaks_[i + 1] - breaks_[i];
  return segments_[i].Derivative((u - breaks_[i]) / h, k) / std::pow(h, k);
}

template <int D>
typename PiecewiseBezier<D>::P PiecewiseBezier<D>::DerivativeAtBreak(std::size_t i, int side, int k) const {
  if (i >= breaks_.size()) throw InvalidInput("PiecewiseBezier::DerivativeAtBreak: no break " + std::to_string(i));
  const bool left = side < 0;
  if ((left && i == 0) || (!left && i + 1 == breaks_.size())) {
    throw InvalidInput("PiecewiseBezier::DerivativeAtBreak: no segment on that side of break " + std::to_string(i));
  }
  const std::size_t s = left ? i - 1 : i;
  const double h = breaks_[s + 1] - breaks_[s];
  return segments_[s].Derivative(left ? 1.0 : 0.0, k) / std::pow(h, k);
}

template <int D>
BSpline<D> PiecewiseBezier<D>::ToBSpline() const {
  const int p = segments_.front().Degree();
  std::vector<P> points = {segments_.front().ControlPoints().front()};
  std::vector<double> knots(p + 1, breaks_.front());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const std::vector<P>& cp = segments_[i].ControlPoints();
    if (segments_[i].Degree() != p) {
      throw InvalidInput("PiecewiseBezier::ToBSpline: segment " + std::to_string(i) + " has degree " +
                         std::to_string(segments_[i].Degree()) + ", the first has " + std::to_string(p));
    }
    if (cp.front() != points.back()) {
      throw InvalidInput("PiecewiseBezier::ToBSpline: segment " + std::to_string(i) +
                         " does not start where the previous one ends");
    }
    points.insert(points.end(), cp.begin() + 1, cp.end());
    knots.insert(knots.end(), i + 1 < segments_.size() ? p : p + 1, breaks_[i + 1]);
  }
  return BSpline<D>(p, std::move(points), std::move(knots));
}

template class PiecewiseBezier<2>;
template class PiecewiseBezier<3>;

}  // namespace gestalt
