// The exact representation behind Solid: a CGAL Surface_mesh over Epeck points with one face
// id per face. Internal: included only by the CGAL translation units of kernel/csg (the
// gestalt_kernel_cgal library), never by a public header.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPoint = Epeck::Point_3;
using ExactSurface = CGAL::Surface_mesh<ExactPoint>;
using FaceIdMap = ExactSurface::Property_map<ExactSurface::Face_index, std::uint32_t>;

inline constexpr const char* kFaceIdProperty = "f:gestalt_id";
// Plane classes: faces with the same known class lie exactly in one plane (pieces of one
// input face, or of one merged planar face), so coplanar merging needs no predicate for
// them. kUnknownPlane: no such knowledge (each face its own class). Classes are local to one
// surface; booleans and joins renumber them.
inline constexpr const char* kPlaneProperty = "f:gestalt_plane";
inline constexpr std::uint32_t kUnknownPlane = UINT32_MAX;

// The face-id map of `m`, added (filled with 0) when missing.
inline FaceIdMap FaceIds(ExactSurface& m) {
  return m.add_property_map<ExactSurface::Face_index, std::uint32_t>(kFaceIdProperty, 0).first;
}

// The plane-class map of `m`, added (filled with kUnknownPlane) when missing.
inline FaceIdMap PlaneIds(ExactSurface& m) {
  return m.add_property_map<ExactSurface::Face_index, std::uint32_t>(kPlaneProperty, kUnknownPlane).first;
}

// The exact solid: immutable once built and shared between Solids. The rounded Mesh is made
// on first request (it forces the exact evaluation of every coordinate).
struct ExactSolid {
  ExactSurface surface;  // closed, outward, 2-manifold; no garbage (collected)
  BBox bounds;           // conservative: from the coordinates' interval approximations

  const Mesh& Rounded() const;

 private:
  mutable std::once_flag roundedOnce_;
  mutable Mesh rounded_;
};

// Builds the shared solid from a finished surface (collects garbage, computes the bounds).
std::shared_ptr<const ExactSolid> MakeExactSolid(ExactSurface&& surface);

// The exact surface of a checked mesh (unused vertices dropped; face ids copied, or 0).
ExactSurface ToExactSurface(const Mesh& mesh);

// The surface rounded to doubles (faceIds filled), repaired where rounding broke it: never an
// invalid solid; GeometryError when it cannot be repaired (kernel/csg/rounding.cpp).
Mesh RoundToMesh(const ExactSurface& surface);

// Faces that corefinement split (the pieces of one input face), marked by the boolean's
// visitor for CanonicalizeCocircular, which removes the mark.
inline constexpr const char* kSplitProperty = "f:gestalt_split";

// Makes the triangulation of split faces depend on geometry alone where Delaunay leaves a
// choice (cocircular corners); see kernel/csg/coplanar_merge.cpp.
void CanonicalizeCocircular(ExactSurface& surface);

// Gives each face the plane class of its region of coplanar neighbours (exact predicates),
// without merging: for a solid entering CSG, so that booleans need no coplanarity predicate
// between the pieces of one planar face (kernel/csg/coplanar_merge.cpp).
void ClassifyPlanes(ExactSurface& surface);

// Merges coplanar neighbouring triangles into planar faces and re-triangulates each face with
// no more triangles than it needs (kernel/csg/coplanar_merge.cpp). Exact predicates only.
void MergeCoplanarFaces(ExactSurface& surface);

}  // namespace gestalt::internal
