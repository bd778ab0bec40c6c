// Subdivision surfaces through OpenSubdiv (Far; this header shows none of its types):
// Catmull–Clark (any polygons, quads after one step) and Loop (triangles), with semi-sharp
// creases, uniform refinement and limit-surface evaluation (positions and normals).
//
// Tolerance: SubdivisionLimit refines uniformly to the smallest level L whose limit mesh (the
// level-L faces with their vertices moved to the limit surface) is within tol.chordal of the
// limit points of level L+1's edge and face points (their distance to the linear interpolation
// of their parents' limit points). That estimate is SAMPLED (at every new vertex of L+1), not
// proven; chordalError reports it. The refinement is uniform, not adaptive per region.
#pragma once

#include <cstdint>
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
// The limit points of the vertices of the level-`level` mesh, in its vertex order.
std::vector<LimitPoint> LimitPoints(const PolygonMesh& cage, int level, const SubdivisionOptions& options = {});

// The limit surface tessellated to a tolerance (see the file comment), with vertex normals.
Tessellated SubdivisionLimit(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options = {});

}  // namespace gestalt
