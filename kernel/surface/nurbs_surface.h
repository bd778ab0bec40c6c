// Non-uniform rational B-spline surfaces of any degree (tensor product of the curves in
// kernel/curve/bspline.h and nurbs.h): S(u,v) = Σ w_ij P_ij N_i,p(u) N_j,q(v) / Σ w_ij N_i,p N_j,q
// on [U_p, U_{nu}] x [V_q, V_{nv}]. A B-spline surface is the NURBS surface with all weights 1
// (the division is then by exactly 1). Evaluation by de Boor on the homogeneous rows, derivatives
// by the rational quotient rule; tessellation goes through the rational Bézier patches of the
// non-empty spans, which share their boundary control points exactly (crack-free meshes).
#pragma once

#include <vector>

#include "kernel/core/vec.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt {

class NurbsSurface {
 public:
  // countU x countV control points row-major (points[i * countV + j], i along u), one positive
  // weight each, knotsU of countU + degreeU + 1 values and knotsV likewise. Throws InvalidInput
  // (counts, non-finite values, non-positive weights, knot vectors as CheckKnotVector).
  NurbsSurface(int degreeU, int degreeV, int countU, int countV, const std::vector<Vec3>& points,
               const std::vector<double>& weights, std::vector<double> knotsU, std::vector<double> knotsV);
  // The polynomial B-spline surface (weights 1).
  static NurbsSurface BSpline(int degreeU, int degreeV, int countU, int countV, const std::vector<Vec3>& points,
                              std::vector<double> knotsU, std::vector<double> knotsV);

  int DegreeU() const { return degU_; }
  int DegreeV() const { return degV_; }
  int CountU() const { return nu_; }
  int CountV() const { return nv_; }
  const std::vector<double>& KnotsU() const { return ku_; }
  const std::vector<double>& KnotsV() const { return kv_; }
  const std::vector<Vec4>& Homogeneous() const { return h_; }
  // [U_p, U_nu] and [V_q, V_nv].
  std::pair<double, double> DomainU() const { return {ku_[degU_], ku_[nu_]}; }
  std::pair<double, double> DomainV() const { return {kv_[degV_], kv_[nv_]}; }

  Vec3 Evaluate(double u, double v) const;
  // Point, first and second derivatives, unit normal (with the limit at degenerate points, taken
  // from the Bézier patch containing (u, v)). Throws InvalidInput outside the domain.
  SurfacePoint Derivatives(double u, double v) const;
  // The rational Bézier patches of the non-empty spans, row-major (u-span major), each over
  // [0,1]²; patchSpans, when given, receives each patch's [u0,u1,v0,v1].
  std::vector<BezierSurface> BezierPatches(std::vector<std::array<double, 4>>* patchSpans = nullptr) const;

 private:
  NurbsSurface() = default;
  int degU_ = 0, degV_ = 0, nu_ = 0, nv_ = 0;
  std::vector<double> ku_, kv_;
  std::vector<Vec4> h_;
};

}  // namespace gestalt
