// Geodesic spheres: a regular polyhedron with its faces subdivided at an integer frequency
// and the new vertices placed on the sphere (primitives_sphere.cpp has the algorithm note).
#pragma once

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

enum class GeodesicBase { kTetrahedron, kOctahedron, kIcosahedron };

// Faces of the base polyhedron: 4, 8 or 20.
int BaseFaceCount(GeodesicBase base);

// The base polyhedron inscribed in the sphere of radius r, each face split into
// frequency^2 triangles (frequency >= 1), vertices exactly on the sphere (to rounding).
// `warp` in [0, 1] blends the vertex placement from the plain central projection of the flat
// subdivision (0) to arc-length spacing along the base edges (1); see the note in the .cpp.
Mesh GeodesicSphere(GeodesicBase base, int frequency, double r, double warp);

// Largest distance between a triangle inscribed in the sphere of radius r (its vertices on
// the sphere) and the sphere: r - sqrt(r^2 - Rc^2) with Rc the circumradius when the
// circumcentre lies inside the triangle, else the sag of the longest edge. Exact for an
// inscribed triangle; both ways, since the inscribed polyhedron is convex.
double InscribedTriangleSag(const Vec3& a, const Vec3& b, const Vec3& c, double r);

// Largest InscribedTriangleSag over the mesh, and the largest circumradius (for the angle
// bound); both over the actual triangles.
struct SphereSag {
  double sag = 0.0;
  double circumradius = 0.0;
};
SphereSag MaxInscribedSag(const Mesh& mesh, double r);

}  // namespace gestalt::internal
