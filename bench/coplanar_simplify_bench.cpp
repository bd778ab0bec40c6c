// SimplifyCoplanar (kernel/csg/fast/coplanar_simplify.h): time against size. Boxes whose six faces
// are n x n grids of quads (12 n^2 triangles; every vertex but the 8 corners is removable) and,
// for the fan case, the same boxes with every triangle split at a random interior point. The
// result must be the box's 12 triangles; the time per input triangle shows the scaling.
// Usage: bench_coplanar_simplify [--max-n N] (default 512: 3.1M triangles).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <tuple>
#include <vector>

#include "kernel/csg/fast/coplanar_simplify.h"
#include "kernel/mesh/measures.h"

namespace {

using gestalt::Mesh;
using gestalt::Triangle;
using gestalt::Vec3;

// The box [0,1]^3 with faces of n x n quads, plane id per face.
void GridBox(int n, Mesh& m, std::vector<std::uint32_t>& planeIds) {
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = index.emplace(std::tuple(i, j, k), static_cast<std::uint32_t>(m.positions.size()));
    if (fresh) m.positions.emplace_back(double(i) / n, double(j) / n, double(k) / n);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int s = 0; s < n; ++s)
        for (int t = 0; t < n; ++t) {
          auto at = [&](int ds, int dt) {
            int c[3];
            c[axis] = side * n;
            c[(axis + 1) % 3] = s + ds;
            c[(axis + 2) % 3] = t + dt;
            return vertex(c[0], c[1], c[2]);
          };
          const std::uint32_t q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          for (Triangle tri : {Triangle{q[0], q[1], q[2]}, Triangle{q[0], q[2], q[3]}}) {
            // (s, t) axes are (axis+1, axis+2): counter-clockwise seen from +axis.
            if (side == 0) std::swap(tri[1], tri[2]);
            m.triangles.push_back(tri);
            planeIds.push_back(static_cast<std::uint32_t>(2 * axis + side));
          }
        }
}

// Every triangle split at a random interior point (on the face's plane exactly).
void SplitAll(Mesh& m, std::vector<std::uint32_t>& planeIds, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  const std::size_t n = m.triangles.size();
  for (std::size_t t = 0; t < n; ++t) {
    const Triangle tri = m.triangles[t];
    const Vec3& a = m.positions[tri[0]];
    const double w0 = u(rng), w1 = u(rng), w2 = u(rng), sum = w0 + w1 + w2;
    const auto v = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back(a + (w1 / sum) * (m.positions[tri[1]] - a) + (w2 / sum) * (m.positions[tri[2]] - a));
    m.triangles[t] = {tri[0], tri[1], v};
    m.triangles.push_back({tri[1], tri[2], v});
    m.triangles.push_back({tri[2], tri[0], v});
    planeIds.push_back(planeIds[t]);
    planeIds.push_back(planeIds[t]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int maxN = 512;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--max-n") == 0) maxN = std::atoi(argv[i + 1]);
  std::printf("| case | n | triangles in | triangles out | volume | seconds | ns per input triangle |\n|---|---|---|---|---|---|---|\n");
  for (int fans = 0; fans < 2; ++fans)
    for (int n = 16; n <= maxN; n *= 2) {
      Mesh m;
      std::vector<std::uint32_t> planeIds;
      GridBox(n, m, planeIds);
      if (fans) SplitAll(m, planeIds, 7);
      const std::size_t in = m.triangles.size();
      const auto t0 = std::chrono::steady_clock::now();
      gestalt::internal::SimplifyCoplanar(m, planeIds, 1e-9);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("| %s | %d | %zu | %zu | %.15g | %.3f | %.0f |\n", fans ? "grid, each triangle split" : "grid", n, in,
                  m.triangles.size(), gestalt::SignedVolume(m), s, 1e9 * s / in);
    }
  return 0;
}
