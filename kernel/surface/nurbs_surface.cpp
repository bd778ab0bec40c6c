#include "kernel/surface/nurbs_surface.h"

#include <array>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/knot_vector.h"

namespace gestalt {

NurbsSurface::NurbsSurface(int degreeU, int degreeV, int countU, int countV, const std::vector<Vec3>& points,
                           const std::vector<double>& weights, std::vector<double> knotsU, std::vector<double> knotsV)
    : degU_(degreeU), degV_(degreeV), nu_(countU), nv_(countV), ku_(std::move(knotsU)), kv_(std::move(knotsV)) {
  if (countU < 1 || countV < 1) throw InvalidInput("NurbsSurface: control grid must be at least 1 x 1");
  const std::size_t n = static_cast<std::size_t>(countU) * static_cast<std::size_t>(countV);
  if (points.size() != n || weights.size() != n) {
    throw InvalidInput("NurbsSurface: a " + std::to_string(countU) + " x " + std::to_string(countV) + " grid needs " +
                       std::to_string(n) + " points and weights, got " + std::to_string(points.size()) + " and " +
                       std::to_string(weights.size()));
  }
  CheckKnotVector(ku_, degU_, static_cast<std::size_t>(nu_), "NurbsSurface (u knots)");
  CheckKnotVector(kv_, degV_, static_cast<std::size_t>(nv_), "NurbsSurface (v knots)");
  h_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!points[i].allFinite()) throw InvalidInput("NurbsSurface: control point " + std::to_string(i) + " is not finite");
    if (!(weights[i] > 0.0) || !std::isfinite(weights[i])) {
      throw InvalidInput("NurbsSurface: weight " + std::to_string(i) + " must be positive and finite");
    }
    h_.emplace_back(weights[i] * points[i].x(), weights[i] * points[i].y(), weights[i] * points[i].z(), weights[i]);
  }
}

NurbsSurface NurbsSurface::BSpline(int degreeU, int degreeV, int countU, int countV, const std::vector<Vec3>& points,
                                   std::vector<double> knotsU, std::vector<double> knotsV) {
  return NurbsSurface(degreeU, degreeV, countU, countV, points, std::vector<double>(points.size(), 1.0),
                      std::move(knotsU), std::move(knotsV));
}

namespace {
// Returns A^(k, l) for k, l <= 2 at (u, v) in homogeneous form: rows in v by de Boor (via
// BSpline<4> derivative curves), then the column of row results in u.
std::array<std::array<Vec4, 3>, 3> HomogeneousTable(const NurbsSurface& s, double u, double v) {
  std::array<std::vector<Point<4>>, 3> rowResults;  // [l][i]
  for (auto& r : rowResults) r.resize(static_cast<std::size_t>(s.CountU()));
  for (int i = 0; i < s.CountU(); ++i) {
    std::vector<Point<4>> row(s.Homogeneous().begin() + i * s.CountV(), s.Homogeneous().begin() + (i + 1) * s.CountV());
    const gestalt::BSpline<4> c(s.DegreeV(), std::move(row), s.KnotsV());
    rowResults[0][static_cast<std::size_t>(i)] = c.Evaluate(v);
    rowResults[1][static_cast<std::size_t>(i)] = c.Derivative(v, 1);
    rowResults[2][static_cast<std::size_t>(i)] = c.Derivative(v, 2);
  }
  std::array<std::array<Vec4, 3>, 3> a{};
  for (int l = 0; l < 3; ++l) {
    const gestalt::BSpline<4> c(s.DegreeU(), rowResults[static_cast<std::size_t>(l)], s.KnotsU());
    a[0][static_cast<std::size_t>(l)] = c.Evaluate(u);
    a[1][static_cast<std::size_t>(l)] = c.Derivative(u, 1);
    a[2][static_cast<std::size_t>(l)] = c.Derivative(u, 2);
  }
  return a;
}
}  // namespace

Vec3 NurbsSurface::Evaluate(double u, double v) const {
  const auto a = HomogeneousTable(*this, u, v);
  return a[0][0].head<3>() / a[0][0].w();
}

