// Convex hull of points or of a Solid's vertices (CGAL convex_hull_3 on exact points).
//
// The hull is computed from the exact coordinates with exact predicates, so coplanar and
// collinear input points are decided correctly; its coplanar triangles are then merged into
// planar faces (coplanar_merge.cpp). Points that span no volume (fewer than four, or all on
// one plane) give the empty solid: the regularized hull of a flat set is empty.
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/csg/solid.h"

namespace gestalt {
namespace internal {
namespace {

// True when the points are not all on one plane (exact).
bool SpansVolume(const std::vector<ExactPoint>& pts) {
  if (pts.size() < 4) return false;
  std::size_t i = 1;
  while (i < pts.size() && pts[i] == pts[0]) ++i;
  if (i == pts.size()) return false;
  std::size_t j = i + 1;
  while (j < pts.size() && CGAL::collinear(pts[0], pts[i], pts[j])) ++j;
  if (j >= pts.size()) return false;
  for (std::size_t k = j + 1; k < pts.size(); ++k)
    if (!CGAL::coplanar(pts[0], pts[i], pts[j], pts[k])) return true;
  return false;
}

Solid Hull(const std::vector<ExactPoint>& pts) {
  if (!SpansVolume(pts)) return {};
  ExactSurface hull;
  CGAL::convex_hull_3(pts.begin(), pts.end(), hull);
  FaceIds(hull);
  MergeCoplanarFaces(hull);
  return Solid::FromExact(MakeExactSolid(std::move(hull)));
}

}  // namespace
}  // namespace internal

Solid ConvexHull(std::span<const Vec3> points) {
  std::vector<internal::ExactPoint> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) {
    if (!p.allFinite()) throw InvalidInput("ConvexHull: a point is not finite");
    pts.emplace_back(p.x(), p.y(), p.z());
  }
  return internal::Hull(pts);
}

Solid ConvexHull(const Solid& solid) {
  if (solid.Empty()) return {};
  const internal::ExactSurface& s = solid.Exact()->surface;
  std::vector<internal::ExactPoint> pts;
  pts.reserve(s.number_of_vertices());
  for (internal::ExactSurface::Vertex_index v : s.vertices()) pts.push_back(s.point(v));
  return internal::Hull(pts);
}

}  // namespace gestalt
