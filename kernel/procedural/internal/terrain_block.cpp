#include "kernel/procedural/internal/terrain_block.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt::internal {

Mesh TerrainSurface(const HeightGrid& grid, const Vec2& origin, double h) {
  Mesh m;
  const int nx = grid.nx, ny = grid.ny;
  m.positions.reserve(std::size_t(nx) * ny);
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a)
      m.positions.emplace_back(origin.x() + double(grid.i0 + a) * h, origin.y() + double(grid.j0 + b) * h,
                               grid.heights[std::size_t(b) * nx + a]);
  m.triangles.reserve(2 * std::size_t(nx - 1) * (ny - 1));
  for (int b = 0; b + 1 < ny; ++b) {
    for (int a = 0; a + 1 < nx; ++a) {
      const auto v = [&](int da, int db) { return static_cast<std::uint32_t>((b + db) * nx + a + da); };
      m.triangles.push_back({v(0, 0), v(1, 0), v(1, 1)});
      m.triangles.push_back({v(0, 0), v(1, 1), v(0, 1)});
    }
  }
  m.faceIds.assign(m.triangles.size(), 0);
  return m;
}

double TerrainMaxNormalAngle(const Mesh& m, int nx, int ny) {
  const int cx = nx - 1;
  const auto normal = [&](std::size_t t) {
    const Triangle& tri = m.triangles[t];
    return Vec3((m.positions[tri[1]] - m.positions[tri[0]]).cross(m.positions[tri[2]] - m.positions[tri[0]]));
  };
  const auto angle = [](const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); };
  double worst = 0.0;
  // Cell (a, b) holds triangles 2 c (below the diagonal) and 2 c + 1 (above), c = b cx + a.
  for (int b = 0; b + 1 < ny; ++b) {
    for (int a = 0; a < cx; ++a) {
      const std::size_t c = std::size_t(b) * cx + a;
      const Vec3 lower = normal(2 * c), upper = normal(2 * c + 1);
      worst = std::max(worst, angle(lower, upper));                                              // the diagonal
      if (b > 0) worst = std::max(worst, angle(lower, normal(2 * (c - cx) + 1)));                // bottom edge
      if (a + 1 < cx) worst = std::max(worst, angle(lower, normal(2 * (c + 1) + 1)));            // right edge
    }
  }
  return worst;
}

void CloseTerrainBlock(Mesh& m, const HeightGrid& grid, double base) {
  const double lowest = *std::min_element(grid.heights.begin(), grid.heights.end());
  if (!std::isfinite(base) || !(base < lowest)) {
    throw InvalidInput("FractalTerrain: the block's base (" + std::to_string(base) +
                       ") must be finite and below the lowest height of the tile (" + std::to_string(lowest) + ")");
  }
  const int nx = grid.nx, ny = grid.ny;
  // The boundary of the surface, counter-clockwise seen from +z, each corner once.
  std::vector<std::uint32_t> loop;
  const auto v = [&](int a, int b) { return static_cast<std::uint32_t>(b * nx + a); };
  for (int a = 0; a < nx - 1; ++a) loop.push_back(v(a, 0));
  for (int b = 0; b < ny - 1; ++b) loop.push_back(v(nx - 1, b));
  for (int a = nx - 1; a > 0; --a) loop.push_back(v(a, ny - 1));
  for (int b = ny - 1; b > 0; --b) loop.push_back(v(0, b));
  const auto first = static_cast<std::uint32_t>(m.positions.size());
  for (std::uint32_t t : loop) m.positions.emplace_back(m.positions[t].x(), m.positions[t].y(), base);
  const Vec3 lo = m.positions[v(0, 0)], hi = m.positions[v(nx - 1, ny - 1)];
  const auto centre = static_cast<std::uint32_t>(m.positions.size());
  m.positions.emplace_back(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), base);
  const auto n = static_cast<std::uint32_t>(loop.size());
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t t0 = loop[k], t1 = loop[(k + 1) % n], b0 = first + k, b1 = first + (k + 1) % n;
    m.triangles.push_back({t0, b0, b1});
    m.triangles.push_back({t0, b1, t1});
    m.faceIds.insert(m.faceIds.end(), {1, 1});
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    m.triangles.push_back({centre, first + (k + 1) % n, first + k});
    m.faceIds.push_back(2);
  }
}

}  // namespace gestalt::internal
