#include "kernel/surface/bezier_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/surface/internal/bernstein.h"

namespace gestalt {
namespace internal {

Vec4 DeCasteljau(const Vec4* points, int count, int stride, double t) {
  if (count <= 0) return Vec4::Zero();
  if (count == 1) return points[0];
  Vec4 buf[32];
  std::vector<Vec4> heap;
  Vec4* d = buf;
  if (count > 32) {
    heap.resize(static_cast<std::size_t>(count));
    d = heap.data();
  }
  for (int i = 0; i < count; ++i) d[i] = points[i * stride];
  const double s = 1.0 - t;
  for (int r = 1; r < count; ++r) {
    for (int i = 0; i < count - r; ++i) d[i] = s * d[i] + t * d[i + 1];
  }
  return d[0];
}

namespace {
void Reverse(Vec4* p, int count, int stride) {
  for (int i = 0, j = count - 1; i < j; ++i, --j) std::swap(p[i * stride], p[j * stride]);
}
// Keeps the left part [0, t] (in place): after level r the point r of the left polygon is d_0^r.
void KeepLeft(Vec4* p, int count, int stride, double t) {
  const double s = 1.0 - t;
  for (int r = 1; r < count; ++r) {
    for (int i = count - 1; i >= r; --i) p[i * stride] = s * p[(i - 1) * stride] + t * p[i * stride];
  }
}
}  // namespace

void SegmentInPlace(Vec4* p, int count, int stride, double a, double b) {
  if (count <= 1) return;
  // [0, b] first, then the right part [a/b, 1] of it as the left part of the reversed polygon.
  if (b != 1.0) KeepLeft(p, count, stride, b);
  if (a != 0.0) {
    Reverse(p, count, stride);
    KeepLeft(p, count, stride, 1.0 - a / b);
    Reverse(p, count, stride);
  }
}

double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace internal

using internal::DeCasteljau;

namespace {
void CheckCounts(int degU, int degV, std::size_t n, const char* where) {
  if (degU < 0 || degV < 0) throw InvalidInput(std::string(where) + ": degrees must be >= 0");
  if (degU > 30 || degV > 30) throw InvalidInput(std::string(where) + ": degrees above 30 are not supported");
  const std::size_t want = static_cast<std::size_t>(degU + 1) * static_cast<std::size_t>(degV + 1);
  if (n != want) {
    throw InvalidInput(std::string(where) + ": degree " + std::to_string(degU) + " x " + std::to_string(degV) +
                       " needs " + std::to_string(want) + " control points, got " + std::to_string(n));
  }
}
}  // namespace

BezierSurface::BezierSurface(int degreeU, int degreeV, std::vector<Vec3> points) : degU_(degreeU), degV_(degreeV) {
  CheckCounts(degreeU, degreeV, points.size(), "BezierSurface");
  h_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InvalidInput("BezierSurface: control point " + std::to_string(i) + " is not finite");
    h_.emplace_back(points[i].x(), points[i].y(), points[i].z(), 1.0);
  }
}

BezierSurface::BezierSurface(int degreeU, int degreeV, const std::vector<Vec3>& points, const std::vector<double>& weights)
    : degU_(degreeU), degV_(degreeV) {
  CheckCounts(degreeU, degreeV, points.size(), "BezierSurface");
  if (weights.size() != points.size()) {
    throw InvalidInput("BezierSurface: " + std::to_string(weights.size()) + " weights for " +
                       std::to_string(points.size()) + " control points");
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InvalidInput("BezierSurface: control point " + std::to_string(i) + " is not finite");
    if (!(weights[i] > 0.0) || !std::isfinite(weights[i])) {
      throw InvalidInput("BezierSurface: weight " + std::to_string(i) + " must be positive and finite");
    }
    h_.emplace_back(weights[i] * points[i].x(), weights[i] * points[i].y(), weights[i] * points[i].z(), weights[i]);
  }
}

BezierSurface BezierSurface::FromHomogeneous(int degreeU, int degreeV, std::vector<Vec4> homogeneous) {
  CheckCounts(degreeU, degreeV, homogeneous.size(), "BezierSurface::FromHomogeneous");
  for (std::size_t i = 0; i < homogeneous.size(); ++i) {
    if (!homogeneous[i].allFinite() || !(homogeneous[i].w() > 0.0)) {
      throw InvalidInput("BezierSurface::FromHomogeneous: point " + std::to_string(i) +
                         " is not finite or its weight is not positive");
    }
  }
  return BezierSurface(Unchecked{}, degreeU, degreeV, std::move(homogeneous));
}

bool BezierSurface::IsRational() const {
  return std::any_of(h_.begin(), h_.end(), [](const Vec4& q) { return q.w() != 1.0; });
}

std::vector<Vec3> BezierSurface::ControlPoints() const {
  std::vector<Vec3> out;
  out.reserve(h_.size());
  for (const Vec4& q : h_) out.push_back(internal::Project(q));
  return out;
}

namespace {
// The homogeneous derivative A^(k,l)(u, v): differences of the grid, then de Casteljau.
Vec4 HomogeneousDerivative(const std::vector<Vec4>& h, int m, int n, double u, double v, int k, int l) {
  if (k > m || l > n) return Vec4::Zero();
  const int mu = m - k, nv = n - l;  // degrees of the differenced grid
  std::vector<Vec4> g(h);
  const int stride = n + 1;
  for (int r = 0; r < k; ++r) {
    for (int i = 0; i < m - r; ++i)
      for (int j = 0; j <= n; ++j) g[i * stride + j] = (m - r) * (g[(i + 1) * stride + j] - g[i * stride + j]);
  }
  for (int r = 0; r < l; ++r) {
    for (int i = 0; i <= mu; ++i)
      for (int j = 0; j < n - r; ++j) g[i * stride + j] = (n - r) * (g[i * stride + j + 1] - g[i * stride + j]);
  }
  Vec4 col[32];
  std::vector<Vec4> heap;
  Vec4* c = col;
  if (mu + 1 > 32) {
    heap.resize(static_cast<std::size_t>(mu + 1));
    c = heap.data();
  }
  for (int i = 0; i <= mu; ++i) c[i] = DeCasteljau(&g[i * stride], nv + 1, 1, v);
  return DeCasteljau(c, mu + 1, 1, u);
}
}  // namespace

namespace {
// Reduces count points (stride apart) by de Casteljau to the last two (level count−2), so the
// value is (1−t) a + t b and the derivative (count−1)(b − a). count >= 2.
void LastTwo(const Vec4* p, int count, int stride, double t, Vec4& a, Vec4& b) {
  Vec4 d[31];
  for (int i = 0; i < count; ++i) d[i] = p[i * stride];
  const double s = 1.0 - t;
  for (int r = 1; r < count - 1; ++r) {
    for (int i = 0; i < count - r; ++i) d[i] = s * d[i] + t * d[i + 1];
  }
  a = d[0];
  b = d[1];
}
}  // namespace

void BezierSurface::FirstDerivatives(double u, double v, Vec3& point, Vec3& du, Vec3& dv) const {
  const int m = degU_, n = degV_;
  Vec4 rows[31], drows[31];
  for (int i = 0; i <= m; ++i) {
    const Vec4* row = &h_[static_cast<std::size_t>(i * (n + 1))];
    if (n == 0) {
      rows[i] = row[0];
      drows[i] = Vec4::Zero();
    } else {
      Vec4 a, b;
      LastTwo(row, n + 1, 1, v, a, b);
      rows[i] = (1.0 - v) * a + v * b;
      drows[i] = n * (b - a);
    }
  }
  Vec4 A, Au;
  if (m == 0) {
    A = rows[0];
    Au = Vec4::Zero();
  } else {
    Vec4 a, b;
    LastTwo(rows, m + 1, 1, u, a, b);
    A = (1.0 - u) * a + u * b;
    Au = m * (b - a);
  }
  const Vec4 Av = DeCasteljau(drows, m + 1, 1, u);
  const double w = A.w();
  point = A.head<3>() / w;
  du = (Au.head<3>() - Au.w() * point) / w;
  dv = (Av.head<3>() - Av.w() * point) / w;
}

Vec3 BezierSurface::Evaluate(double u, double v) const {
  Vec4 rows[31];
  for (int i = 0; i <= degU_; ++i) rows[i] = DeCasteljau(&h_[static_cast<std::size_t>(i * (degV_ + 1))], degV_ + 1, 1, v);
  return internal::Project(DeCasteljau(rows, degU_ + 1, 1, u));
}

Vec3 BezierSurface::Derivative(double u, double v, int k, int l) const {
  if (k < 0 || l < 0) throw InvalidInput("BezierSurface::Derivative: negative order");
  // S^(k,l) = (A^(k,l) − Σ_{(i,j) ≠ (0,0)} C(k,i) C(l,j) w^(i,j) S^(k−i,l−j)) / w.
  std::vector<Vec3> s(static_cast<std::size_t>((k + 1) * (l + 1)));
  std::vector<Vec4> a(s.size());
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= l; ++j) a[i * (l + 1) + j] = HomogeneousDerivative(h_, degU_, degV_, u, v, i, j);
  const double w = a[0].w();
  for (int i = 0; i <= k; ++i) {
    for (int j = 0; j <= l; ++j) {
      Vec3 acc = a[i * (l + 1) + j].head<3>();
      for (int p = 0; p <= i; ++p) {
        for (int q = 0; q <= j; ++q) {
          if (p == 0 && q == 0) continue;
          const double wd = a[p * (l + 1) + q].w();
          if (wd != 0.0) acc -= internal::Binomial(i, p) * internal::Binomial(j, q) * wd * s[(i - p) * (l + 1) + (j - q)];
        }
      }
      s[i * (l + 1) + j] = acc / w;
    }
  }
  return s.back();
}

