// SubdivisionLimit's adaptive tessellation (the public contract is in kernel/surface/subdivision.h).
//
// The base faces are the cage's faces (Loop; Catmull–Clark with quads only) or the level-1
// quads (Catmull–Clark with other polygons). Each base face is a tree of cells in its (u, v)
// domain: a quad splits into its four children (Catmull–Clark), a triangle into its four
// (Loop), exactly as the subdivision refines it, so every cell is a face of some level and
// its corners are vertices of that level, placed at their exact limit points. A cell is
// regular (a bicubic Bézier patch / a quartic triangular Bézier patch, subdivided further by
// de Casteljau) or irregular (a face of a level of OpenSubdiv's refinement of its ring,
// subdivided by refining that ring once more). A cell splits while its proven bound
// (internal/subdivision_bound.h, FaceBound) exceeds tol.chordal.
//
// Crack-free: a cell with a finer neighbour across a side takes that neighbour's vertices on
// the side (shared exactly: every vertex is keyed by its base vertex, its base edge and
// parameter, or its face and parameter, and computed once) and is fanned from an interior
// point z (the quad's centre; the triangle's domain point (1/4, 1/4)). Its bound becomes
//     beta' = beta + max over the added vertices x of |S(x) − T(x)|,
// T the cell's standard triangulation, S(x) the added vertex: T − T' (T' the fan) is linear on
// every fan triangle (the fan's edges meet T's diagonal only at the centre), so it is largest at
// the fan's vertices, where it is |S(x) − T(x)|, and |S − T'∘φ| <= |S − T∘φ| + |T − T'|. A cell
// whose beta' exceeds the tolerance splits, until nothing changes.
// The angle tolerance: while two triangles sharing an edge (not on an infinitely sharp crease)
// differ by more than tol.angle, their cells split, down to cells whose bound is within
// eps::kAngleRefineFloor of tol.chordal. Depth is capped at 14 levels below the base face.
#pragma once

#include "kernel/surface/subdivision.h"

namespace gestalt::internal {

Tessellated AdaptiveLimit(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options);

}  // namespace gestalt::internal
