#include "kernel/surface/internal/cell_measure.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernel/surface/internal/bernstein.h"

namespace gestalt::internal {
namespace {

// Elevates a homogeneous grid (m+1) x (n+1) to (m+2) x (n+2).
std::vector<Vec4> Elevate(const std::vector<Vec4>& g, int m, int n) {
  std::vector<Vec4> a(static_cast<std::size_t>((m + 2) * (n + 1)));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= m + 1; ++i) {
      const double t = static_cast<double>(i) / (m + 1);
      Vec4 q = Vec4::Zero();
      if (i > 0) q += t * g[static_cast<std::size_t>((i - 1) * (n + 1) + j)];
      if (i <= m) q += (1.0 - t) * g[static_cast<std::size_t>(i * (n + 1) + j)];
      a[static_cast<std::size_t>(i * (n + 1) + j)] = q;
    }
  }
  std::vector<Vec4> b(static_cast<std::size_t>((m + 2) * (n + 2)));
  for (int i = 0; i <= m + 1; ++i) {
    for (int j = 0; j <= n + 1; ++j) {
      const double t = static_cast<double>(j) / (n + 1);
      Vec4 q = Vec4::Zero();
      if (j > 0) q += t * a[static_cast<std::size_t>(i * (n + 1) + j - 1)];
      if (j <= n) q += (1.0 - t) * a[static_cast<std::size_t>(i * (n + 1) + j)];
      b[static_cast<std::size_t>(i * (n + 2) + j)] = q;
    }
  }
  return b;
}

}  // namespace

double DeviationFromBilinear(const BezierSurface& s, const Vec3 (&corner)[2][2]) {
  const int m = s.DegreeU(), n = s.DegreeV();
  const std::vector<Vec4>& h = s.Homogeneous();
  // A − W·L in degree (m+1, n+1).
  const std::vector<Vec4> a = Elevate(h, m, n);
  double minW = 1e300;
  std::vector<Vec4> dnet(a.size());
  for (int k = 0; k <= m + 1; ++k) {
    for (int l = 0; l <= n + 1; ++l) {
      Vec3 wl = Vec3::Zero();
      for (int ia = 0; ia <= 1; ++ia) {
        const int i = k - ia;
        if (i < 0 || i > m) continue;
        const double fu = Binomial(m, i) / Binomial(m + 1, k);
        for (int ib = 0; ib <= 1; ++ib) {
          const int j = l - ib;
          if (j < 0 || j > n) continue;
          const double fv = Binomial(n, j) / Binomial(n + 1, l);
          wl += fu * fv * h[static_cast<std::size_t>(i * (n + 1) + j)].w() * corner[ia][ib];
        }
      }
      const Vec4& q = a[static_cast<std::size_t>(k * (n + 2) + l)];
      dnet[static_cast<std::size_t>(k * (n + 2) + l)] = Vec4(q.x() - wl.x(), q.y() - wl.y(), q.z() - wl.z(), 0.0);
      minW = std::min(minW, q.w());
    }
  }
  // max |A − W L| <= the largest coefficient of the four quarter nets (de Casteljau at 1/2 in
  // both directions): the same convex-hull argument on each quarter, tighter than the whole net.
  double maxD = 0.0;
  const int cu = m + 2, cv = n + 2;
  for (int qu = 0; qu < 2; ++qu) {
    for (int qv = 0; qv < 2; ++qv) {
      std::vector<Vec4> g(dnet);
      for (int i = 0; i < cu; ++i) SegmentInPlace(&g[static_cast<std::size_t>(i * cv)], cv, 1, 0.5 * qv, 0.5 * qv + 0.5);
      for (int j = 0; j < cv; ++j) SegmentInPlace(&g[static_cast<std::size_t>(j)], cu, cv, 0.5 * qu, 0.5 * qu + 0.5);
      for (const Vec4& q : g) maxD = std::max(maxD, q.head<3>().norm());
    }
  }
  return maxD / minW;
}

CellMeasure MeasureCell(const BezierSurface& s, bool wantAngle, double slack) {
  const int m = s.DegreeU(), n = s.DegreeV();
  const Vec3 c00 = Project(s.H(0, 0)), c10 = Project(s.H(m, 0)), c01 = Project(s.H(0, n)), c11 = Project(s.H(m, n));
  CellMeasure r;
  const Vec3 corner[2][2] = {{c00, c01}, {c10, c11}};
  // A cell with a collapsed side (a pole: two corners equal) maps its bilinear interpolant onto
  // its one triangle as a set, so the Hausdorff distance needs no twist term there.
  auto same = [&](const Vec3& a, const Vec3& b) { return (a - b).norm() <= slack; };
  const bool degenerate = same(c00, c10) || same(c01, c11) || same(c00, c01) || same(c10, c11);
  r.bound = DeviationFromBilinear(s, corner) + (degenerate ? 0.0 : (c00 - c10 - c01 + c11).norm() / 4.0);
  for (int i = 0; i <= m; ++i) {
    for (int j = 0; j <= n; ++j) {
      const Vec3 p = Project(s.H(i, j));
      if (m > 0) {
        const double t = static_cast<double>(i) / m;
        r.flatU = std::max(r.flatU, (p - ((1 - t) * Project(s.H(0, j)) + t * Project(s.H(m, j)))).norm());
      }
      if (n > 0) {
        const double t = static_cast<double>(j) / n;
        r.flatV = std::max(r.flatV, (p - ((1 - t) * Project(s.H(i, 0)) + t * Project(s.H(i, n)))).norm());
      }
    }
  }
  if (wantAngle && m > 0 && n > 0) {
    // Corner normals from the corner legs of the net (exact normal directions at the corners);
    // where a leg is degenerate (a pole: the collapsed edge's points differ only by rounding,
    // so the leg's direction is noise) or the legs are parallel, the limit normal instead.
    auto leg = [&](int i, int j, int di, int dj) { return Vec3(Project(s.H(i + di, j + dj)) - Project(s.H(i, j))); };
    auto corner = [&](int i, int j, const Vec3& a, const Vec3& b) {
      const Vec3 c = a.cross(b);
      if (a.norm() > slack && b.norm() > slack && c.norm() > 1e-10 * a.norm() * b.norm()) return c;
      return s.Normal(i == 0 ? 0.0 : 1.0, j == 0 ? 0.0 : 1.0);
    };
    const Vec3 n00 = corner(0, 0, leg(0, 0, 1, 0), leg(0, 0, 0, 1));
    const Vec3 n10 = corner(m, 0, leg(m, 0, 0, 1), leg(m, 0, -1, 0));
    const Vec3 n11 = corner(m, n, leg(m, n, -1, 0), leg(m, n, 0, -1));
    const Vec3 n01 = corner(0, n, leg(0, n, 0, -1), leg(0, n, 1, 0));
    r.angleU = std::max(AngleBetween(n00, n10), AngleBetween(n01, n11));
    r.angleV = std::max(AngleBetween(n00, n01), AngleBetween(n10, n11));
  }
  return r;
}

double AngleBetween(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace gestalt::internal
