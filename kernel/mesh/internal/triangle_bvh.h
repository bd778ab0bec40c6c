// Closest-triangle queries on a mesh: point-to-triangle distance and a bounding-volume
// hierarchy (internal to kernel/mesh; used by the Hausdorff distance).
//
// A degenerate triangle (zero area: collinear or coincident corners) counts as the segment or
// point it is, exactly: its distance is the smallest to its three edges.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// A triangle with what the distance needs precomputed.
struct TriangleRecord {
  Vec3 a, b, c;
  Vec3 n;                   // (b - a) x (c - a), not normalized
  double nn = 0.0;          // |n|^2; 0 for a degenerate triangle (a segment or a point)
  std::uint32_t v[3] = {};  // the mesh's vertex indices of a, b, c
};

inline double SquaredDistanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const Vec3 ap = p - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (ap - t * ab).squaredNorm();
}

// Squared distance from p to the closed triangle t (Ericson, Real-Time Collision Detection,
// 5.1.5: the Voronoi regions of the corners and edges, else the face). In the face region the
// distance to the plane, (ap . n)^2 / |n|^2, is used: more accurate than subtracting a
// reconstructed foot point.
inline double SquaredDistanceToTriangle(const Vec3& p, const TriangleRecord& t) {
  if (!(t.nn > 0.0)) {
    return std::min({SquaredDistanceToSegment(p, t.a, t.b), SquaredDistanceToSegment(p, t.b, t.c),
                     SquaredDistanceToSegment(p, t.c, t.a)});
  }
  const Vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.squaredNorm();
  const Vec3 bp = p - t.b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();
  const Vec3 cp = p - t.c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (bp - w * (t.c - t.b)).squaredNorm();
  }
  const double h = ap.dot(t.n);
  return h * h / t.nn;
}

// The answer of a closest-triangle query.
struct ClosestHit {
  double d2 = std::numeric_limits<double>::infinity();  // squared distance
  std::uint32_t tri = 0;                                 // triangle (tree order)
};

// A binary BVH over a mesh's triangles (median split on the longest axis of the centroids,
// leaves of up to 4 triangles). Triangles are stored in tree order and named by that order.
// Built once, then queried concurrently (all queries are const).
class TriangleBvh {
 public:
  explicit TriangleBvh(const Mesh& mesh);

  std::size_t Size() const { return tris_.size(); }
  const TriangleRecord& Record(std::uint32_t tri) const { return tris_[tri]; }
  double SquaredDistance(const Vec3& p, std::uint32_t tri) const { return SquaredDistanceToTriangle(p, tris_[tri]); }

  // The closest triangle to p. `best` is a hint (a triangle and its distance, which prunes
  // from the start; returned unless something strictly closer exists), or the default.
  ClosestHit Closest(const Vec3& p, ClosestHit best = {}) const;

  // The nearer of two triangles to p, as a hint for Closest.
  ClosestHit Hint(const Vec3& p, std::uint32_t t0, std::uint32_t t1) const {
    ClosestHit h{SquaredDistance(p, t0), t0};
    if (t1 != t0) {
      const double d2 = SquaredDistance(p, t1);
      if (d2 < h.d2) h = {d2, t1};
    }
    return h;
  }

 private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t index = 0;  // leaf: first triangle; inner: right child (left is next)
    std::uint32_t count = 0;  // leaf: triangle count; inner: 0
  };

  std::uint32_t Build(const Mesh& mesh, std::vector<std::uint32_t>& order, const std::vector<Vec3>& centroids,
                      std::size_t begin, std::size_t end);

  std::vector<Node> nodes_;
  std::vector<TriangleRecord> tris_;
};

}  // namespace gestalt::internal
