// The silhouette algorithm (lecture 6.3.2), with the contour kept per horizon column.
//
// Curves are drawn front to back by grid row, as the algorithm requires: the row nearest the
// eye along the axis across the curves first (for a parallel view the side the view direction
// comes from; for a perspective one by the distance of the row from the eye's coordinate). An
// order by the depth of each curve's middle sample, as before, put a steep ridge's top row
// ahead of the rows on its front slope, whose curves then lay inside the contour and were
// marked hidden. Two arrays hold the
// contour of everything drawn so far: upper[c] the smallest and lower[c] the largest pixel y
// (y down) at column x = c / columnsPerPixel (the lecture's j_max / j_min). A new curve is cut
// at the columns; on each piece the horizon is taken as linear between its two columns, so a
// piece is visible where it lies above the upper or below the lower horizon, with at most one
// crossing of each: the lecture's cases 1-4 (both ends outside on the same side, on opposite
// sides, one inside, both inside). The contour is updated after the whole curve, not after
// each piece, so a curve does not hide its own next piece at a shared column.
#include "render/heightfield.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "kernel/core/error.h"
#include "render/internal/mesh_view.h"

namespace gestalt {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

struct Builder {
  Drawing& d;
  bool open[2] = {false, false};  // current polyline of each kind continues
  void Add(const Vec2& a, const Vec2& b, LineKind kind) {
    const int k = kind == LineKind::kVisible ? 0 : 1;
    if (open[k]) {
      // Continue the last polyline of this kind when it ends at a.
      for (auto it = d.lines.rbegin(); it != d.lines.rend(); ++it)
        if (it->kind == kind) {
          if (it->points.back() == a) {
            it->points.push_back(b);
            return;
          }
          break;
        }
    }
    d.lines.push_back({{a, b}, kind, EdgeClass::kCurve, 0});
    open[k] = true;
  }
  void Break() { open[0] = open[1] = false; }
};

}  // namespace

HeightField HeightField::Sample(const std::function<double(double, double)>& f, double x0, double x1, double y0,
                                double y1, int nx, int ny) {
  if (nx < 2 || ny < 2) throw InvalidInput("HeightField::Sample: need at least 2 samples per axis");
  HeightField h{x0, x1, y0, y1, nx, ny, {}};
  h.z.resize(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) h.z[static_cast<std::size_t>(j) * nx + i] = f(h.X(i), h.Y(j));
  return h;
}

namespace {

// The evenly spaced values that `values` cluster at (within `tol`): their first and last and
// count, or false when they are not evenly spaced.
bool EvenGrid(std::vector<double> values, double tol, double& lo, double& hi, int& count) {
  std::sort(values.begin(), values.end());
  std::vector<double> centres{values.front()};
  for (double v : values)
    if (v - centres.back() > tol) centres.push_back(v);
  lo = centres.front();
  hi = centres.back();
  count = static_cast<int>(centres.size());
  if (count < 2) return false;
  const double step = (hi - lo) / (count - 1);
  for (int i = 0; i < count; ++i)
    if (std::abs(centres[i] - (lo + i * step)) > tol) return false;
  return true;
}

}  // namespace

