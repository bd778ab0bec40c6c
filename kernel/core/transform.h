// Transform: a 4x4 homogeneous matrix with its inverse (section 4.2.4 of the lecture).
//
// Composition reads right to left, as in the lecture and pbrt: (A * B) applies B first.
// Name transforms for what they map between, e.g. `worldFromPart`, so a wrong order shows.
// Points, vectors and normals are transformed by different functions: a point gets the
// translation and the projective divide, a vector only the linear part, a normal the inverse
// transpose (so it stays perpendicular to tangents under non-uniform scale).
#pragma once

#include "kernel/core/vec.h"

namespace gestalt {

class Transform {
 public:
  Transform();  // identity

  // A general 4x4 matrix; throws InvalidInput if it is singular or not finite.
  static Transform FromMatrix(const Mat4& m);
  static Transform Translate(const Vec3& d);
  static Transform Scale(double s);
  static Transform Scale(const Vec3& s);  // throws InvalidInput on a zero factor
  // Rotation by `radians` about `axis` through the origin (right-handed: counter-clockwise
  // looking against the axis). Throws InvalidInput on a zero axis.
  static Transform Rotate(double radians, const Vec3& axis);
  static Transform RotateDegrees(double degrees, const Vec3& axis);
  // Rotation about an axis through `point`.
  static Transform RotateAbout(double radians, const Vec3& point, const Vec3& axis);
  // Reflection in the plane through the origin with normal `normal` (need not be unit).
  static Transform Mirror(const Vec3& normal);

  Transform operator*(const Transform& rhs) const;  // apply rhs first, then *this
  Transform Inverse() const;

  Vec3 Point(const Vec3& p) const;    // affine or projective (divides by w)
  Vec4 Homogeneous(const Vec4& p) const { return m_ * p; }
  Vec3 Vector(const Vec3& v) const;   // linear part only
  Vec3 Normal(const Vec3& n) const;   // inverse transpose, not normalized

  const Mat4& Matrix() const { return m_; }
  const Mat4& InverseMatrix() const { return mInv_; }
  bool IsIdentity() const { return m_ == Mat4::Identity(); }
  bool IsAffine() const;
  // True when the linear part has a negative determinant: a mesh transformed by it must
  // reverse its triangles to stay outward-oriented.
  bool SwapsHandedness() const;

 private:
  Transform(const Mat4& m, const Mat4& mInv) : m_(m), mInv_(mInv) {}
  Mat4 m_;
  Mat4 mInv_;
};

}  // namespace gestalt
