#include "kernel/surface/interpolate_surface.h"

#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/interpolate.h"

namespace gestalt {
namespace {
// The control polygon 3(k−1)+1 points of the C¹ construction through k points.
std::vector<Vec3> Polygon(const std::vector<Vec3>& q) {
  const PiecewiseBezier<3> c = InterpolateC1Bezier<3>(q);
  std::vector<Vec3> out;
  for (const Bezier<3>& s : c.Segments()) {
    const auto& p = s.ControlPoints();
    if (out.empty()) out.push_back(p[0]);
    for (std::size_t k = 1; k < p.size(); ++k) out.push_back(p[k]);
  }
  // Corners exactly the data points (the construction passes them through unchanged).
  for (std::size_t k = 0; k < q.size(); ++k) out[3 * k] = q[k];
  return out;
}
}  // namespace

std::vector<BezierSurface> InterpolateGrid(const std::vector<Vec3>& points, int rows, int cols) {
  if (rows < 2 || cols < 2) throw InvalidInput("InterpolateGrid: the grid must be at least 2 x 2");
  if (points.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) {
    throw InvalidInput("InterpolateGrid: " + std::to_string(rows) + " x " + std::to_string(cols) + " needs " +
                       std::to_string(rows * cols) + " points, got " + std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InvalidInput("InterpolateGrid: point " + std::to_string(i) + " is not finite");
  }
  const int nc = 3 * (cols - 1) + 1, nr = 3 * (rows - 1) + 1;
  std::vector<std::vector<Vec3>> rowPolys;
  for (int i = 0; i < rows; ++i) {
    rowPolys.push_back(Polygon(std::vector<Vec3>(points.begin() + i * cols, points.begin() + (i + 1) * cols)));
  }
  std::vector<Vec3> grid(static_cast<std::size_t>(nr * nc));  // grid[r * nc + c]
  for (int c = 0; c < nc; ++c) {
    std::vector<Vec3> col;
    for (int i = 0; i < rows; ++i) col.push_back(rowPolys[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)]);
    const std::vector<Vec3> p = Polygon(col);
    for (int r = 0; r < nr; ++r) grid[static_cast<std::size_t>(r * nc + c)] = p[static_cast<std::size_t>(r)];
  }
  std::vector<BezierSurface> out;
  for (int a = 0; a + 1 < rows; ++a) {
    for (int b = 0; b + 1 < cols; ++b) {
      std::vector<Vec3> pts;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) pts.push_back(grid[static_cast<std::size_t>((3 * a + i) * nc + 3 * b + j)]);
      out.emplace_back(3, 3, std::move(pts));
    }
  }
  return out;
}

}  // namespace gestalt