SurfacePoint NurbsSurface::Derivatives(double u, double v) const {
  const auto a = HomogeneousTable(*this, u, v);
  auto A = [&](int k, int l) -> Vec3 { return a[k][l].head<3>(); };
  auto W = [&](int k, int l) { return a[k][l].w(); };
  const double w = W(0, 0);
  SurfacePoint r;
  r.point = A(0, 0) / w;
  r.du = (A(1, 0) - W(1, 0) * r.point) / w;
  r.dv = (A(0, 1) - W(0, 1) * r.point) / w;
  r.duu = (A(2, 0) - 2.0 * W(1, 0) * r.du - W(2, 0) * r.point) / w;
  r.dvv = (A(0, 2) - 2.0 * W(0, 1) * r.dv - W(0, 2) * r.point) / w;
  r.duv = (A(1, 1) - W(1, 1) * r.point - W(1, 0) * r.dv - W(0, 1) * r.du) / w;
  // The normal from the Bézier patch of the span: it knows the limit at degenerate points.
  const int su = FindSpan(ku_, degU_, u), sv = FindSpan(kv_, degV_, v);
  const Vec3 n = r.du.cross(r.dv);
  if (n.norm() > 1e-10 * r.du.norm() * r.dv.norm() && n.norm() > 0.0) {
    r.normal = n.normalized();
  } else {
    std::vector<std::array<double, 4>> spans;
    const std::vector<BezierSurface> patches = BezierPatches(&spans);
    for (std::size_t k = 0; k < patches.size(); ++k) {
      if (spans[k][0] == ku_[su] && spans[k][2] == kv_[sv]) {
        const double lu = (u - spans[k][0]) / (spans[k][1] - spans[k][0]);
        const double lv = (v - spans[k][2]) / (spans[k][3] - spans[k][2]);
        r.normal = patches[k].Normal(lu, lv);
        break;
      }
    }
  }
  return r;
}

std::vector<BezierSurface> NurbsSurface::BezierPatches(std::vector<std::array<double, 4>>* patchSpans) const {
  // Rows (fixed i) as curves in v: their Bézier pieces; then per piece and column, curves in u.
  std::vector<std::vector<gestalt::BSpline<4>::Piece>> rows;
  for (int i = 0; i < nu_; ++i) {
    std::vector<Point<4>> row(h_.begin() + i * nv_, h_.begin() + (i + 1) * nv_);
    rows.push_back(gestalt::BSpline<4>(degV_, std::move(row), kv_).BezierPieces());
  }
  const std::size_t piecesV = rows[0].size();
  // grid[vPiece][uPiece] control points (degU+1) x (degV+1)
  std::vector<BezierSurface> out;
  std::vector<std::array<double, 4>> spans;
  std::vector<std::vector<std::vector<gestalt::BSpline<4>::Piece>>> cols(piecesV);
  for (std::size_t k = 0; k < piecesV; ++k) {
    for (int j = 0; j <= degV_; ++j) {
      std::vector<Point<4>> col;
      for (int i = 0; i < nu_; ++i) col.push_back(rows[static_cast<std::size_t>(i)][k].bezier.ControlPoints()[static_cast<std::size_t>(j)]);
      cols[k].push_back(gestalt::BSpline<4>(degU_, std::move(col), ku_).BezierPieces());
    }
  }
  const std::size_t piecesU = cols[0][0].size();
  for (std::size_t l = 0; l < piecesU; ++l) {
    for (std::size_t k = 0; k < piecesV; ++k) {
      std::vector<Vec4> g(static_cast<std::size_t>((degU_ + 1) * (degV_ + 1)));
      for (int i = 0; i <= degU_; ++i)
        for (int j = 0; j <= degV_; ++j)
          g[static_cast<std::size_t>(i * (degV_ + 1) + j)] = cols[k][static_cast<std::size_t>(j)][l].bezier.ControlPoints()[static_cast<std::size_t>(i)];
      out.push_back(BezierSurface::FromHomogeneous(degU_, degV_, std::move(g)));
      spans.push_back({cols[k][0][l].u0, cols[k][0][l].u1, rows[0][k].u0, rows[0][k].u1});
    }
  }
  if (patchSpans) *patchSpans = std::move(spans);
  return out;
}

}  // namespace gestalt
