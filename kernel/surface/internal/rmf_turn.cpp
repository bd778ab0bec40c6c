#include "kernel/surface/internal/rmf_turn.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace gestalt::internal {

RmfTurn TransportedTurn(const std::function<Vec3(double)>& tangent, double a, double b, const Vec3& normalA,
                        const Vec3& normalB, double k1, double k2, int steps) {
  Vec3 t0 = tangent(a), m = normalA;
  for (int s = 1; s <= steps; ++s) {
    const Vec3 t1 = tangent(s == steps ? b : a + (b - a) * s / steps);
    // The smallest rotation taking t0 to t1 (Rodrigues, axis t0 x t1), applied to m.
    const Vec3 k = t0.cross(t1);
    const double c = t0.dot(t1);
    if (c > -1.0) m = c * m + k.cross(m) + (k.dot(m) / (1.0 + c)) * k;
    m = (m - m.dot(t1) * t1).normalized();
    t0 = t1;
  }
  RmfTurn r;
  r.gamma = std::atan2(m.cross(normalB).dot(t0), m.dot(normalB));
  const double delta = std::abs(b - a) / steps, theta = k1 * delta;
  if (!(theta < std::numbers::pi)) {
    r.error = std::numeric_limits<double>::infinity();
    return r;
  }
  r.error = steps * (k1 * k2 * delta * delta * delta / (6.0 * (1.0 + std::cos(theta))) + 1e-14);
  return r;
}

}  // namespace gestalt::internal
