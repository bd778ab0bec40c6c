// The proven two-sided bound of one cell of a subdivision limit mesh (a face f of some level L,
// its corners at their limit points) from the exact limit surface. The argument is in docs/SURFACES.md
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

#include <array>
#include <optional>
#include <vector>

#include "kernel/surface/bezier_surface.h"
#include "kernel/surface/internal/subdivision_refined.h"

namespace gestalt::internal {

// One level of a refiner: the global one, or RefineRing's refinement of one face's ring.
struct LevelView {
  const Far::TopologyRefiner* refiner;
  int level;
  const std::vector<OsdPoint>* pos;
  const Far::TopologyLevel& T() const { return refiner->GetLevel(level); }
  const Vec3& P(int v) const { return (*pos)[static_cast<std::size_t>(v)].p; }
  bool Loop() const { return refiner->GetSchemeType() == OpenSubdiv::Sdc::SCHEME_LOOP; }
};

// The proven bound of face g of the view: sup over g of the distance of the limit surface from
// the face's mesh interpolant with the given corner values (a quad's two triangles, either
// diagonal; a triangle itself), as argued above. Irregular pieces are subdivided until their
// hull figure is <= `fine` (at most 16 levels deeper).
double FaceBound(const LevelView& c, int g, const std::array<Vec3, 4>& corners, double fine);

// A regular Catmull–Clark face as its bicubic Bézier patch (u along corner 0 -> 1, v along
// corner 0 -> 3 of g), nullopt when g is irregular.
std::optional<BezierSurface> CatmarkPatch(const LevelView& c, int g);

// A regular Loop triangle as its quartic triangular Bézier coefficients, index k of the
// domain points (a/4, b/4) in the order a = 0..4, b = 0..4-a (a along corner 0 -> 1, b along
// corner 0 -> 2), nullopt when g is irregular.
std::optional<std::array<Vec3, 15>> LoopPatch(const LevelView& c, int g);

// g's ring (the faces sharing a vertex with g) refined once on its own: g is face 0 of the
// result's level 0, with g's vertex order, and its children's level-1 positions and limits
// are those of the whole surface (they depend on nothing outside the ring). Throws
// InvalidInput when OpenSubdiv refuses the ring.
Refined RefineRing(const LevelView& c, int g);

}  // namespace gestalt::internal
