// Sweeps (lecture 8.2.2): a closed planar profile moved along a 3D path, optionally scaled or
// morphed into a second profile on the way; caps make a closed solid.
//
// Frames: rotation-minimizing frames by double reflection (Wang, Jüttler, Zheng, Liu 2008,
// "Computation of rotation minimizing frames"), which do not flip at inflection points and
// follow torsion without spinning; Frenet frames are available for comparison (they flip by π
// where the curvature passes through zero). A closed path spreads the RMF's closing mismatch
// evenly along the path.
// The bound: the profile polyline is within tol/2 of the profile (proven, kernel/curve/draw.h),
// times the largest scale; the path is sampled until the trajectory of every profile sample
// deviates from its chord by <= tol/2 at interval midpoints and quarter points (SAMPLED, not
// proven). chordalError reports their sum.
// Self-intersection: refused with GeometryError when the profile reaches farther from the path
// than the path's smallest radius of curvature (a local fold), and, when checkSelfIntersection
// is set, when the exact triangle-triangle test of Validate finds any intersection (a global one).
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
