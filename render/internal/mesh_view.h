// A mesh as one view sees it (namespace gestalt::internal): its planar facets, which of them
// face the eye, which triangles are degenerate, the edges with their triangles, and whether the
// mesh is closed (so back faces may be culled, lecture 6.2.2). Shared by edge extraction,
// hidden-line removal and the painter's algorithm.
//
// Planar facets make the drawing independent of how a flat polygon is split into triangles:
// a boolean's output splits a cylinder's side quad into long slivers whose own normals are
// rounding noise (heights of 1e-16 on a part of size 20, measured on sphere minus cylinders at
// $fn = 128), which made edges inside the quad look like creases and silhouettes. Triangles
// are grown into facets from the largest one (best conditioned plane) across manifold,
// consistently oriented edges while all three corners lie within kPlanarRelative of the
// mesh's bounding-box diagonal of the seed's plane; every triangle of a facet then carries the
// seed's normal and facing, and an edge inside a facet is never drawn.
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

// Sentinel for "no facet" (degenerate triangles).
inline constexpr std::uint32_t kNoFacet = 0xffffffffu;

// Corners within this fraction of the bounding-box diagonal of a facet's plane lie in it: far
// above the rounding of constructed coordinates (~1e-16 relative), far below the deviation of
// neighbouring triangles of a curved tessellation (the far corner lies about 8 x chordal off
// its neighbour's plane: a sphere would need 1e9 triangles to come within this; the smallest
// real triangle height of sphere minus cylinders at $fn = 256 is 1e-5 of its size).
inline constexpr double kPlanarRelative = 1e-9;

struct MeshView {
  const Mesh* mesh = nullptr;
  // Per triangle, of its facet: the seed triangle's (b - a) x (c - a), not normalized; zero
  // when degenerate.
  std::vector<Vec3> normals;
  std::vector<std::int8_t> facing;    // of its facet: +1 faces the eye, -1 away, 0 edge-on or degenerate
  std::vector<std::uint8_t> degenerate;  // 1 when the corners are collinear (exact test)
  std::vector<std::uint32_t> facet;      // planar facet of each triangle (kNoFacet when degenerate)
  std::vector<std::uint32_t> facetSeed;  // per facet: the triangle whose plane is the facet's
  // across[3 f + k]: the triangle across the edge from corner k to k + 1 of triangle f when that
  // edge has exactly two consistently oriented triangles, else kNoFace.
  std::vector<std::uint32_t> across;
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
