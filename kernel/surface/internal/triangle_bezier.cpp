#include "kernel/surface/internal/triangle_bezier.h"

#include <array>

namespace gestalt::internal {
namespace {

// One de Casteljau step from degree m to m - 1 at barycentric weights (1 - s - t, s, t).
void Step(std::vector<Vec3>& c, int m, const Vec2& st) {
  const double l0 = 1.0 - st.x() - st.y(), l1 = st.x(), l2 = st.y();
  for (int a = 0; a < m; ++a)
    for (int b = 0; a + b < m; ++b) {
      c[static_cast<std::size_t>(TriangleBezier::Index(m - 1, a, b))] =
          l0 * c[static_cast<std::size_t>(TriangleBezier::Index(m, a, b))] +
          l1 * c[static_cast<std::size_t>(TriangleBezier::Index(m, a + 1, b))] +
          l2 * c[static_cast<std::size_t>(TriangleBezier::Index(m, a, b + 1))];
    }
}

}  // namespace

void TriangleBezier::Evaluate(const Vec2& st, Vec3* point, Vec3* ds, Vec3* dt) const {
  std::vector<Vec3> c = coef;
  for (int m = degree; m > 1; --m) Step(c, m, st);
  if (degree == 0) {
    *point = c[0];
    *ds = *dt = Vec3::Zero();
    return;
  }
  const Vec3 c00 = c[static_cast<std::size_t>(Index(1, 0, 0))], c10 = c[static_cast<std::size_t>(Index(1, 1, 0))],
             c01 = c[static_cast<std::size_t>(Index(1, 0, 1))];
  *point = (1.0 - st.x() - st.y()) * c00 + st.x() * c10 + st.y() * c01;
  *ds = degree * (c10 - c00);
  *dt = degree * (c01 - c00);
}

TriangleBezier TriangleBezier::Sub(const Vec2& q0, const Vec2& q1, const Vec2& q2) const {
  const int n = degree;
  TriangleBezier out{n, std::vector<Vec3>(coef.size())};
  std::vector<Vec3> c;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b) {
      c = coef;
      int m = n;
      for (int k = 0; k < n - a - b; ++k) Step(c, m--, q0);
      for (int k = 0; k < a; ++k) Step(c, m--, q1);
      for (int k = 0; k < b; ++k) Step(c, m--, q2);
      out.coef[static_cast<std::size_t>(Index(n, a, b))] = c[0];
    }
  return out;
}

}  // namespace gestalt::internal
