#include "kernel/mesh/weld.h"

#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

std::uint64_t Mix(std::uint64_t h) {  // splitmix64 finalizer
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    return Mix(static_cast<std::uint64_t>(c[0]) * 0x9e3779b97f4a7c15ULL ^ Mix(static_cast<std::uint64_t>(c[1]) + 0x632be59bd9b4e019ULL) ^
               Mix(static_cast<std::uint64_t>(c[2]) * 0x94d049bb133111ebULL));
  }
};

}  // namespace

WeldResult Weld(const Mesh& mesh, double epsilon, bool dropCollapsed) {
  mesh.CheckIndices("Weld");
  if (!(epsilon >= 0.0) || !std::isfinite(epsilon)) {
    throw InvalidInput("Weld: epsilon must be a finite length >= 0, got " + std::to_string(epsilon));
  }
  WeldResult r;
  const std::size_t n = mesh.positions.size();
  r.remap.resize(n);
  std::vector<std::uint32_t> firstOld;  // new index -> the old vertex that defines it
  if (epsilon == 0.0) {
    PositionWelder welder(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = welder.Insert(mesh.positions[i]);
      if (k == firstOld.size()) firstOld.push_back(static_cast<std::uint32_t>(i));
      r.remap[i] = k;
    }
    r.mesh.positions = welder.TakePositions();
  } else {
    // Grid of cell size epsilon: a vertex within epsilon lies in one of the 27 cells around.
    std::unordered_map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>, CellHash> grid;
    grid.reserve(n);
    const double eps2 = epsilon * epsilon;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& p = mesh.positions[i];
      const std::array<std::int64_t, 3> c = {static_cast<std::int64_t>(std::floor(p.x() / epsilon)),
                                             static_cast<std::int64_t>(std::floor(p.y() / epsilon)),
                                             static_cast<std::int64_t>(std::floor(p.z() / epsilon))};
      std::int64_t found = -1;
      for (int dx = -1; dx <= 1 && found < 0; ++dx)
        for (int dy = -1; dy <= 1 && found < 0; ++dy)
          for (int dz = -1; dz <= 1 && found < 0; ++dz) {
            const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == grid.end()) continue;
            for (std::uint32_t k : it->second) {
              if ((r.mesh.positions[k] - p).squaredNorm() <= eps2) {
                found = k;
                break;
              }
            }
          }
      if (found < 0) {
        found = static_cast<std::int64_t>(r.mesh.positions.size());
        r.mesh.positions.push_back(p);
        firstOld.push_back(static_cast<std::uint32_t>(i));
        grid[c].push_back(static_cast<std::uint32_t>(found));
      }
      r.remap[i] = static_cast<std::uint32_t>(found);
    }
  }
  r.mergedVertices = n - r.mesh.positions.size();
  if (!mesh.normals.empty()) {
    r.mesh.normals.reserve(firstOld.size());
    for (std::uint32_t old : firstOld) r.mesh.normals.push_back(mesh.normals[old]);
  }
  const bool ids = !mesh.faceIds.empty();
  r.mesh.triangles.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const Triangle w = {r.remap[t[0]], r.remap[t[1]], r.remap[t[2]]};
    if (dropCollapsed && (w[0] == w[1] || w[1] == w[2] || w[0] == w[2])) {
      ++r.droppedTriangles;
      continue;
    }
    r.mesh.triangles.push_back(w);
    if (ids) r.mesh.faceIds.push_back(mesh.faceIds[f]);
  }
  return r;
}

}  // namespace gestalt
