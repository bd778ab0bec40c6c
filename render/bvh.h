// TriangleBvh: ray queries over the triangles of several meshes (objects), the acceleration
// of visible-surface ray casting (lecture 6.1.1; a hierarchy instead of 6.1.2's cell raster)
// and of shadow and visibility tests.
//
// A binary tree of axis-aligned boxes, split at the median of the longest axis of the
// triangles' centroids, leaves of at most 4 triangles; built in O(n log n), a ray visits
// O(log n) boxes in a scene of small triangles. The ray-triangle test is Moeller-Trumbore in
// double precision: a ray through a shared edge hits at least one of its triangles up to the
// rounding of the test (~1e-16 relative), so closed meshes leave no measurable holes.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

struct RayHit {
  double t = std::numeric_limits<double>::infinity();  // origin + t * direction
  std::uint32_t object = 0xffffffffu;                  // index into the meshes given
  std::uint32_t triangle = 0xffffffffu;                // in that mesh
  double u = 0, v = 0;                                 // barycentric weights of corners 1 and 2
  bool Hit() const { return object != 0xffffffffu; }
};

class TriangleBvh {
 public:
  // The meshes must outlive the tree. Degenerate triangles are left out. Throws InvalidInput
  // for bad indices.
  explicit TriangleBvh(const std::vector<const Mesh*>& objects);

  // The nearest hit with t in (tMin, tMax), or none.
  RayHit Closest(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const;
  // Whether any triangle is hit with t in (tMin, tMax) (stops at the first).
  bool Any(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const;

  std::size_t TriangleCount() const { return tris_.size(); }
  std::size_t NodeCount() const { return nodes_.size(); }

 private:
  struct Tri {
    Vec3 a, e1, e2;
    std::uint32_t object, triangle;
  };
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first, count;  // leaf: triangles [first, first + count); inner: count 0, children first, first + 1
  };
  template <bool kAny>
  RayHit Trace(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const;

  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
};

}  // namespace gestalt
