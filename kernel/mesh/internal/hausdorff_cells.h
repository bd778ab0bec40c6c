// The upper bound of one sub-triangle in the Hausdorff refinement (internal; the algorithm
// note is in hausdorff_cells.cpp, the refinement in kernel/mesh/hausdorff.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh/internal/triangle_bvh.h"

namespace gestalt::internal {

// A point of A with its distance to B: the corners of the sub-triangles.
struct DistanceSample {
  Vec3 p;
  double d2 = 0.0;        // squared distance to B
  std::uint32_t tri = 0;  // a closest triangle of B (tree order)
};

// A sub-triangle of A (corners are sample indices) with its upper bound.
struct HausdorffCell {
  double upper = 0.0;              // >= max over the sub-triangle of the distance to B
  std::uint32_t corner[3] = {0, 0, 0};
  std::uint32_t best = 0;          // the triangle of B that gave the single-triangle bound
  bool operator<(const HausdorffCell& o) const { return upper < o.upper; }
};

// max over T of min_i |p - v_i|: the circumradius of an acute triangle; for a right or
// obtuse (or degenerate) one at most half the longest edge, since T lies in the disc on it.
double CoverRadius(const Vec3& p0, const Vec3& p1, const Vec3& p2);

// Computes HausdorffCell::upper against the triangles of B.
class CellBounds {
 public:
  explicit CellBounds(const TriangleBvh& to) : to_(to) {}

  // The cell with corners i0, i1, i2 of `samples`. `inherited` is a candidate triangle of B
  // (the parent's best). Bounds are tried cheapest first and the work stops once one is at
  // most `target` (the cell will be settled anyway); target <= 0 computes them all.
  HausdorffCell Make(const std::vector<DistanceSample>& samples, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2,
            std::uint32_t inherited, double target) const;

 private:
  struct Walk;  // the boundary walk of the split bound
  double SplitBound(const DistanceSample* const s[3], double cap2, double target2) const;
  void EdgeCuts(Walk& w, const Vec3& p, std::uint32_t ta, const Vec3& q, std::uint32_t tb, int depth) const;
  bool CommonVertexPoint(const Walk& w, const DistanceSample* const s[3], Vec3& y) const;

  const TriangleBvh& to_;
};

}  // namespace gestalt::internal
