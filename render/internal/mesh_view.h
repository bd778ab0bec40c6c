// A mesh as one view sees it (namespace gestalt::internal): which triangles face the eye, which
// are degenerate, the edges with their triangles, and whether the mesh is closed (so back
// faces may be culled, lecture 6.2.2). Shared by edge extraction, hidden-line removal and the
// painter's algorithm.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/edges.h"

namespace gestalt::internal {

// The eye in world coordinates (perspective) or the unit direction toward the eye (parallel).
struct EyeFrame {
  bool perspective = false;
  Vec3 eye = Vec3::Zero();
  Vec3 towardEye = Vec3::UnitZ();
};
EyeFrame EyeOf(const Camera& camera);

// An undirected edge of the non-degenerate triangles, vertices welded by exact position.
struct ViewEdge {
  std::uint32_t a = 0;  // vertex indices (of the first triangle that uses the edge)
  std::uint32_t b = 0;
  std::uint32_t faces[2] = {0, 0};  // the first two triangles on it
  std::uint32_t faceCount = 0;      // 1 boundary, 2 manifold, more: non-manifold
  bool consistent = true;           // two triangles that traverse it in opposite directions
};

struct MeshView {
  const Mesh* mesh = nullptr;
  std::vector<Vec3> normals;          // (b - a) x (c - a), not normalized; zero when degenerate
  std::vector<std::int8_t> facing;    // +1 faces the eye, -1 away, 0 edge-on or degenerate
  std::vector<std::uint8_t> degenerate;  // 1 when the corners are collinear (exact test)
  std::vector<ViewEdge> edges;
  bool closed = false;  // every edge has two consistently oriented non-degenerate triangles
  // Back faces may be culled (6.2.2): closed, and wholly in front of the near plane (an eye
  // inside the solid, or a near plane cutting it, shows its inside).
  bool cullBackFaces = false;
};

// Builds the view of `mesh` (which must outlive the result) from `camera`.
MeshView ViewMesh(const Mesh& mesh, const Camera& camera);

// Facing of a triangle with unnormalized normal n and a corner p: +1, -1 or 0 (edge-on within
// rounding of the view direction, or exactly for a perspective eye).
int Facing(const EyeFrame& eye, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n);

// The edges to draw of already built views (FeatureEdges without rebuilding the views).
std::vector<FeatureEdge> ClassifyEdges(const std::vector<MeshView>& views, const EdgeOptions& options);

}  // namespace gestalt::internal
