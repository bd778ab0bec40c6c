// Solid: a closed, outward-oriented triangle mesh, 2-manifold by its indices and free of
// self-intersections, proven at construction (DESIGN.md, "Core types") and kept so by every
// operation here. Where the solid touches itself (two cubes sharing only an edge, spheres
// touching in a point) the contact is duplicated: coincident but distinct vertices, one copy
// per sheet; the self-intersection test treats them as one point (kernel/csg/README.md).
//
// A Solid holds exact coordinates (CGAL Epeck behind an opaque shared pointer), so chains of
// booleans stay exact; coordinates are rounded to double only when a Mesh leaves the module
// (ToMesh). Solids are immutable values: copies share their representation, every operation
// is const and returns a new Solid. The empty Solid (no triangles) is valid: it is what an
// intersection of disjoint or merely touching solids gives.
//
// Face provenance: each triangle carries a face id (Mesh::faceIds of the input mesh, or 0),
// and every boolean's output triangle keeps the id of the input face it lies in, so colours
// and feature edges survive. Give the operands distinct ids (OffsetFaceIds) to tell them apart.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "kernel/core/bbox.h"
#include "kernel/core/transform.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

namespace internal {
struct ExactSolid;
}

class Solid {
 public:
  // The empty solid.
  Solid() = default;
  // Checks `mesh` with Validate (including the exact self-intersection test) and throws
  // GeometryError naming the first problem and where ("open mesh: 3 open edges, e.g. ...");
  // InvalidInput for out-of-range indices or non-finite positions. An empty mesh gives the
  // empty solid. Coplanar triangles are not merged here (the input's triangles are kept).
  explicit Solid(const Mesh& mesh);

  bool Empty() const;
  std::size_t TriangleCount() const;
  // The triangles with coordinates rounded to the nearest double, faceIds filled. Computed
  // once and cached; an empty Mesh for the empty solid.
  const Mesh& ToMesh() const;
  // Conservative bounding box of the exact coordinates (may exceed the true box by an ulp).
  BBox Bounds() const;
  // Enclosed volume of the rounded mesh.
  double Volume() const;

  // The solid with every point mapped exactly by `t` (the matrix's doubles times the exact
  // coordinates); a mirror also reverses the triangles. Throws InvalidInput for a projective
  // transform.
  Solid Transformed(const Transform& t) const;
  // The same solid with `offset` added to every face id.
  Solid OffsetFaceIds(std::uint32_t offset) const;
  // The same solid with every face id set to `id`.
  Solid WithFaceId(std::uint32_t id) const;

  // A hash of the rounded triangles (positions, indices, face ids): equal solids built apart
  // hash equal; the CSG tree caches by it.
  std::uint64_t Hash() const;

  // The exact representation, for the CSG translation units (null for the empty solid).
  const std::shared_ptr<const internal::ExactSolid>& Exact() const { return exact_; }
  static Solid FromExact(std::shared_ptr<const internal::ExactSolid> exact);

 private:
  std::shared_ptr<const internal::ExactSolid> exact_;
};

// Regularized set operations (lecture 8.2.1: A op* B = closure(interior(A op B))), computed
// exactly by CGAL's corefinement with Epeck; coplanar triangles of the result are merged into
// as few as its planar faces need. Touching faces merge, solids that only touch intersect to
// the empty solid; a result touching itself along an edge or in a vertex is a Solid with the
// contact duplicated (kernel/csg/README.md, "Touching in a point or along an edge"), and such
// a Solid is an operand like any other.
Solid Union(const Solid& a, const Solid& b);
Solid Intersection(const Solid& a, const Solid& b);
Solid Difference(const Solid& a, const Solid& b);

// Union of solids whose bounding boxes are pairwise disjoint: joined without a boolean.
// Throws InvalidInput when two bounding boxes overlap.
Solid JoinDisjoint(std::span<const Solid> solids);

inline Solid operator+(const Solid& a, const Solid& b) { return Union(a, b); }
inline Solid operator-(const Solid& a, const Solid& b) { return Difference(a, b); }
inline Solid operator&(const Solid& a, const Solid& b) { return Intersection(a, b); }

// The convex hull of the points (exact predicates); the empty solid when they span no volume.
// Coplanar hull triangles are merged (a cube's corners give 12 triangles). Face ids are 0.
Solid ConvexHull(std::span<const Vec3> points);
Solid ConvexHull(const Solid& solid);

}  // namespace gestalt
