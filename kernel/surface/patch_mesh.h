// Patch meshes: a set of (rational) Bézier patches tessellated to one Tolerance, crack-free.
//
// How (patch_mesh.cpp has the details):
//  * Shared edges are found by comparing boundary control points exactly (either direction).
//    A patch's u- and v-direction are linked with the directions of the patches across its
//    edges (union-find); every linked class of directions shares one sorted set of parameter
//    breakpoints, so both sides of a shared edge use the same samples. Boundary vertices are
//    evaluated from the edge's own control points in one orientation per class, so the two
//    sides compute bitwise identical positions, and the vertices are welded exactly.
//  * Adaptivity: the breakpoints of a class are refined (interval halving) only where a cell
//    of some patch in the class misses the tolerance; flat patches stay 1 x 1 cells (2 triangles).
//    The grid of each patch is the tensor product of its two classes' breakpoints.
//  * The bound: a cell [u0,u1]x[v0,v1] with (sub-patch) homogeneous control points (w P, w) of
//    degree (m, n) and corners C00, C10, C01, C11; L(u,v) the bilinear interpolant of the corners,
//    T(u,v) its two triangles (either diagonal). Then for every (u,v) of the cell
//        |S(u,v) − T(u,v)| <= max_kl |D_kl| / min_kl W_kl + |C00 − C10 − C01 + C11| / 4,
//    where D_kl are the Bézier coefficients (degree m+1, n+1) of A − W·L (A = Σ w P B B, W = Σ w B B)
//    and W_kl those of W elevated to the same degree (all positive): S − L = (A − W L) / W, a
//    Bernstein sum is within the range of its coefficients, and |L − T| <= |twist| · max uv/4.
//    (A cell with two equal corners — at a pole — has L's image equal to its one triangle, so
//    there the set distance needs no twist term: each S(u,v) is within the first term of
//    L(u,v) ∈ T, and each point of T is some L(u,v).) The quarter-net refinement: max |A − W L|
//    is bounded by the largest coefficient of the four quarter nets (de Casteljau at 1/2).
//    For a polynomial patch (w = 1) the first term is the distance of the (elevated) control net
//    from the bilinear interpolant's net. The inequality is parameter-wise, so it bounds the
//    Hausdorff distance in both directions (surface to mesh and mesh to surface).
//  * Angle: where tol.angle > 0 a cell is also split while its exact corner normals (from the
//    control net's corner legs; at a pole, where a leg is zero up to rounding, the limit normal)
//    differ by more than tol.angle, down to cells within eps::kAngleRefineFloor of the chordal
//    tolerance (below that a normal that still turns is a singular point of the patch). The
//    reported angleError is MEASURED on the result: the largest angle between the normals of two
//    triangles sharing an edge (same faceId), except edges on a crease between patches (the two
//    patches' exact normals at an end of the edge differ by more than eps::kCreaseAngle): a
//    crease is a feature edge, counted in creaseEdges. A patch itself never holds a knot, so the
//    creases of a piecewise surface (a C0 knot of a revolved profile, a cap on a wall) all lie
//    between patches and cost no refinement.
// Collapsed edges (all control points of an edge equal) produce triangle fans: the degenerate
// triangles are dropped after welding. Not handled: T-junctions in the input (an edge of one
// patch equal to part of another's) — such seams are tessellated independently and may crack.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/mesh/primitives.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt {

struct PatchMeshOptions {
  bool normals = true;                     // per-vertex unit normals (limit normals at collapsed edges)
  std::vector<std::uint32_t> faceIds = {}; // one per patch (default: patch index)
  std::size_t maxTriangles = kMaxPrimitiveTriangles;
};

// Per-patch breakpoints chosen (in the patch's own parameter direction), for inspection.
struct PatchGrid {
  std::vector<double> u;
  std::vector<double> v;
};

struct PatchMeshResult {
  Tessellated tessellated;          // mesh, guaranteed chordalError, measured angleError
  std::vector<PatchGrid> grids;     // one per patch
  // Per patch, the mesh vertex of grid point (i, j) at [i * v.size() + j] (i along u).
  std::vector<std::vector<std::uint32_t>> gridVertices;
  std::size_t sharedEdges = 0;      // patch edges found shared with another patch
  std::size_t creaseEdges = 0;      // mesh edges on creases between patches (not in angleError)
};

// Throws InvalidInput on an empty list or a bad tolerance (or one below eps::kMinRelativeChordal
// of the patches' size), GeometryError when more than options.maxTriangles would be needed.
PatchMeshResult TessellatePatches(const std::vector<BezierSurface>& patches, const Tolerance& tol,
                                  const PatchMeshOptions& options = {});

// The parameter-wise deviation bound of one patch from its two triangles (see above).
double PatchFlatnessBound(const BezierSurface& patch);

}  // namespace gestalt
