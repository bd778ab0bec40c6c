// Symmetric Hausdorff distance between two triangle meshes, with a guaranteed error bound.
//
// h(A, B) = max over points a of A of the distance from a to B; the symmetric distance is
// max(h(A, B), h(B, A)). The result brackets the exact value: lower <= exact <= upper, and
// upper - lower <= the requested error (unless the work limit stops it first, which the
// result says). Triangles of A are refined only where the bound is not yet tight: the
// distance to one triangle of B is convex over a triangle of A, so its maximum is at a corner.
//
// What is bounded: the exact distance between the triangles as point sets (each triangle the
// closed convex hull of its corners; a degenerate triangle of the target counts as the segment
// or point it is; vertices no triangle uses are ignored). Both ends include an allowance for
// floating-point rounding (eps::kHausdorffRoundoff times the largest coordinate), so the bracket is
// never asked to be narrower than a few times that allowance.
#pragma once

#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

struct HausdorffOptions {
  // Requested accuracy: upper - lower <= max(absoluteError, relativeError * bbox diagonal of
  // both meshes together, 2 * distanceRelativeError * lower). The last term gives
  // bound() <= distanceRelativeError * value() whatever the scale (`gestalt compare` asks for 1%).
  double relativeError = 1e-4;
  double absoluteError = 0.0;
  double distanceRelativeError = 0.0;
  // Work limit: sub-triangles created by refinement (4 per split). The input triangles are
  // always examined, so 0 gives the bound from the corners alone.
  std::size_t maxRefinements = 50'000'000;
};

struct HausdorffResult {
  double lower = 0.0;   // attained: the distance of an actual point, `from`, to the other mesh,
                        // less the rounding allowance (and at least 0)
  double upper = 0.0;   // proven upper bound (with the rounding allowance)
  double value() const { return 0.5 * (lower + upper); }
  double bound() const { return 0.5 * (upper - lower); }  // |value - exact| <= bound
  Vec3 from = Vec3::Zero();   // the point where the lower bound is attained (on either mesh)
  bool converged = true;      // false when maxRefinements stopped the refinement
  std::size_t refinements = 0;  // sub-triangles created (the work done)
};

// One-sided h(from, to). Both meshes must be non-empty; throws InvalidInput otherwise.
HausdorffResult OneSidedHausdorff(const Mesh& from, const Mesh& to, const HausdorffOptions& options = {});
// max(h(a, b), h(b, a)): lower and upper are the larger of the two directions' bounds.
HausdorffResult SymmetricHausdorff(const Mesh& a, const Mesh& b, const HausdorffOptions& options = {});

// Unsigned distance from each point to the nearest point of `to`'s triangles (same semantics
// as above), computed in parallel with the bounding-volume hierarchy Hausdorff uses. Throws
// InvalidInput for a mesh without triangles or a non-finite point.
std::vector<double> PointDistances(const std::vector<Vec3>& points, const Mesh& to);

}  // namespace gestalt
