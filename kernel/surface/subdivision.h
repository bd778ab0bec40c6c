// Subdivision surfaces through OpenSubdiv (Far; this header shows none of its types):
// Catmull–Clark (any polygons, quads after one step) and Loop (triangles), with semi-sharp
// creases, uniform refinement and limit-surface evaluation (positions and normals).
//
// Tolerance: SubdivisionLimit tessellates ADAPTIVELY (internal/subdivision_adaptive.h): each
// base face is a tree of cells (each a face of some refinement level, its corners at their exact
// limit points), split only where the cell's PROVEN two-sided bound against the exact limit
// surface exceeds tol.chordal; cells next to finer ones are fanned to the finer vertices on their
// sides (crack-free: shared vertices are computed once) with the fan's extra deviation added to
// their bound. chordalError reports the largest bound (parameter-wise per cell, so it bounds the
// distance both ways; the argument is in kernel/surface/internal/subdivision_bound.h and
// docs/SURFACES.md). The angle tolerance (tol.angle > 0): while two triangles sharing an edge
// differ by more than tol.angle (edges on an infinitely sharp crease of the cage left out: they
// stay sharp in the limit), their cells split, down to cells whose proven bound is within
// eps::kAngleRefineFloor · tol.chordal (closer, a normal still turning by more is at a singular
// point, as a fold; angleError, MEASURED on the result, then reports the miss). Cells are at
// most 14 levels below their base face.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {

// A polygon mesh: #V positions and faces of >= 3 vertex indices each, counter-clockwise seen
// from outside.
struct PolygonMesh {
  std::vector<Vec3> positions;
  std::vector<std::vector<std::uint32_t>> faces;
  // The triangles of a Mesh as faces.
  static PolygonMesh FromMesh(const Mesh& mesh);
  // Faces fanned into triangles (quads split along the shorter diagonal).
  Mesh Triangulated() const;
};

enum class SubdivisionScheme { kCatmullClark, kLoop };

struct Crease {
  std::uint32_t a = 0, b = 0;  // an edge of the cage
  double sharpness = 10.0;     // 0 smooth ... >= 10 infinitely sharp
};

struct SubdivisionOptions {
  SubdivisionScheme scheme = SubdivisionScheme::kCatmullClark;
  std::vector<Crease> creases = {};
};

// The control mesh after `level` uniform refinements (0..10). Throws InvalidInput for bad
// indices, a non-triangle face under Loop, a crease that is not an edge, or OpenSubdiv's refusal.
PolygonMesh Refine(const PolygonMesh& cage, int level, const SubdivisionOptions& options = {});

struct LimitPoint {
  Vec3 position;
  Vec3 normal;  // unit (from the limit tangents; zero tangents give the face normal nearby)
};
// The limit points of the vertices of the level-`level` mesh, in its vertex order (level 0 of a
// Catmull–Clark cage with other polygons than quads: through one refinement, as OpenSubdiv's
// limit masks hold only among quads).
std::vector<LimitPoint> LimitPoints(const PolygonMesh& cage, int level, const SubdivisionOptions& options = {});

// Any mesh of the limit surface (SubdivisionLimit's, adaptive or not) measured against a
// reference for the exact limit: the cage refined uniformly to `referenceLevel` with every
// vertex at its exact limit point (OpenSubdiv's limit masks). surfaceToMesh: the largest
// distance of those exact limit points from the mesh; meshToSurface: the largest distance of
// points on the mesh (a barycentric grid, 4 steps per edge, on every triangle) from the limit
// points joined into the level's triangulated faces. Both are measured, not proven, and only
// as good as the reference: the limit points are samples (the surface between them is not
// seen by surfaceToMesh), and the joined reference deviates from the limit by its own chordal
// error, about 4^-k of that of a mesh whose finest cells are k levels coarser, so take the
// reference a couple of levels finer than the mesh's finest cells. InvalidInput for a
// referenceLevel outside 1..10, a mesh without triangles, or a cage Refine refuses.
struct LimitDeviation {
  double meshToSurface = 0.0;
  double surfaceToMesh = 0.0;
};
LimitDeviation MeasureLimitMesh(const PolygonMesh& cage, const Mesh& mesh, int referenceLevel,
                                const SubdivisionOptions& options = {});

// The exact limit surface evaluated at any parameter of OpenSubdiv's ptex faces: a quad
// (Catmull–Clark) or triangle (Loop) of the cage is one face with its own (u, v), its corner k
// at (0,0), (1,0), (1,1), (0,1) resp. (0,0), (1,0), (0,1) (Loop: u, v >= 0, u + v <= 1); a
// Catmull–Clark face with n != 4 corners is n consecutive faces, the quad at corner k with (0,0)
// at the corner, (1,0) at the midpoint of the edge to corner k + 1, (1,1) at the face's centre
// and (0,1) at the midpoint of the edge from corner k − 1. The value is exact up to rounding:
// the polynomial piece (bicubic / quartic Bézier) of the regular cell of some level holding the
// point, or at an extraordinary vertex its limit mask; only closer than 2^-26 (in parameter) to
// an extraordinary vertex the vertex's limit is returned (within the hull of a ring of that
// size). Cells are refined on demand and kept, so Evaluate is not thread-safe. Throws
// InvalidInput for a cage OpenSubdiv refuses, a face out of range or (u, v) outside the domain.
class LimitSurface {
 public:
  explicit LimitSurface(const PolygonMesh& cage, const SubdivisionOptions& options = {});
  ~LimitSurface();
  LimitSurface(LimitSurface&&) noexcept;
  LimitSurface& operator=(LimitSurface&&) noexcept;

  int FaceCount() const;
  LimitPoint Evaluate(int face, double u, double v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The limit surface tessellated to a tolerance (see the file comment), with vertex normals.
Tessellated SubdivisionLimit(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options = {});

}  // namespace gestalt
