// Helpers shared by the primitive tessellators (primitives.cpp, primitives_sphere.cpp; the
// measured angle also by the subdivision limit).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// Throws InvalidInput unless `value` is positive and finite.
void CheckPositive(double value, const char* name, const char* where);

// Checks the tolerance (CheckTolerance) and that tol.chordal is below `size`, the radius the
// chordal error is measured against, and not below eps::kMinRelativeChordal of it.
void CheckRoundTolerance(const Tolerance& tol, double size, const char* where);

// The sag of a chord spanning an angle 2 pi / n on a circle of radius r: r (1 - cos(pi / n)),
// evaluated as 2 r sin^2(pi / 2n) so it keeps its digits for large n.
double CircleSag(double r, int n);

// The smallest n >= 3 with CircleSag(r, n) <= chordal; throws InvalidInput (naming `where`)
// when that exceeds eps::kMaxSegments.
int CircleSegments(double r, double chordal, const char* where);

// The smallest n >= 3 with 2 pi / n <= angle (angle > 0), or 3 when angle <= 0; throws
// InvalidInput when that exceeds eps::kMaxSegments.
int AngleSegments(double angle, const char* where);

// Largest angle (radians) between the normals of two triangles sharing an edge and carrying
// the same faceId (edges between different faceIds are feature edges of the exact shape, not
// tessellation error). Exact over the mesh, not sampled; uses atan2 so coplanar pairs give 0.
// `featureEdges` (sorted keys EdgeKey(a, b)) are left out as well.
double MaxNormalAngle(const Mesh& mesh, const std::vector<std::uint64_t>& featureEdges = {});

// Calls fn(f, g, angle) for every pair of triangles f, g that MaxNormalAngle measures.
void ForEachNeighbourPair(const Mesh& mesh, const std::vector<std::uint64_t>& featureEdges,
                          const std::function<void(std::uint32_t, std::uint32_t, double)>& fn);

// The key of the undirected edge {a, b}: (lower << 32) | upper.
inline std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

// (cos, sin) of 2 pi i / n, reduced to the first octant so that the quarter points are exact
// ((1, 0), (0, 1), ...) and points symmetric about the axes or the diagonals are exactly so.
Vec2 UnitCircle(long i, long n);

// The smallest segment count n >= 3 with CircleSag(r, n) <= chordal, or 0 when that exceeds
// eps::kMaxSegments (for searches that must not throw).
int CircleSegmentsOrZero(double r, double chordal);

// Throws InvalidInput when a primitive would have more than kMaxPrimitiveTriangles triangles.
void CheckTriangleCount(double triangles, const char* where);

}  // namespace gestalt::internal
