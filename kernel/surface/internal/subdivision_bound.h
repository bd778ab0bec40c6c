// The proven two-sided bound of a subdivision limit mesh (the level-L faces with their vertices
// at their limit points) from the exact limit surface. The argument is in docs/SURFACES.md
// ("Subdivision limit: the bound"); in short, per level-L face f with the mesh's interpolant
// T_f of its corners (a quad's two triangles, a triangle itself) and its parameter domain:
//  * quads: |S − T_f| <= |S − L_f| + |twist|/4 parameter-wise, L_f the bilinear interpolant;
//  * a regular face (or sub-face, see below) is a polynomial patch: Catmull–Clark a bicubic
//    B-spline of its 4 x 4 points (phantom points across a boundary or infinitely sharp crease
//    through its corners), Loop a quartic box spline of its 12 ring points; in Bézier form,
//    |S − L_f| <= the largest distance of its coefficients from L_f's (convex hull property);
//  * an irregular (sub-)face g: S over g lies in the convex hull of g's ring (all subdivision
//    weights are non-negative, and the limit over g depends only on its ring), so
//    |S − L_f| <= max over ring points P and corners c of g of |P − L_f(c)| (L_f is bilinear,
//    |P − L_f| convex in each parameter); or g is subdivided (locally, from its ring) and the
//    children are bounded in the same way, until that hull figure is small.
#pragma once

#include <vector>

#include "kernel/surface/internal/subdivision_refined.h"

namespace gestalt::internal {

// The largest bound over the faces of `level` of r (the mesh vertices `limit`, one per vertex
// of the level). An irregular piece is subdivided until its hull figure is <= `fine` (at most
// 16 levels deeper). Returns as soon as a face's bound exceeds `stopAbove` (that face's bound).
double SubdivisionLimitBound(const Refined& r, int level, const std::vector<Vec3>& limit, double fine, double stopAbove);

}  // namespace gestalt::internal
