// Primitive solids tessellated to a tolerance.
//
// Each returns a closed, outward-oriented 2-manifold mesh whose vertices lie on the exact
// surface and whose largest distance from it (both ways: mesh to surface and surface to
// mesh) is at most tolerance.chordal, with as few triangles as that allows; where
// tolerance.angle > 0 the normals of neighbouring facets of the same faceId also differ by at
// most that angle (up to the rounding of the computed normals, ~1e-15 relative; edges between
// different faceIds are the shape's own creases, e.g. a cylinder's rims).
// `Tessellated` reports the bound actually met (computed from the segment counts, not
// sampled; kernel/mesh/deviation.h measures from below what these prove from above). Bad
// parameters (non-positive or non-finite sizes, a chordal tolerance not below the radius it
// applies to, one that asks for more than eps::kMaxSegments segments or kMaxPrimitiveTriangles
// triangles) throw InvalidInput. faceIds mark the kinds of face
// (see each function), so feature edges survive.
#pragma once

#include <cstddef>

#include "kernel/core/tolerance.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

// Largest triangle count a primitive may produce: a tolerance that asks for more is refused
// with InvalidInput (it would need gigabytes), as a segment count above eps::kMaxSegments is.
inline constexpr std::size_t kMaxPrimitiveTriangles = std::size_t{1} << 26;

struct Tessellated {
  Mesh mesh;
  double chordalError = 0.0;  // guaranteed upper bound of the distance to the exact surface
  double angleError = 0.0;    // largest angle (radians) between neighbouring facet normals
                              // of the same faceId, computed exactly over the mesh
};

// Axis-aligned box [0, size] (or centred on the origin); 12 triangles, exact.
// faceIds: 0..5 for -x, +x, -y, +y, -z, +z.
Mesh Box(const Vec3& size, bool center = false);

// Sphere of radius r about the origin: a geodesic sphere (icosahedron, or octahedron or
// tetrahedron at coarse tolerances, each face split n x n for the smallest sufficient n).
// chordalError is the exact largest sag of its triangles, r - sqrt(r^2 - Rc^2); about 1.6-1.9x
// fewer triangles than OpenSCAD's UV sphere at the same deviation. faceIds all 0.
Tessellated Sphere(double r, const Tolerance& tol);

// UV sphere of radius r about the origin: poles on the z axis, `rings` latitude bands of
// `segments` longitude steps (segments >= 3, rings >= 2), every vertex on the exact sphere;
// 2 segments (rings - 1) triangles. The classic fixed-count mesh (tests and benchmarks use it as
// an irregular input); Sphere() is the tolerance-driven one. faceIds all 0.
Mesh UvSphere(double r, int segments, int rings);

// Cylinder along +z from z = 0 to h (or centred): n = the smallest segment count with
// r (1 - cos(pi / n)) <= tolerance (and 2 pi / n <= angle), which is the bound reported;
// 4n - 4 triangles. Vertex 0 of each rim is at angle 0; quarter points are exact.
// faceIds: 0 side, 1 bottom, 2 top.
Tessellated Cylinder(double r, double h, const Tolerance& tol, bool center = false);

// Cone frustum along +z: radius r1 at the bottom, r2 at the top; one of them may be 0 (a
// cone with its apex on the axis: one vertex, 2n - 2 triangles). Segments as for Cylinder with
// max(r1, r2); the angle limit uses the tilted side normals, so flat cones need fewer.
// faceIds: 0 side, 1 bottom, 2 top.
Tessellated Cone(double r1, double r2, double h, const Tolerance& tol, bool center = false);

// Torus about the z axis: tube of radius `minor` whose centre circle has radius `major`
// (major > minor > 0). Genus 1. N meridians and M parallels minimising 2NM subject to the
// bound minor (1 - cos(pi / M)) + (major + minor cos(pi / M)) (1 - cos(pi / N)), derived in
// primitives.cpp; tolerance.chordal must be below the minor radius. faceIds all 0.
Tessellated Torus(double major, double minor, const Tolerance& tol);

}  // namespace gestalt
