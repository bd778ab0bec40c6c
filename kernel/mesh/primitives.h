// Primitive solids tessellated to a tolerance.
//
// Each returns a closed, outward-oriented 2-manifold mesh whose vertices lie on the exact
// surface and whose largest distance from it (both ways: mesh to surface and surface to
// mesh) is at most tolerance.chordal, with as few triangles as that allows; where
// tolerance.angle > 0 the normals of neighbouring facets of the same faceId also differ by at
// most that angle (up to the rounding of the computed normals, ~1e-15 relative; edges between
// different faceIds are the shape's own creases, e.g. a cylinder's rims).
// `Tessellated` reports the bound actually met (computed from the segment counts, not
// sampled). Bad parameters (non-positive or non-finite sizes, a tolerance that asks for more
// than eps::kMaxSegments segments) throw InvalidInput. faceIds mark the kinds of face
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
};

// Axis-aligned box [0, size] (or centred on the origin); 12 triangles, exact.
// faceIds: 0..5 for -x, +x, -y, +y, -z, +z.
Mesh Box(const Vec3& size, bool center = false);

// Sphere of radius r about the origin. faceIds all 0.
Tessellated Sphere(double r, const Tolerance& tol);

// Cylinder along +z from z = 0 to h (or centred). faceIds: 0 side, 1 bottom, 2 top.
Tessellated Cylinder(double r, double h, const Tolerance& tol, bool center = false);

// Cone frustum along +z: radius r1 at the bottom, r2 at the top; one of them may be 0 (a
// cone with its apex on the axis). faceIds: 0 side, 1 bottom, 2 top.
Tessellated Cone(double r1, double r2, double h, const Tolerance& tol, bool center = false);

// Torus about the z axis: tube of radius `minor` whose centre circle has radius `major`
// (major > minor > 0). Genus 1. faceIds all 0.
Tessellated Torus(double major, double minor, const Tolerance& tol);

}  // namespace gestalt
