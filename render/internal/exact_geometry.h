// The renderer's only CGAL translation unit, behind plain types (namespace gestalt::internal):
// exact predicate fallbacks (declared in predicates.h) and the intersection curves between
// the triangles of different meshes.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/core/vec.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// A piece of the curve where triangle faceA of object objectA crosses triangle faceB of
// object objectB (objectA < objectB).
struct IntersectionPiece {
  Vec3 a;
  Vec3 b;
  std::uint32_t objectA = 0;
  std::uint32_t faceA = 0;
  std::uint32_t objectB = 0;
  std::uint32_t faceB = 0;
  // The piece lies along edge k (corners k, k + 1 mod 3) of faceA / faceB, or -1: that edge
  // of one triangle lies exactly in the other's plane (decided by the exact side tests), so
  // the piece lies on the neighbour across that edge as well.
  std::int8_t edgeA = -1;
  std::int8_t edgeB = -1;
};

// All non-degenerate segments in which a triangle of one object meets a triangle of another
// (candidate pairs by bounding boxes, CGAL::box_intersection_d; each pair by Moeller's interval
// method with exact side tests and rounded end points; CGAL 5.5's intersection of two
// Triangle_3 on Epick misses pairs that do_intersect reports, measured here). Coplanar
// overlaps (a polygon, not a curve) and single touching points are skipped, as are triangles
// with collinear corners. Triangles of the same object are not intersected with each other.
std::vector<IntersectionPiece> IntersectObjects(const std::vector<const Mesh*>& objects);

}  // namespace gestalt::internal
