// Symmetric Hausdorff distance between two triangle meshes, with a guaranteed error bound.
//
// h(A, B) = max over points a of A of the distance from a to B; the symmetric distance is
// max(h(A, B), h(B, A)). The result brackets the exact value: lower <= exact <= upper, and
// upper - lower <= the requested error (unless the work limit stops it first, which the
// result says). Triangles of A are refined only where the bound is not yet tight: the
// distance to one triangle of B is convex over a triangle of A, so its maximum is at a corner.
#pragma once

#include "kernel/mesh/mesh.h"

namespace gestalt {

struct HausdorffOptions {
  // Requested accuracy: upper - lower <= max(absoluteError, relativeError * bbox diagonal of
  // both meshes together).
  double relativeError = 1e-4;
  double absoluteError = 0.0;
  std::size_t maxRefinements = 50'000'000;  // work limit (sub-triangles examined)
};

struct HausdorffResult {
  double lower = 0.0;   // attained: the distance of an actual point, `from`, to the other mesh
  double upper = 0.0;   // proven upper bound
  double value() const { return 0.5 * (lower + upper); }
  double bound() const { return 0.5 * (upper - lower); }  // |value - exact| <= bound
  Vec3 from = Vec3::Zero();   // the point where the lower bound is attained
  bool converged = true;      // false when maxRefinements stopped the refinement
};

// One-sided h(from, to). Both meshes must be non-empty; throws InvalidInput otherwise.
HausdorffResult OneSidedHausdorff(const Mesh& from, const Mesh& to, const HausdorffOptions& options = {});
HausdorffResult SymmetricHausdorff(const Mesh& a, const Mesh& b, const HausdorffOptions& options = {});

}  // namespace gestalt
