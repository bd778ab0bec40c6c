#include "kernel/surface/bicubic_patch.h"

#include <vector>

#include "kernel/core/error.h"
#include "kernel/curve/basis_matrix.h"

namespace gestalt {

Mat4 CubicBasisMatrix(CubicBasis basis) {
  switch (basis) {
    case CubicBasis::kHermite: return HermiteBasisMatrix();
    case CubicBasis::kBezier: return BezierBasisMatrix();
    case CubicBasis::kBSpline: return UniformBSplineBasisMatrix();
  }
  throw InvalidInput("CubicBasisMatrix: unknown basis");
}

namespace {
Vec4 PowerVector(double x, int k) {
  switch (k) {
    case 0: return {x * x * x, x * x, x, 1.0};
    case 1: return {3.0 * x * x, 2.0 * x, 1.0, 0.0};
    case 2: return {6.0 * x, 2.0, 0.0, 0.0};
    case 3: return {6.0, 0.0, 0.0, 0.0};
    default: return Vec4::Zero();
  }
}
}  // namespace

Vec3 BicubicPatch::Evaluate(double s, double t, int ds, int dt) const {
  const Mat4 m = CubicBasisMatrix(basis);
  const Vec4 ms = m * PowerVector(s, ds);  // M S
  const Vec4 mt = m * PowerVector(t, dt);  // M T, so Tᵀ Mᵀ = (M T)ᵀ
  Vec3 q = Vec3::Zero();
  for (int c = 0; c < 3; ++c) {
    Mat4 gc;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) gc(i, j) = g[i][j][c];
    q[c] = mt.dot(gc * ms);
  }
  return q;
}

SurfacePoint BicubicPatch::Derivatives(double s, double t) const {
  SurfacePoint r;
  r.point = Evaluate(s, t);
  r.du = Evaluate(s, t, 1, 0);
  r.dv = Evaluate(s, t, 0, 1);
  r.duu = Evaluate(s, t, 2, 0);
  r.duv = Evaluate(s, t, 1, 1);
  r.dvv = Evaluate(s, t, 0, 2);
  r.normal = ToBezier().Normal(s, t);
  return r;
}

BicubicPatch BicubicPatch::InBasis(CubicBasis target) const {
  const Mat4 x = CubicBasisMatrix(basis) * CubicBasisMatrix(target).inverse();
  BicubicPatch out;
  out.basis = target;
  for (int c = 0; c < 3; ++c) {
    Mat4 gc;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) gc(i, j) = g[i][j][c];
    const Mat4 gb = x.transpose() * gc * x;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) out.g[i][j][c] = gb(i, j);
  }
  return out;
}

BezierSurface BicubicPatch::ToBezier() const {
  const BicubicPatch b = basis == CubicBasis::kBezier ? *this : InBasis(CubicBasis::kBezier);
  std::vector<Vec3> pts;
  pts.reserve(16);
  for (int i = 0; i < 4; ++i)      // along u = s: column index of G̃
    for (int j = 0; j < 4; ++j) pts.push_back(b.g[j][i]);  // along v = t: row index
  return BezierSurface(3, 3, std::move(pts));
}

}  // namespace gestalt
