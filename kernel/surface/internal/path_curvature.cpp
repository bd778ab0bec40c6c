#include "kernel/surface/internal/path_curvature.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "kernel/core/error.h"
#include "kernel/surface/internal/path_bounds.h"

namespace gestalt::internal {

std::optional<CurvatureExcess> FindCurvatureAtLeast(const Nurbs<3>& path, const std::vector<Nurbs<3>::Piece>& pieces,
                                                    double limit, int maxIntervals) {
  std::vector<std::pair<double, double>> stack;  // depth first, the path's start first
  for (auto p = pieces.rbegin(); p != pieces.rend(); ++p)
    if (p->u1 > p->u0) stack.emplace_back(p->u0, p->u1);
  for (int count = 0; !stack.empty(); ++count) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (a + b);
    const Vec3 d1 = path.Derivative(mid, 1), d2 = path.Derivative(mid, 2);
    const double cross = d1.cross(d2).norm(), speed = d1.norm();
    const double kappa = cross / (speed * speed * speed);
    if (!(kappa < limit)) return CurvatureExcess{mid, kappa};
    const PathBounds d = BoundPath(path, pieces, a, b);
    const double crossMax = std::min(d.d[1] * d.d[2], cross + 0.5 * (b - a) * d.d[1] * d.d[3]);
    if (crossMax < limit * d.speedMin * d.speedMin * d.speedMin) continue;  // proven below on [a, b]
    if (count >= maxIntervals || !(a < mid && mid < b)) {
      char what[200];
    std::snprintf(what, sizeof what,
                  "the path's curvature could not be proven below %.6g nor found to reach it in %d intervals (it comes "
                  "within rounding of the limit near parameter %.9g)",
                  limit, count + 1, mid);
    throw GeometryError(what);
    }
    stack.emplace_back(mid, b);
    stack.emplace_back(a, mid);
  }
  return std::nullopt;
}

}  // namespace gestalt::internal
