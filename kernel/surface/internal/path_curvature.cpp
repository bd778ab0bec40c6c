#include "kernel/surface/internal/path_curvature.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "kernel/core/error.h"
#include "kernel/surface/internal/path_bounds.h"

namespace gestalt::internal {
namespace {

// The direction of O' at t of a piece (0 or 1): the quotient rule's numerator A' w − A w'.
Vec3 EndDirection(const Nurbs<3>::Piece& p, double t) {
  const Vec4 h = p.homogeneous.Evaluate(t), d = p.homogeneous.Derivative(t, 1);
  return d.head<3>() * h.w() - h.head<3>() * d.w();
}

// The angle between the tangents where piece a ends and piece b starts; 0 if either vanishes
// (a zero end speed is left to the interval test, which refuses near a cusp).
double CornerAngle(const Nurbs<3>::Piece& a, const Nurbs<3>::Piece& b) {
  const Vec3 l = EndDirection(a, 1.0), r = EndDirection(b, 0.0);
  if (l.norm() == 0.0 || r.norm() == 0.0) return 0.0;
  return std::atan2(l.cross(r).norm(), l.dot(r));
}

}  // namespace

std::optional<CurvatureExcess> FindCurvatureAtLeast(const Nurbs<3>& path, const std::vector<Nurbs<3>::Piece>& pieces,
                                                    double limit, bool closed, int maxIntervals) {
  const std::size_t n = pieces.size(), joins = n == 0 ? 0 : closed ? n : n - 1;
  for (std::size_t i = 0; i < joins; ++i) {
    const auto& b = pieces[(i + 1) % n];
    const double angle = CornerAngle(pieces[i], b);
    if (angle > kCornerAngle) return CurvatureExcess{b.u0, std::numeric_limits<double>::infinity(), angle};
  }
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
