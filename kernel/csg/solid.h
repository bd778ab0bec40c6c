// Solid: a closed, outward-oriented triangle mesh, 2-manifold by its indices and free of
// self-intersections, proven at construction (DESIGN.md, "Core types") and kept so by every
// operation here. Where the solid touches itself (two cubes sharing only an edge, spheres
// touching in a point) the contact is duplicated: coincident but distinct vertices, one copy
// per sheet; the self-intersection test treats them as one point (kernel/csg/README.md).
//
// Two boolean engines, one API (kernel/csg/README.md, "Two engines"). The fast engine works
// on doubles and is topologically robust by construction (symbolic perturbation,
// kernel/csg/fast/): its results are closed 2-manifolds whose constructed vertices are
// rounded, within BooleanOptions' stated epsilon of the exact result. The exact engine (CGAL
// Epeck, exact coordinates through a chain) is the default for now and the tests' oracle. A Solid keeps
// whichever representation made it and derives the other on first use; ToMesh is always a
// valid solid in doubles.
//
// Solids are immutable values: copies share their representation, every operation is const
// and returns a new Solid. The empty Solid (no triangles) is valid: it is what an intersection
// of disjoint or merely touching solids gives.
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
struct FastMesh;
struct SolidRep;
}  // namespace internal

// Which boolean engine computes a set operation.
enum class BooleanEngine {
  kFast,   // doubles, symbolic perturbation (kernel/csg/fast/); falls back to kExact where its
           // decisions do not close up or its repair cannot finish (counted in FastEngineFallbacks)
  kExact,  // CGAL corefinement with exact constructions (Epeck)
};

// The default stays kExact until the fast engine is faster on every case and needs no fallback
// on the test suite (kernel/csg/fast/README.md, "Status").
struct BooleanOptions {
  BooleanEngine engine = BooleanEngine::kExact;
};

// The fast engine's stated epsilon, relative to the largest absolute coordinate of the
// operands: its result is within this distance (Hausdorff) of the exact regularized result,
// apart from the rounding of ToMesh's repair (kernel/csg/fast/README.md proves both).
inline constexpr double kFastBooleanRelativeEpsilon = 1e-12;

// How many fast booleans so far handed their operation to the exact engine (process-wide).
std::size_t FastEngineFallbacks();

class Solid {
 public:
  // The empty solid.
  Solid() = default;
  // Checks `mesh` with Validate (including the exact self-intersection test) and throws
  // GeometryError naming the first problem and where ("open mesh: 3 open edges, e.g. ...");
  // InvalidInput for out-of-range indices or non-finite positions. An empty mesh gives the
  // empty solid. Coplanar triangles are not merged here (the input's triangles are kept).
  explicit Solid(const Mesh& mesh);

  bool Empty() const { return !rep_; }
  std::size_t TriangleCount() const;
  // The solid as a valid mesh in doubles (closed, outward, 2-manifold, no self-intersection),
  // faceIds filled: the input mesh, the exact result rounded, or the fast result repaired where
  // rounding its constructed vertices broke it. Computed once and cached; empty for the empty
  // solid. GeometryError when no repair within the engine's epsilon makes it valid.
  const Mesh& ToMesh() const;
  // Conservative bounding box (may exceed the true box by an ulp).
  BBox Bounds() const;
  // Enclosed volume of the solid's mesh in doubles.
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

  // The exact representation, for the CSG translation units (null for the empty solid); made
  // on first use for a solid that came from a mesh or the fast engine.
  const std::shared_ptr<const internal::ExactSolid>& Exact() const;
  static Solid FromExact(std::shared_ptr<const internal::ExactSolid> exact);
  // The fast engine's representation (made on first use for an exact result: its rounding).
  const internal::FastMesh& Fast() const;
  // True when both share one representation (a solid and its copies).
  bool SameAs(const Solid& other) const { return rep_ == other.rep_; }
  // The representation, for kernel/csg (null for the empty solid).
  const internal::SolidRep* Rep() const { return rep_.get(); }
  static Solid FromRep(std::shared_ptr<const internal::SolidRep> rep) { return Solid(std::move(rep)); }

 private:
  explicit Solid(std::shared_ptr<const internal::SolidRep> rep) : rep_(std::move(rep)) {}
  std::shared_ptr<const internal::SolidRep> rep_;
};

// Regularized set operations (lecture 8.2.1: A op* B = closure(interior(A op B))). Touching
// faces merge, solids that only touch intersect to the empty solid, A - A is empty; coplanar
// triangles of the result are merged into as few as its planar faces need. kExact: computed
// exactly by CGAL's corefinement with Epeck; a result touching itself along an edge or in a
// vertex is a Solid with the contact duplicated (kernel/csg/README.md, "Touching in a point or
// along an edge"). kFast: see BooleanEngine.
Solid Union(const Solid& a, const Solid& b, const BooleanOptions& options = {});
Solid Intersection(const Solid& a, const Solid& b, const BooleanOptions& options = {});
Solid Difference(const Solid& a, const Solid& b, const BooleanOptions& options = {});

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
