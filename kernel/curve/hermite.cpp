#include "kernel/curve/hermite.h"

#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/basis_matrix.h"

namespace gestalt {

template <int D>
Eigen::Matrix<double, D, 4> HermiteCubic<D>::Geometry() const {
  Eigen::Matrix<double, D, 4> g;
  g.col(0) = p1;
  g.col(1) = p4;
  g.col(2) = r1;
  g.col(3) = r4;
  return g;
}

template <int D>
Point<D> HermiteCubic<D>::Evaluate(double t, int derivative) const {
  return EvaluateCubicMatrixForm<D>(Geometry(), HermiteBasisMatrix(), t, derivative);
}

template <int D>
Bezier<D> HermiteCubic<D>::ToBezier() const {
  return Bezier<D>({p1, p1 + r1 / 3.0, p4 - r4 / 3.0, p4});
}

template <int D>
PowerCurve<D> HermiteCubic<D>::ToPowerBasis() const {
  const Eigen::Matrix<double, D, 4> c = Geometry() * HermiteBasisMatrix();  // C = G·M, lecture 9.1
  PowerCurve<D> out;
  out.coefficients = {c.col(3), c.col(2), c.col(1), c.col(0)};
  return out;
}

template <int D>
HermiteCubic<D> HermiteCubic<D>::FromBezier(const Bezier<D>& cubic) {
  if (cubic.Degree() != 3) {
    throw InvalidInput("HermiteCubic::FromBezier: need a cubic Bezier, got degree " +
                       std::to_string(cubic.Degree()));
  }
  const auto& p = cubic.ControlPoints();
  return {p[0], p[3], 3.0 * (p[1] - p[0]), 3.0 * (p[3] - p[2])};
}

template struct HermiteCubic<2>;
template struct HermiteCubic<3>;

}  // namespace gestalt
