// Exact affine maps of exact points, without growing CGAL's lazy-evaluation graph.
// Internal to the CGAL translation units of kernel/csg (solid.cpp).
#pragma once

#include "kernel/core/transform.h"
#include "kernel/csg/internal/exact_mesh.h"

namespace gestalt::internal {

// p mapped exactly by the affine part of m. A point with double coordinates (every input
// vertex) becomes one exact leaf: its coordinates are summed exactly in rationals, once, and
// stored as doubles when they are doubles. CGAL's `p.transform(aff)` builds a lazy node per
// multiplication and addition instead (21 per point), and evaluating those exactly later
// (rounding at ToMesh, degenerate predicates) cost ~110 us per point here: every node's first
// exact evaluation runs a std::call_once, which glibc ends with a futex system call. Other
// points (constructed by a boolean) take CGAL's lazy transform `aff`.
ExactPoint TransformExactly(const ExactPoint& p, const Mat4& m, const Epeck::Aff_transformation_3& aff);

}  // namespace gestalt::internal
