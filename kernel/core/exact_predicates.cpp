// Exact orientation signs (exact_predicates.h). The static bounds are Shewchuk's for orient3d
// and orient2d evaluated on differences.
#include "kernel/core/exact_predicates.h"

#include <CGAL/Mpzf.h>

#include <cmath>

#include "kernel/core/bounded_double.h"

namespace gestalt {
namespace {

constexpr double kEps = 1.1102230246251565e-16;  // 2^-53
constexpr double kOrient3dBound = (7.0 + 56.0 * kEps) * kEps;
constexpr double kOrient2dBound = (3.0 + 16.0 * kEps) * kEps;

template <class T>
T Det3(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const T x0 = T(b.x()) - T(a.x()), x1 = T(b.y()) - T(a.y()), x2 = T(b.z()) - T(a.z());
  const T y0 = T(c.x()) - T(a.x()), y1 = T(c.y()) - T(a.y()), y2 = T(c.z()) - T(a.z());
  const T z0 = T(d.x()) - T(a.x()), z1 = T(d.y()) - T(a.y()), z2 = T(d.z()) - T(a.z());
  return x0 * (y1 * z2 - y2 * z1) - x1 * (y0 * z2 - y2 * z0) + x2 * (y0 * z1 - y1 * z0);
}

template <class T>
T Det2(double ax, double ay, double bx, double by, double cx, double cy) {
  return (T(bx) - T(ax)) * (T(cy) - T(ay)) - (T(by) - T(ay)) * (T(cx) - T(ax));
}

int SignOf(double v) { return (v > 0) - (v < 0); }
int SignOf(const CGAL::Mpzf& v) { return static_cast<int>(v.sign()); }

int Orient2dXY(double ax, double ay, double bx, double by, double cx, double cy) {
  const double l = (bx - ax) * (cy - ay), r = (by - ay) * (cx - ax);
  const double det = l - r;
  const double bound = kOrient2dBound * (std::abs(l) + std::abs(r));
  if (det > bound) return 1;
  if (det < -bound) return -1;
  const internal::BoundedDouble b = Det2<internal::BoundedDouble>(ax, ay, bx, by, cx, cy);
  if (internal::SignKnown(b)) return SignOf(b.v);
  return SignOf(Det2<CGAL::Mpzf>(ax, ay, bx, by, cx, cy));
}

}  // namespace

int Orient3dSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double x0 = b.x() - a.x(), x1 = b.y() - a.y(), x2 = b.z() - a.z();
  const double y0 = c.x() - a.x(), y1 = c.y() - a.y(), y2 = c.z() - a.z();
  const double z0 = d.x() - a.x(), z1 = d.y() - a.y(), z2 = d.z() - a.z();
  const double det = x0 * (y1 * z2 - y2 * z1) - x1 * (y0 * z2 - y2 * z0) + x2 * (y0 * z1 - y1 * z0);
  const double permanent = std::abs(x0) * (std::abs(y1 * z2) + std::abs(y2 * z1)) +
                           std::abs(x1) * (std::abs(y0 * z2) + std::abs(y2 * z0)) +
                           std::abs(x2) * (std::abs(y0 * z1) + std::abs(y1 * z0));
  const double bound = kOrient3dBound * permanent;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  const internal::BoundedDouble e = Det3<internal::BoundedDouble>(a, b, c, d);
  if (internal::SignKnown(e)) return SignOf(e.v);
  return SignOf(Det3<CGAL::Mpzf>(a, b, c, d));
}

int Orient2dSign(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return Orient2dXY(a[i], a[j], b[i], b[j], c[i], c[j]);
}

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return Orient2dSign(a, b, c, 2) == 0 && Orient2dSign(a, b, c, 0) == 0 && Orient2dSign(a, b, c, 1) == 0;
}

int CoplanarSide(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // Project along the axis of the normal's largest component (in doubles), where abc is proper
  // exactly; if rounding chose an axis in which it is not, another one is.
  const Vec3 n = (b - a).cross(c - a);
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) > std::abs(n[axis])) axis = k;
  for (int tries = 0; tries < 3; ++tries, axis = (axis + 1) % 3) {
    const int sc = Orient2dSign(a, b, c, axis);
    if (sc != 0) return sc * Orient2dSign(a, b, d, axis);
  }
  return 0;
}

}  // namespace gestalt