HeightField HeightField::FromMesh(const Mesh& mesh) {
  mesh.CheckIndices("HeightField::FromMesh");
  if (mesh.positions.empty()) throw InvalidInput("HeightField::FromMesh: the mesh has no vertices");
  std::vector<double> xs, ys;
  for (const Vec3& p : mesh.positions) {
    if (!p.allFinite()) throw InvalidInput("HeightField::FromMesh: a vertex is not finite");
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  const auto [xmin, xmax] = std::minmax_element(xs.begin(), xs.end());
  const auto [ymin, ymax] = std::minmax_element(ys.begin(), ys.end());
  const double tol = 1e-9 * std::max({*xmax - *xmin, *ymax - *ymin, 1e-300});
  HeightField h;
  const std::string what = "HeightField::FromMesh: not a height field on a regular x-y grid: ";
  if (!EvenGrid(xs, tol, h.x0, h.x1, h.nx)) throw InvalidInput(what + "the vertices' x values are not evenly spaced");
  if (!EvenGrid(ys, tol, h.y0, h.y1, h.ny)) throw InvalidInput(what + "the vertices' y values are not evenly spaced");
  if (double(h.nx) * h.ny > double(mesh.positions.size()))
    throw InvalidInput(what + std::to_string(h.nx) + " x " + std::to_string(h.ny) + " grid points but only " +
                       std::to_string(mesh.positions.size()) + " vertices");
  h.z.assign(static_cast<std::size_t>(h.nx) * h.ny, -kNone);
  for (const Vec3& p : mesh.positions) {
    const int i = static_cast<int>(std::lround((p.x() - h.x0) / (h.x1 - h.x0) * (h.nx - 1)));
    const int j = static_cast<int>(std::lround((p.y() - h.y0) / (h.y1 - h.y0) * (h.ny - 1)));
    double& z = h.z[static_cast<std::size_t>(j) * h.nx + i];
    z = std::max(z, p.z());
  }
  const auto empty = std::count(h.z.begin(), h.z.end(), -kNone);
  if (empty > 0) throw InvalidInput(what + std::to_string(empty) + " grid points carry no vertex");
  return h;
}

Drawing DrawHeightField(const HeightField& field, const Camera& camera, const HeightFieldOptions& options) {
  if (field.nx < 2 || field.ny < 2 || field.z.size() != static_cast<std::size_t>(field.nx) * field.ny)
    throw InvalidInput("DrawHeightField: the field needs nx, ny >= 2 and nx * ny values");
  for (double v : field.z)
    if (!std::isfinite(v)) throw InvalidInput("DrawHeightField: the field has a value that is not finite");
  Drawing d;
  d.width = camera.Width();
  d.height = camera.Height();
  d.objects = {"heightfield"};
  const int cpp = std::max(1, options.columnsPerPixel);
  const int columns = d.width * cpp + 1;
  std::vector<double> upper(columns, kNone), lower(columns, -kNone);
  const Mat4 pixelFromWorld = camera.PixelFromWorld().Matrix();

  // Curves as lists of world points.
  const int curves = options.alongX ? field.ny : field.nx;
  const int samples = options.alongX ? field.nx : field.ny;
  auto world = [&](int curve, int k) {
    const int i = options.alongX ? k : curve, j = options.alongX ? curve : k;
    return Vec3(field.X(i), field.Y(j), field.At(i, j));
  };
  // Front to back by row: the key grows away from the eye along the axis across the curves.
  const int across = options.alongX ? 1 : 0;
  auto rowCoordinate = [&](int c) { return options.alongX ? field.Y(c) : field.X(c); };
  std::vector<double> key(curves);
  for (int c = 0; c < curves; ++c) {
    if (camera.IsPerspective()) {
      key[c] = std::abs(rowCoordinate(c) - camera.Eye()[across]);
    } else {  // the direction the projection collapses (oblique views too)
      key[c] = -internal::EyeOf(camera).towardEye[across] * rowCoordinate(c);
    }
  }
  std::vector<int> order(curves);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });

  Builder out{d};
  std::vector<Vec2> pts(samples);
  std::vector<char> ok(samples);
  for (int c : order) {
    for (int k = 0; k < samples; ++k) {
      const Vec3 p = world(c, k);
      const Vec4 h = pixelFromWorld * Vec4(p.x(), p.y(), p.z(), 1.0);
      ok[k] = h.w() > 0 && camera.CameraDepth(p) > 0;
      pts[k] = Vec2(h.x() / h.w(), h.y() / h.w());
    }
    out.Break();
    // The horizon between columns, linear; kNone where a column is still empty.
    auto horizon = [&](const std::vector<double>& arr, double col, double none) {
      const int c0 = std::clamp(static_cast<int>(std::floor(col)), 0, columns - 1);
      const int c1 = std::min(c0 + 1, columns - 1);
      if (std::isinf(arr[c0]) || std::isinf(arr[c1])) return none;
      return arr[c0] + (std::clamp(col, double(c0), double(c1)) - c0) * (arr[c1] - arr[c0]);
    };
    for (int k = 1; k < samples; ++k) {
      if (!ok[k - 1] || !ok[k]) {
        out.Break();
        continue;
      }
      const Vec2 a = pts[k - 1], b = pts[k];
      // Cut at the columns (x = col / cpp) the piece crosses.
      const double ca = a.x() * cpp, cb = b.x() * cpp;
      std::vector<double> cuts{0.0, 1.0};
      if (ca != cb)
        for (double col = std::ceil(std::min(ca, cb)); col < std::max(ca, cb); col += 1.0) {
          const double t = (col - ca) / (cb - ca);
          if (t > 0 && t < 1) cuts.push_back(t);
        }
      std::sort(cuts.begin(), cuts.end());
      for (std::size_t s = 1; s < cuts.size(); ++s) {
        const double t0 = cuts[s - 1], t1 = cuts[s];
        const Vec2 p = a + t0 * (b - a), q = a + t1 * (b - a);
        const double colMid = 0.5 * (p.x() + q.x()) * cpp;
        const double colP = ca == cb ? colMid : p.x() * cpp, colQ = ca == cb ? colMid : q.x() * cpp;
        // Signed distances to the horizons at both ends: visible where above (y < upper) or
        // below (y > lower).
        const double up0 = horizon(upper, colP, kNone), up1 = horizon(upper, colQ, kNone);
        const double lo0 = horizon(lower, colP, -kNone), lo1 = horizon(lower, colQ, -kNone);
        std::vector<std::pair<double, double>> visible;
        auto side = [&](double f0, double f1) {  // parameter range in [0, 1] where f < 0
          if (std::isinf(f0) || std::isinf(f1)) return f0 < 0 || f1 < 0 ? std::make_pair(0.0, 1.0) : std::make_pair(1.0, 0.0);
          if (f0 < 0 && f1 < 0) return std::make_pair(0.0, 1.0);
          if (f0 >= 0 && f1 >= 0) return std::make_pair(1.0, 0.0);
          const double u = f0 / (f0 - f1);
          return f0 < 0 ? std::make_pair(0.0, u) : std::make_pair(u, 1.0);
        };
        visible.push_back(side(p.y() - up0, q.y() - up1));   // above the upper horizon
        visible.push_back(side(lo0 - p.y(), lo1 - q.y()));   // below the lower horizon
        std::sort(visible.begin(), visible.end());
        double at = 0.0;
        for (const auto& [u0, u1] : visible) {
          if (!(u1 > u0)) continue;
          const double s0 = std::max(u0, at);
          if (s0 > at && options.keepHidden) out.Add(p + at * (q - p), p + s0 * (q - p), LineKind::kHidden);
          if (u1 > s0) out.Add(p + s0 * (q - p), p + u1 * (q - p), LineKind::kVisible);
          at = std::max(at, u1);
        }
        if (at < 1.0 && options.keepHidden) out.Add(p + at * (q - p), q, LineKind::kHidden);
      }
    }
    // Update the contour with this curve at every column it covers.
    for (int k = 1; k < samples; ++k) {
      if (!ok[k - 1] || !ok[k]) continue;
      const Vec2 a = pts[k - 1], b = pts[k];
      const double ca = a.x() * cpp, cb = b.x() * cpp;
      const int c0 = std::max(0, static_cast<int>(std::ceil(std::min(ca, cb))));
      const int c1 = std::min(columns - 1, static_cast<int>(std::floor(std::max(ca, cb))));
      for (int col = c0; col <= c1; ++col) {
        const double t = ca == cb ? 0.5 : std::clamp((col - ca) / (cb - ca), 0.0, 1.0);
        const double y = ca == cb ? std::min(a.y(), b.y()) : a.y() + t * (b.y() - a.y());
        const double y2 = ca == cb ? std::max(a.y(), b.y()) : y;
        upper[col] = std::min(upper[col], y);
        lower[col] = std::max(lower[col], y2);
      }
    }
  }
  return d;
}

}  // namespace gestalt
