// The angle between a rotation-minimizing frame transported over a path interval and a given
// frame at the interval's end, with a proven bound of the computed angle's error (the sweep's
// RMF frames, sweep.h).
// The RMF normal N solves N' = −(N·T')T: it is the parallel transport of N along the tangent
// indicatrix T(u) on the unit sphere. The computed frame M is the chain of smallest rotations
// (about T(u_j) x T(u_j+1)) over `steps` equal sub-steps. On a sub-step from u_j, with t0 =
// T(u_j), M(u) = Rot(t0 -> T(u)) M(u_j) turns about T relative to an RMF at the rate
// ω_M = f / (1 + cos θ), f = t0·(T x T'), θ = ∠(t0, T(u)) (Gauss–Bonnet: the thin geodesic
// triangle t0, T(u), T(u + du) has area (1 − cos θ) dφ, and dφ = f du / sin²θ). f(u_j) = 0 and
// f' = t0·(T x T'') = (t0 − T)·(T x T''), so |f| <= k1 k2 (u − u_j)²/2 and θ <= k1 (u − u_j),
// k1 >= |T'|, k2 >= |T''| over the interval: the sub-step adds at most
// k1 k2 δ³ / (6 (1 + cos(k1 δ))) (δ the sub-step, k1 δ < π), and the errors of the sub-steps
// add (both maps are rotations taking T(u_j) to T(u_j+1)). Plus 1e-14 rad per step for rounding.
#pragma once

#include <functional>

#include "kernel/core/vec.h"

namespace gestalt::internal {

struct RmfTurn {
  double gamma = 0.0;  // the rotation about T(b) taking the transported normal to normalB (radians)
  double error = 0.0;  // proven bound of |gamma − the exact RMF's rotation| (infinite if k1 δ >= π)
};

// tangent: the path's unit tangent; normalA ⟂ T(a), normalB ⟂ T(b) unit; k1, k2: upper bounds of
// |T'| and |T''| over [a, b].
RmfTurn TransportedTurn(const std::function<Vec3(double)>& tangent, double a, double b, const Vec3& normalA,
                        const Vec3& normalB, double k1, double k2, int steps = 8);

}  // namespace gestalt::internal
