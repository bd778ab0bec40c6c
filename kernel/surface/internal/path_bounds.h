// Proven bounds of a NURBS path's derivatives over a parameter interval, for the sweep's bound:
// from the rational Bézier piece restricted to the interval (convex hull of its homogeneous
// derivative coefficients, positive weights) and the quotient rule A^(n) = Σ C(n,k) w^(k) O^(n−k)
// for O = A / w.
#pragma once

#include <array>
#include <vector>

#include "kernel/curve/nurbs.h"

namespace gestalt::internal {

struct PathBounds {
  std::array<double, 5> d{};  // upper bounds of |O^(k)(u)|, k = 0..4, over the interval
  double speedMin = 0.0;      // lower bound of |O'| (0 if none could be proven)
  double crossMin = 0.0;      // lower bound of |O' x O''| (0 if none could be proven)
};

// Over [a, b], which must lie in one of the pieces (the path's spans). Throws GeometryError
// otherwise.
PathBounds BoundPath(const Nurbs<3>& path, const std::vector<Nurbs<3>::Piece>& pieces, double a, double b);

}  // namespace gestalt::internal
