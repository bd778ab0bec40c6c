// Measured deviation between a mesh and an exact surface, both ways.
//
// This is what "measured deviation" means in gestalt's tests and benchmarks: the largest
// distance found by dense sampling, from points of the mesh to the exact surface (given as a
// distance function) and from points of the surface (given as parametrised patches) to the
// mesh. Both maxima are refined locally from the worst samples, so they come close to the
// true maxima, but they are SAMPLED, not proven: a measured value is a lower bound of the true
// one-sided Hausdorff distance, never an upper bound. Analytic bounds (Tessellated) are the
// proofs; this module checks them from below.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// One parametrised piece of an exact surface: point(u, v) for (u, v) in [0, 1]^2.
struct SurfacePatch {
  std::function<Vec3(double u, double v)> point;
  // Rough model-space lengths of the u and v parameter lines: they shape the sample grid
  // (more samples along the longer direction) and share the samples between patches by area.
  double uLength = 1.0;
  double vLength = 1.0;
};

// An exact surface as the measurement needs it: the unsigned distance from any point to the
// surface, and patches that together cover the surface.
struct ExactSurface {
  std::function<double(const Vec3&)> distance;
  std::vector<SurfacePatch> patches;
};

struct DeviationOptions {
  int triangleSteps = 6;           // each triangle sampled on a barycentric grid, steps per edge
  double surfaceSamplesPerTriangle = 12.0;  // parametric samples in total, per mesh triangle
  std::size_t minSurfaceSamples = 20'000;
  std::size_t refineCandidates = 48;        // worst samples each way refined by local search
};

// The largest sampled distances, and where they were found.
struct Deviation {
  double meshToSurface = 0.0;  // max over sampled mesh points of the distance to the surface
  double surfaceToMesh = 0.0;  // max over sampled surface points of the distance to the mesh
  Vec3 worstMeshPoint = Vec3::Zero();
  Vec3 worstSurfacePoint = Vec3::Zero();
  double Max() const { return meshToSurface > surfaceToMesh ? meshToSurface : surfaceToMesh; }
};

// Samples both ways (see the file comment). Throws InvalidInput for an empty or invalid mesh,
// a surface without a distance function or patches, or non-positive sampling options.
Deviation MeasureDeviation(const Mesh& mesh, const ExactSurface& surface, const DeviationOptions& options = {});

// Distance from p to the nearest point of the mesh (brute force; for a few points). Throws
// InvalidInput for an empty mesh.
double DistanceToMesh(const Mesh& mesh, const Vec3& p);

// Hausdorff distance between a closed mesh that encloses `centre` and the sphere of radius r
// about it, computed (to rounding), not sampled: a point p of the mesh is ||p - centre| - r|
// from the sphere, largest at a corner or at the triangle's point nearest the centre (|p -
// centre| is convex), and every ray from the centre meets the closed mesh, so no point of the
// sphere is farther from the mesh. Throws InvalidInput for an empty mesh.
double SphereHausdorff(const Mesh& mesh, const Vec3& centre, double r);

// Exact surfaces of the primitives, in the placements primitives.h uses.
ExactSurface SphereSurface(double r);
// The closed frustum: side from radius r1 at z0 to r2 at z1, with its two caps (a cap of
// radius 0 is a point and has no patch).
ExactSurface FrustumSurface(double r1, double r2, double z0, double z1);
ExactSurface TorusSurface(double major, double minor);

}  // namespace gestalt
