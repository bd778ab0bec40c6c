// Parametrised bicubic patches in matrix form (lecture 9.2): Q(s,t) = Tᵀ · Mᵀ · G̃ · M · S with
// S = (s³, s², s, 1)ᵀ, T = (t³, t², t, 1)ᵀ, per coordinate, for the Hermite, Bézier and uniform
// B-spline basis matrices of kernel/curve/basis_matrix.h.
//
// G̃(i, j) (i = row, along t; j = column, along s) is the j-th geometry vector of the s-curves,
// itself moving along t with geometry i. For Bézier, G̃(i, j) = P_ij, the control point in row i
// (t) and column j (s). For Hermite, with (P1, P4, R1, R4) in each direction:
//   G̃ = [ Q(0,0)   Q(1,0)   Qs(0,0)   Qs(1,0)  ]      (Q(s, t); Qs, Qt, Qst partials)
//       [ Q(0,1)   Q(1,1)   Qs(0,1)   Qs(1,1)  ]
//       [ Qt(0,0)  Qt(1,0)  Qst(0,0)  Qst(1,0) ]
//       [ Qt(0,1)  Qt(1,1)  Qst(0,1)  Qst(1,1) ]
// For the B-spline basis, G̃ is a 4 x 4 window of a uniform control grid.
#pragma once

#include <array>

#include "kernel/core/vec.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt {

enum class CubicBasis { kHermite, kBezier, kBSpline };

// M_H, M_B or M_BS.
Mat4 CubicBasisMatrix(CubicBasis basis);

struct BicubicPatch {
  CubicBasis basis = CubicBasis::kBezier;
  std::array<std::array<Vec3, 4>, 4> g{};  // g[i][j] = G̃(i, j): i along t, j along s

  // The k-th s- and l-th t-derivative (k, l <= 3) of Q at (s, t), by the matrix form.
  Vec3 Evaluate(double s, double t, int ds = 0, int dt = 0) const;
  // Point, derivatives (du = ∂/∂s, dv = ∂/∂t) and normal (Qs x Qt, with the limit at a
  // collapsed edge, via the Bézier form).
  SurfacePoint Derivatives(double s, double t) const;
  // The same surface in another basis: G̃_b = Xᵀ G̃_a X with X = M_a M_b⁻¹.
  BicubicPatch InBasis(CubicBasis target) const;
  // The Bézier surface with u = s, v = t (control point (i along u, j along v) = G̃_B(j, i)).
  BezierSurface ToBezier() const;
};

}  // namespace gestalt
