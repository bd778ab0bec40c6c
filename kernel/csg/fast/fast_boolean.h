// The fast boolean engine: regularized union, intersection and difference of two closed,
// outward, 2-manifold (by indices) triangle meshes in double precision, topologically robust
// by construction (kernel/csg/fast/README.md). Internal to kernel/csg; Solid's booleans call it
// with BooleanEngine::kFast.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "kernel/csg/internal/boolean_op.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// A mesh as the fast engine keeps it between operations: closed and 2-manifold by its indices,
// outward; `planes[t]` is triangle t's plane class (triangles of one class lie in one plane up
// to the rounding of constructed points: the pieces of one input face, or coplanar neighbours
// of the input). faceIds are filled. `constructed[v]` (empty: all false): vertex v was made
// by a fast boolean or moved by rounding a transform, so its triangles may carry rounding
// defects (degenerate, folded) that the exit check repairs; the others are input vertices.
struct FastMesh {
  Mesh mesh;
  std::vector<std::uint32_t> planes;
  std::vector<char> constructed;
};

// The largest absolute coordinate: the scale the engine's epsilon is relative to.
double LargestCoordinate(const Mesh& mesh);

// Plane classes of a mesh: neighbours across an edge with all four corners exactly coplanar and
// the same orientation share a class.
std::vector<std::uint32_t> ClassifyPlanes(const Mesh& mesh);

// What a fast boolean reports besides its result.
struct FastBooleanStats {
  std::size_t crossings = 0;      // edge-face crossings of both operands
  std::size_t splitFaces = 0;     // input triangles cut by the other surface
  const char* failure = nullptr;  // why FastBoolean returned nullopt
};

// The regularized `op` of a and b. nullopt when the engine's decisions do not close up into a
// manifold (a combination of degeneracies the perturbation does not cover); the caller then
// uses the exact engine. The result is 2-manifold and closed by its indices; its geometry may
// carry degenerate triangles where the operands' surfaces coincide (coincident constructed
// points), which the caller removes (kernel/csg/fast/cleanup.h).
std::optional<FastMesh> FastBoolean(BooleanOp op, const FastMesh& a, const FastMesh& b, FastBooleanStats* stats = nullptr);

}  // namespace gestalt::internal
