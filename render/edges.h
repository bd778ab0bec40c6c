// Edges to draw: the lines of a technical drawing of meshes seen from one camera.
//
// Silhouettes (contour edges between a triangle facing the eye and one facing away, lecture
// 6.2.2; for a perspective camera the facing is taken from the eye point, for a parallel one
// from the view direction), boundary edges (of exactly one triangle), creases (dihedral angle
// above a threshold, or between different faceIds) and the intersection curves where the
// surfaces of two objects cross (a piece that is exactly one of the objects' own drawn edges
// is drawn once, as that edge). Facing and normals are those of the planar facets (coplanar
// neighbours within rounding, render/internal/mesh_view.h), and an edge inside a facet is
// never drawn: a flat polygon shows only its outline however it is split into triangles.
#pragma once

#include <cstdint>
#include <numbers>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/drawing.h"

namespace gestalt {

struct EdgeOptions {
  // An edge whose two triangles' normals differ by more than this (radians) is a crease.
  double creaseAngle = std::numbers::pi / 6.0;
  // An edge between triangles of different faceIds (when the mesh has them) is a crease
  // unless the two triangles are coplanar.
  bool creasesAtFaceIds = true;
  bool silhouettes = true;
  bool creases = true;
  bool boundaries = true;
  bool intersections = true;  // between different objects (CGAL, exact decisions)
};

// Sentinel for "no triangle".
inline constexpr std::uint32_t kNoFace = 0xffffffffu;

// One straight edge to draw, in world coordinates, with the triangles it lies on: (object,
// faces[0]) and (faceObjects[1], faces[1]); faces[1] is kNoFace for a boundary edge. For an
// intersection edge the two triangles belong to two objects.
struct FeatureEdge {
  Vec3 a;
  Vec3 b;
  EdgeClass edgeClass = EdgeClass::kCrease;
  std::uint32_t object = 0;
  std::uint32_t faces[2] = {kNoFace, kNoFace};
  std::uint32_t faceObjects[2] = {0, 0};
  // Lies on a closed object only on triangles facing away (or edge-on): hidden by culling
  // (6.2.2) without any test.
  bool culled = false;
};

// The edges of `objects` (each mesh one object, indices into the vector) seen from `camera`.
// Degenerate (zero-area) triangles contribute no edges and no topology. Throws InvalidInput
// on a mesh with bad indices.
std::vector<FeatureEdge> FeatureEdges(const std::vector<const Mesh*>& objects, const Camera& camera,
                                      const EdgeOptions& options = {});

}  // namespace gestalt
