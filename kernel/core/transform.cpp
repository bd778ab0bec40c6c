#include "kernel/core/transform.h"

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"

namespace gestalt {

Transform::Transform() : m_(Mat4::Identity()), mInv_(Mat4::Identity()) {}

namespace {

// 2^-e for the power of two 2^e just above the largest entry's magnitude (1 for a zero matrix):
// multiplying by it is exact, and brings the entries to [0.5, 1) at most.
template <class M>
double UnitScale(const M& m) {
  int e = 0;
  const double big = m.cwiseAbs().maxCoeff();
  if (big > 0.0) std::frexp(big, &e);
  return std::ldexp(1.0, -e);
}

}  // namespace

Transform Transform::FromMatrix(const Mat4& m) {
  if (!m.allFinite()) throw InvalidInput("Transform::FromMatrix: matrix has NaN or Inf entries");
  Mat4 inv;
  bool invertible = false;
  double det = 0.0;
  m.computeInverseAndDetWithCheck(inv, det, invertible, 0.0);
  if (invertible && inv.allFinite() && det != 0.0) return Transform(m, inv);
  // The determinant under- or overflowed (a uniform scale by 1e-300: 1e-900)? Invert at unit
  // scale (an exact power-of-two scaling of the linear part), so a transform is judged
  // singular relative to its own size.
  const bool affine = m(3, 0) == 0.0 && m(3, 1) == 0.0 && m(3, 2) == 0.0 && m(3, 3) == 1.0;
  if (affine) {
    const Mat3 linear = m.topLeftCorner<3, 3>();
    const double s = UnitScale(linear);
    Mat3 scaledInverse;
    (linear * s).computeInverseAndDetWithCheck(scaledInverse, det, invertible, 0.0);
    const Mat3 linearInverse = scaledInverse * s;  // (s L)^-1 s = L^-1
    inv = Mat4::Identity();
    inv.topLeftCorner<3, 3>() = linearInverse;
    inv.block<3, 1>(0, 3) = -(linearInverse * m.block<3, 1>(0, 3));
  } else {
    const double s = UnitScale(m);
    (m * s).computeInverseAndDetWithCheck(inv, det, invertible, 0.0);
    inv *= s;
  }
  if (!invertible || !inv.allFinite() || det == 0.0) {
    throw InvalidInput("Transform::FromMatrix: matrix is singular (determinant 0, also at unit scale)");
  }
  return Transform(m, inv);
}

Transform Transform::Translate(const Vec3& d) {
  if (!d.allFinite()) throw InvalidInput("Transform::Translate: offset is not finite");
  Mat4 m = Mat4::Identity(), inv = Mat4::Identity();
  m.block<3, 1>(0, 3) = d;
  inv.block<3, 1>(0, 3) = -d;
  return Transform(m, inv);
}

Transform Transform::Scale(double s) { return Scale(Vec3(s, s, s)); }

Transform Transform::Scale(const Vec3& s) {
  if (!s.allFinite() || s.x() == 0.0 || s.y() == 0.0 || s.z() == 0.0) {
    throw InvalidInput("Transform::Scale: every factor must be finite and non-zero");
  }
  Mat4 m = Mat4::Identity(), inv = Mat4::Identity();
  for (int i = 0; i < 3; ++i) {
    m(i, i) = s[i];
    inv(i, i) = 1.0 / s[i];
  }
  return Transform(m, inv);
}

Transform Transform::Rotate(double radians, const Vec3& axis) {
  const double len = axis.norm();
  if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(radians)) {
    throw InvalidInput("Transform::Rotate: axis must be a finite non-zero vector and the angle finite");
  }
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(radians, axis / len).toRotationMatrix();
  // Exact quarter turns about a coordinate axis: remove the 6e-17 residues of cos(pi/2) so
  // that unit cubes rotated by 90 degrees stay on the integer lattice.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(m(i, j)) < 1e-16) m(i, j) = 0.0;
  Mat4 inv = Mat4::Identity();
  inv.block<3, 3>(0, 0) = m.block<3, 3>(0, 0).transpose();
  return Transform(m, inv);
}

Transform Transform::RotateDegrees(double degrees, const Vec3& axis) {
  return Rotate(degrees * std::numbers::pi / 180.0, axis);
}

Transform Transform::RotateAbout(double radians, const Vec3& point, const Vec3& axis) {
  return Translate(point) * Rotate(radians, axis) * Translate(-point);
}

Transform Transform::Mirror(const Vec3& normal) {
  const double len = normal.norm();
  if (!(len > 0.0) || !std::isfinite(len)) {
    throw InvalidInput("Transform::Mirror: plane normal must be a finite non-zero vector");
  }
  const Vec3 n = normal / len;
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) = Mat3::Identity() - 2.0 * n * n.transpose();
  return Transform(m, m);  // a reflection is its own inverse
}

Transform Transform::operator*(const Transform& rhs) const {
  return Transform(m_ * rhs.m_, rhs.mInv_ * mInv_);
}

Transform Transform::Inverse() const { return Transform(mInv_, m_); }

Vec3 Transform::Point(const Vec3& p) const {
  const Vec4 h = m_ * Vec4(p.x(), p.y(), p.z(), 1.0);
  if (h.w() == 1.0) return h.head<3>();
  return h.head<3>() / h.w();
}

Vec3 Transform::Vector(const Vec3& v) const { return m_.block<3, 3>(0, 0) * v; }

Vec3 Transform::Normal(const Vec3& n) const { return mInv_.block<3, 3>(0, 0).transpose() * n; }

bool Transform::IsAffine() const {
  return m_(3, 0) == 0.0 && m_(3, 1) == 0.0 && m_(3, 2) == 0.0 && m_(3, 3) == 1.0;
}

bool Transform::SwapsHandedness() const {
  const Mat3 linear = m_.block<3, 3>(0, 0);
  return (linear * UnitScale(linear)).determinant() < 0.0;  // a 1e-300 mirror's determinant underflows unscaled
}

}  // namespace gestalt
