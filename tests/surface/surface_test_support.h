// Helpers of the surface tests: dense two-way deviation between a mesh and a reference.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "kernel/mesh/deviation.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::test {

// Largest distance from points sampled on the mesh's triangles (barycentric grid, `steps` per
// edge) to the reference mesh (brute force; keep both small).
inline double MeshToReference(const Mesh& mesh, const Mesh& reference, int steps = 4) {
  double worst = 0.0;
  for (const Triangle& t : mesh.triangles) {
    for (int i = 0; i <= steps; ++i) {
      for (int j = 0; i + j <= steps; ++j) {
        const double a = static_cast<double>(i) / steps, b = static_cast<double>(j) / steps;
        const Vec3 p = (1 - a - b) * mesh.positions[t[0]] + a * mesh.positions[t[1]] + b * mesh.positions[t[2]];
        worst = std::max(worst, DistanceToMesh(reference, p));
      }
    }
  }
  return worst;
}

// Largest distance from surface points f(u, v) on an n x n grid to the mesh.
inline double SurfaceToMesh(const std::function<Vec3(double, double)>& f, const Mesh& mesh, int n) {
  double worst = 0.0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) worst = std::max(worst, DistanceToMesh(mesh, f(double(i) / n, double(j) / n)));
  return worst;
}

// The teapot file: $GESTALT_SHARED_DATA/teapot.bpt, else /work/shared/data/teapot.bpt; "" if neither.
inline std::string TeapotPath() {
  for (const std::string& dir : {std::string(GESTALT_SHARED_DATA), std::string("/work/shared/data")}) {
    const std::string p = dir + "/teapot.bpt";
    if (std::filesystem::exists(p)) return p;
  }
  return "";
}

}  // namespace gestalt::test
