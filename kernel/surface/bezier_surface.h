// Bézier surfaces of any degree (lecture 9.2.1 generalised), polynomial or rational:
// S(u,v) = Σ w_ij P_ij B_i,m(u) B_j,n(v) / Σ w_ij B_i,m(u) B_j,n(v), (u, v) ∈ [0,1]².
// Stored in homogeneous form (w P, w); a polynomial surface has all weights exactly 1, so its
// evaluation divides by 1 and is exact polynomial de Casteljau. Weights must be positive: then
// the surface is a convex combination of its control points (the tessellation bound relies on it).
#pragma once

#include <vector>

#include "kernel/core/vec.h"

namespace gestalt {

// A point of a surface with its first and second partial derivatives and the unit normal.
struct SurfacePoint {
  Vec3 point = Vec3::Zero();
  Vec3 du = Vec3::Zero();
  Vec3 dv = Vec3::Zero();
  Vec3 duu = Vec3::Zero();
  Vec3 duv = Vec3::Zero();
  Vec3 dvv = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit; at a degenerate point the limit normal (see Normal)
};

class BezierSurface {
 public:
  // Control grid of (degreeU+1) x (degreeV+1) points, row-major: points[i * (degreeV+1) + j] is
  // P_ij, i along u. Throws InvalidInput on a wrong count, a negative degree or a non-finite point.
  BezierSurface(int degreeU, int degreeV, std::vector<Vec3> points);
  // Rational: one positive finite weight per point (InvalidInput otherwise, naming the index).
  BezierSurface(int degreeU, int degreeV, const std::vector<Vec3>& points, const std::vector<double>& weights);
  // From homogeneous control points (w P, w); every w must be positive.
  static BezierSurface FromHomogeneous(int degreeU, int degreeV, std::vector<Vec4> homogeneous);

  int DegreeU() const { return degU_; }
  int DegreeV() const { return degV_; }
  bool IsRational() const;
  const std::vector<Vec4>& Homogeneous() const { return h_; }
  const Vec4& H(int i, int j) const { return h_[static_cast<std::size_t>(i * (degV_ + 1) + j)]; }
  Vec3 ControlPoint(int i, int j) const { const Vec4& q = H(i, j); return q.head<3>() / q.w(); }
  std::vector<Vec3> ControlPoints() const;

  // S(u, v) by tensor de Casteljau (v first, then u).
  Vec3 Evaluate(double u, double v) const;
  // The point and the first partial derivatives (fast: one pass of de Casteljau).
  void FirstDerivatives(double u, double v, Vec3& point, Vec3& du, Vec3& dv) const;
  // Point, first and second derivatives, and the unit normal.
  SurfacePoint Derivatives(double u, double v) const;
  // The partial derivative ∂^(k+l) S / ∂u^k ∂v^l (rational quotient rule, Leibniz).
  Vec3 Derivative(double u, double v, int k, int l) const;
  // The unit normal along Su x Sv. Where Su x Sv vanishes (a collapsed edge, as at the
  // teapot's lid and bottom, or a corner with parallel tangents) the limit normal from higher
  // derivatives: a vanishing Su at v = v0 is replaced by ±Suv (then ±Suvv / 2, ...), the sign
  // that of (v − v0) on the inside; likewise for Sv. Never NaN or zero: a patch whose normal
  // has no limit there (a fully degenerate patch) gets the normal of the nearest regular point
  // found towards the patch centre, or +z if there is none.
  Vec3 Normal(double u, double v) const;

  // The piece over [u0,u1] x [v0,v1] reparametrised to [0,1]² (exact up to rounding).
  BezierSurface SubPatch(double u0, double u1, double v0, double v1) const;
  // The boundary curve's homogeneous control points: edge 0: v = 0, 1: u = 1, 2: v = 1, 3: u = 0;
  // edges 0 and 2 run along u, 1 and 3 along v, each in increasing parameter.
  std::vector<Vec4> EdgeHomogeneous(int edge) const;
  // The surface with every control point mapped by the affine map x -> a x + b.
  BezierSurface Transformed(const Mat3& a, const Vec3& b) const;
  // Same surface with u and v exchanged (and hence the normal reversed).
  BezierSurface Transposed() const;
  // Largest distance between control points (a size for relative tolerances).
  double ControlDiameter() const;

 private:
  struct Unchecked {};
  BezierSurface(Unchecked, int degU, int degV, std::vector<Vec4> h) : degU_(degU), degV_(degV), h_(std::move(h)) {}
  int degU_;
  int degV_;
  std::vector<Vec4> h_;
};

}  // namespace gestalt
