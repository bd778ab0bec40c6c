// Sweeps (lecture 8.2.2): a closed planar profile moved along a 3D path, optionally scaled or
// morphed into a second profile on the way; caps make a closed solid.
//
// Frames: rotation-minimizing frames by double reflection (Wang, Jüttler, Zheng, Liu 2008,
// "Computation of rotation minimizing frames"), which do not flip at inflection points and
// follow torsion without spinning; Frenet frames are available for comparison (they flip by π
// where the curvature passes through zero). A closed path spreads the RMF's closing mismatch
// evenly along the path.
// The exact surface: S(u, s) = O(u) + P.x N(u) + P.y B(u), P = scale(u) · morph(profile(s), u),
// with the frames of the output: Frenet frames of the path (where the curvature is not zero),
// or on each path interval [u_i, u_i+1] the rotation-minimizing frame transported from the
// output frame at u_i (the ODE N' = −(N·T')T), turned about the tangent linearly in u by the
// small angle gamma that meets the output frame at u_i+1 and, on a closed path, by the closing
// mismatch spread linearly in u. gamma is computed by a chain of 8 smallest rotations of the
// tangent over the interval, within a proven error (internal/rmf_turn.h: the chain's twist
// against the RMF, integrated, is at most k1 k2 δ³ / (6 (1 + cos k1 δ)) per sub-step δ = h/8,
// k1 >= |T'|, k2 >= |T''|), and enters the bound as |gamma| + that error.
// The bound (PROVEN, parameter-wise per side cell, so both ways): with S_p the surface of the
// profile polyline and L the bilinear interpolant of a cell's corners,
//   |S − T| <= |S − S_p| + |S_p − L| + |L − T| <= maxScale·profileBound + max_k sag_k + |twist|/4,
// profileBound the proven polyline bound (kernel/curve/draw.h, tol/2), sag_k <= h²/8 max|Q_k''|
// for each profile point's trajectory Q_k(u) (S_p − L is a convex combination of two
// trajectories' chord errors), and max|Q''| from proven interval bounds of the path's
// derivatives (internal/path_bounds.h: |O^(k)| for k <= 4, min|O'|, min|O' x O''|), giving
// |T'| <= |O''|/|O'|, |T''|, and the frame's turn rate ω about T relative to an RMF (Frenet: the
// torsion times the speed, and its derivative; RMF: (|gamma| + its error) / h plus the spread
// mismatch rate, ω' = 0 as both turns are linear in u): |N'| <= |T'| + ω, |N''| <= |T''| + |T'|² + 2ω|T'| + ω² + |ω'|. Every knot of the
// path is a sample; intervals whose bound exceeds tol/2 are halved (30 passes at most). Where
// the Frenet frame is undefined (zero curvature) the bound is infinite and reported as such.
// Self-intersection: refused with GeometryError when the profile reaches as far from the path as
// the path's smallest radius of curvature (a local fold; proven, internal/path_curvature.h: per
// interval of a path piece an upper bound of the curvature from the derivative bounds, intervals
// reaching 1/reach halved until a midpoint's exact curvature reaches it, which is refused with
// its parameter, or every bound is below it; still undecided after 65536 intervals is refused
// too; a corner, tangents at a knot's two sides or a closed path's seam more than 1e-9 rad
// apart, is refused first), and, when checkSelfIntersection is set, when the exact triangle-triangle test of
// Validate finds any intersection (a global one).
#pragma once

#include <optional>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/curve/nurbs.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {

struct Frame {
  Vec3 origin = Vec3::Zero();
  Vec3 tangent = Vec3::UnitZ();
  Vec3 normal = Vec3::UnitX();    // the profile's x axis
  Vec3 binormal = Vec3::UnitY();  // the profile's y axis
};

enum class FrameMethod { kRotationMinimizing, kFrenet };

// Frames at the given (increasing) path parameters. The first RMF normal is `initialNormal`
// made perpendicular to the tangent (or any perpendicular when it is zero or parallel).
std::vector<Frame> RotationMinimizingFrames(const Nurbs<3>& path, const std::vector<double>& params,
                                            const Vec3& initialNormal = Vec3::Zero());
// Frenet frames (normal along the curvature); where the curvature vanishes the previous normal
// is kept. Throws GeometryError if the path is straight at the first parameter.
std::vector<Frame> FrenetFrames(const Nurbs<3>& path, const std::vector<double>& params);
// The largest rotation about the tangent between consecutive frames, after transporting the
// first by the smallest rotation that takes its tangent to the next one's (radians, in [0, π]).
double MaxFrameTwist(const std::vector<Frame>& frames);

struct SweepOptions {
  Tolerance tolerance = {};
  FrameMethod frames = FrameMethod::kRotationMinimizing;
  double startScale = 1.0;                 // profile scale at the path start ...
  double endScale = 1.0;                   // ... and end (linear in the path parameter)
  std::optional<Nurbs<2>> endProfile = {}; // morph target (same parameter domain), closed
  bool caps = true;                        // close both ends (ignored for a closed path)
  bool checkSelfIntersection = true;       // run the exact global test on the result
  Vec3 initialNormal = Vec3::Zero();
};

// Sweeps a closed profile (in the frame's (normal, binormal) plane) along the path. Throws
// InvalidInput for an open profile or bad options, GeometryError for a self-intersecting result.
Tessellated Sweep(const Nurbs<2>& profile, const Nurbs<3>& path, const SweepOptions& options = {});

}  // namespace gestalt
