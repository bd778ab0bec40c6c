#include "kernel/surface/internal/path_bounds.h"

#include <algorithm>
#include <cmath>

#include "kernel/core/error.h"

namespace gestalt::internal {

PathBounds BoundPath(const Nurbs<3>& path, const std::vector<Nurbs<3>::Piece>& pieces, double a, double b) {
  const double mid = 0.5 * (a + b);
  const Nurbs<3>::Piece* piece = nullptr;
  for (const auto& p : pieces)
    if (p.u0 <= a && b <= p.u1) piece = &p;
  if (!piece) throw GeometryError("BoundPath: the interval crosses a knot of the path");
  const double len = piece->u1 - piece->u0;
  const Bezier<4> sub = piece->homogeneous.Segment((a - piece->u0) / len, (b - piece->u0) / len);
  const int p = sub.Degree();
  const double h = b - a;
  // Bounds of |A^(k)| (xyz) and |w^(k)| from the k-th forward differences of the coefficients.
  std::array<double, 5> da{}, dw{};
  std::vector<Vec4> diff = sub.ControlPoints();
  double factor = 1.0;  // p! / (p − k)! / h^k
  PathBounds r;
  double wmin = 1e300;
  for (const Vec4& q : diff) {
    wmin = std::min(wmin, q.w());
    r.d[0] = std::max(r.d[0], q.head<3>().norm() / q.w());
  }
  for (int k = 0; k <= 4; ++k) {
    if (k > p) break;
    for (const Vec4& q : diff) {
      da[static_cast<std::size_t>(k)] = std::max(da[static_cast<std::size_t>(k)], factor * q.head<3>().norm());
      dw[static_cast<std::size_t>(k)] = std::max(dw[static_cast<std::size_t>(k)], factor * std::abs(q.w()));
    }
    for (std::size_t i = 0; i + 1 < diff.size(); ++i) diff[i] = diff[i + 1] - diff[i];
    diff.pop_back();
    factor *= (p - k) / h;
  }
  // O^(n) = (A^(n) − Σ_{k>=1} C(n,k) w^(k) O^(n−k)) / w.
  static constexpr double kC[5][5] = {{1}, {1, 1}, {1, 2, 1}, {1, 3, 3, 1}, {1, 4, 6, 4, 1}};
  for (int n = 1; n <= 4; ++n) {
    double s = da[static_cast<std::size_t>(n)];
    for (int k = 1; k <= n; ++k) s += kC[n][k] * dw[static_cast<std::size_t>(k)] * r.d[static_cast<std::size_t>(n - k)];
    r.d[static_cast<std::size_t>(n)] = s / wmin;
  }
  // O' and O' x O'' are Lipschitz with constants |O''| and |O' x O'''| <= |O'| |O'''|.
  const Vec3 d1 = path.Derivative(mid, 1), d2 = path.Derivative(mid, 2);
  r.speedMin = std::max(0.0, d1.norm() - 0.5 * h * r.d[2]);
  r.crossMin = std::max(0.0, d1.cross(d2).norm() - 0.5 * h * r.d[1] * r.d[3]);
  return r;
}

}  // namespace gestalt::internal