SurfacePoint BezierSurface::Derivatives(double u, double v) const {
  SurfacePoint r;
  r.point = Evaluate(u, v);
  r.du = Derivative(u, v, 1, 0);
  r.dv = Derivative(u, v, 0, 1);
  r.duu = Derivative(u, v, 2, 0);
  r.duv = Derivative(u, v, 1, 1);
  r.dvv = Derivative(u, v, 0, 2);
  r.normal = Normal(u, v);
  return r;
}

double BezierSurface::ControlDiameter() const {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Vec4& q : h_) {
    const Vec3 p = internal::Project(q);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

Vec3 BezierSurface::Normal(double u, double v) const {
  {
    Vec3 p, su, sv;
    FirstDerivatives(u, v, p, su, sv);
    const Vec3 n = su.cross(sv);
    const double a = su.norm(), b = sv.norm();
    if (a > 1e-9 * b && b > 1e-9 * a && n.norm() > 1e-10 * a * b && n.allFinite()) return n.normalized();
  }
  const double scale = std::max(ControlDiameter(), 1e-300);
  const double tiny = 1e-12 * scale;
  // A tangent along u: Su, or where it vanishes the first non-vanishing Su v^j with the
  // sign of (v − v0)^j, v0 the nearer end (Su(u,v) ≈ (v − v0)^j / j! ∂^j Su / ∂v^j).
  auto tangent = [&](bool alongU) {
    const double other = alongU ? v : u;
    const double side = other < 0.5 ? 1.0 : -1.0;
    for (int j = 0; j <= 3; ++j) {
      const Vec3 t = alongU ? Derivative(u, v, 1, j) : Derivative(u, v, j, 1);
      if (t.norm() > tiny) return Vec3(((j % 2 == 1) ? side : 1.0) * t);
    }
    return Vec3(Vec3::Zero());
  };
  const Vec3 tu = tangent(true), tv = tangent(false);
  const Vec3 n = tu.cross(tv);
  if (n.norm() > 1e-10 * tu.norm() * tv.norm() && n.allFinite() && n.norm() > 0.0) return n.normalized();
  // No limit from the derivatives (parallel tangents): the nearest regular point towards the centre.
  for (double d : {1e-7, 1e-5, 1e-3, 1e-2, 0.1, 0.5}) {
    const double uu = u + d * (0.5 - u), vv = v + d * (0.5 - v);
    const Vec3 m = Derivative(uu, vv, 1, 0).cross(Derivative(uu, vv, 0, 1));
    if (m.norm() > 1e-20 * scale * scale && m.allFinite()) return m.normalized();
  }
  return Vec3::UnitZ();
}

BezierSurface BezierSurface::SubPatch(double u0, double u1, double v0, double v1) const {
  std::vector<Vec4> g(h_);
  const int stride = degV_ + 1;
  for (int i = 0; i <= degU_; ++i) internal::SegmentInPlace(&g[i * stride], degV_ + 1, 1, v0, v1);
  for (int j = 0; j <= degV_; ++j) internal::SegmentInPlace(&g[j], degU_ + 1, stride, u0, u1);
  return BezierSurface(Unchecked{}, degU_, degV_, std::move(g));
}

std::vector<Vec4> BezierSurface::EdgeHomogeneous(int edge) const {
  std::vector<Vec4> out;
  switch (edge) {
    case 0: for (int i = 0; i <= degU_; ++i) out.push_back(H(i, 0)); break;
    case 2: for (int i = 0; i <= degU_; ++i) out.push_back(H(i, degV_)); break;
    case 1: for (int j = 0; j <= degV_; ++j) out.push_back(H(degU_, j)); break;
    case 3: for (int j = 0; j <= degV_; ++j) out.push_back(H(0, j)); break;
    default: throw InvalidInput("BezierSurface::EdgeHomogeneous: edge must be 0..3");
  }
  return out;
}

BezierSurface BezierSurface::Transformed(const Mat3& a, const Vec3& b) const {
  std::vector<Vec4> g(h_);
  for (Vec4& q : g) {
    const Vec3 p = a * q.head<3>() + b * q.w();
    q.head<3>() = p;
  }
  return BezierSurface(Unchecked{}, degU_, degV_, std::move(g));
}

BezierSurface BezierSurface::Transposed() const {
  std::vector<Vec4> g(h_.size());
  for (int i = 0; i <= degU_; ++i)
    for (int j = 0; j <= degV_; ++j) g[j * (degU_ + 1) + i] = H(i, j);
  return BezierSurface(Unchecked{}, degV_, degU_, std::move(g));
}

}  // namespace gestalt
