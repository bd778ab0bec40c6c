// Triangulation of a planar region bounded by contours (CGAL's constrained Delaunay
// triangulation with exact predicates, in triangulate.cpp, the one CGAL unit of shape2d).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/core/vec.h"

namespace gestalt::internal {

// Triangles (counter-clockwise) covering the region of odd winding parity of `contours`, as
// indices into the contours' vertices concatenated in order. Vertices at one position are
// one vertex of the triangulation: the index returned is that of its first occurrence.
// Intersecting contour edges (not expected: callers pass Clipper output) add no vertex; the
// triangles then cover what the constraints allow. Throws GeometryError if a triangle would
// need a vertex the contours do not have.
std::vector<std::array<std::uint32_t, 3>> TriangulateContours(const std::vector<std::vector<Vec2>>& contours);

}  // namespace gestalt::internal
