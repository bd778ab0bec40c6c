// linear_extrude and rotate_extrude (OpenSCAD 2021.01, GeometryEvaluator.cc: extrudePolygon,
// add_slice, rotatePolygon, fill_ring; slice rules from calc.cc).
#include "kernel/shape2d/extrude.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/weld.h"
#include "kernel/shape2d/internal/triangulate.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGridFine = 1.0 / double(1 << 20);  // OpenSCAD's GRID_FINE

// True when b is a with the opposite orientation.
bool Opposite(const Triangle& a, const Triangle& b) {
  for (int k = 0; k < 3; ++k)
    if (a[0] == b[k] && a[1] == b[(k + 2) % 3] && a[2] == b[(k + 1) % 3]) return true;
  return false;
}

// A triangle soup welded by exact position; triangles that collapse are dropped.
class SoupBuilder {
 public:
  void Add(const Vec3& a, const Vec3& b, const Vec3& c) {
    const std::uint32_t i = welder_.Insert(a), j = welder_.Insert(b), k = welder_.Insert(c);
    if (i == j || j == k || i == k) return;
    triangles_.push_back({i, j, k});
  }
  // A closed mesh, turned outward if it came out inside out. Pairs of one triangle in both
  // orientations (a fin of no thickness: two walls meeting where a scale of 0 flattens the top
  // to a segment) cancel.
  Solid Finish(const char* where) {
    Mesh mesh;
    mesh.positions = welder_.TakePositions();
    std::map<std::array<std::uint32_t, 3>, std::vector<std::size_t>> byCorners;
    for (std::size_t i = 0; i < triangles_.size(); ++i) {
      std::array<std::uint32_t, 3> key = triangles_[i];
      std::sort(key.begin(), key.end());
      byCorners[key].push_back(i);
    }
    std::vector<bool> cancelled(triangles_.size(), false);
    for (const auto& [key, list] : byCorners) {
      for (std::size_t a = 0; a < list.size(); ++a) {
        for (std::size_t b = a + 1; b < list.size() && !cancelled[list[a]]; ++b) {
          if (cancelled[list[b]] || !Opposite(triangles_[list[a]], triangles_[list[b]])) continue;
          cancelled[list[a]] = cancelled[list[b]] = true;
        }
      }
    }
    for (std::size_t i = 0; i < triangles_.size(); ++i)
      if (!cancelled[i]) mesh.triangles.push_back(triangles_[i]);
    if (mesh.Empty()) return {};
    if (SignedVolume(mesh) < 0.0) mesh = mesh.Flipped();
    try {
      return Solid(mesh);
    } catch (const GeometryError& e) {
      throw GeometryError(std::string(where) + ": the result is not a valid solid: " + e.what());
    }
  }

 private:
  PositionWelder welder_;
  std::vector<Triangle> triangles_;
};

double ContourArea(const Contour2d& c) {
  double a = 0.0;
  for (std::size_t i = 0, n = c.size(); i < n; ++i) a += c[i].x() * c[(i + 1) % n].y() - c[(i + 1) % n].x() * c[i].y();
  return 0.5 * a;
}

std::vector<Contour2d> UsableContours(const Shape2d& shape) {
  std::vector<Contour2d> out;
  for (const Contour2d& c : shape.Contours())
    if (c.size() >= 3) out.push_back(c);
  return out;
}

void CheckFinite(double v, const char* what, const char* where) {
  if (!std::isfinite(v)) throw InvalidInput(std::string(where) + ": " + what + " must be finite");
}

double HelixLength(double rSqr, double height, double twist) {
  const double t = twist * kPi / 180.0;
  const double c = height / t;
  return t * std::sqrt(rSqr + c * c);
}

double ArchimedesLength(double a, double theta) {
  return 0.5 * a * (theta * std::sqrt(1 + theta * theta) + std::asinh(theta));
}

int HelixSlices(double rSqr, double height, double twist, const OpenScadFragments& f) {
  twist = std::fabs(twist);
  const int minSlices = std::max(int(std::ceil(twist / 120.0)), 1);
  if (std::sqrt(rSqr) < kGridFine) return minSlices;
  if (f.fn > 0.0) return std::max(int(std::ceil(twist / 360.0 * f.fn)), minSlices);
  const int faSlices = int(std::ceil(twist / f.fa));
  const int fsSlices = int(std::ceil(HelixLength(rSqr, height, twist) / f.fs));
  return std::max(std::min(faSlices, fsSlices), minSlices);
}

int ConicalHelixSlices(double rSqr, double height, double twist, double scale, const OpenScadFragments& f) {
  twist = std::fabs(twist);
  const double r = std::sqrt(rSqr);
  const int minSlices = std::max(int(std::ceil(twist / 120.0)), 1);
  if (r < kGridFine) return minSlices;
  if (f.fn > 0.0) return std::max(int(std::ceil(twist * f.fn / 360)), minSlices);
  const double rads = twist * kPi / 180.0;
  const double angleEnd = scale > 1 ? rads * scale / (scale - 1) : rads / (1 - scale);
  const double angleStart = angleEnd - rads;
  const double a = r / angleEnd;
  const double spiral = ArchimedesLength(a, angleEnd) - ArchimedesLength(a, angleStart);
  const double total = std::sqrt(spiral * spiral + height * height);
  const int fsSlices = int(std::ceil(total / f.fs));
  const int faSlices = int(std::ceil(twist / f.fa));
  return std::max(std::min(faSlices, fsSlices), minSlices);
}

int DiagonalSlices(double deltaSqr, double height, const OpenScadFragments& f) {
  if (std::sqrt(deltaSqr) < kGridFine) return 1;
  if (f.fn > 0.0) return std::max(int(f.fn), 1);
  return std::max(int(std::ceil(std::sqrt(deltaSqr + height * height) / f.fs)), 1);
}

// The 2x2 map of slice j of n: Scaling(scale_j) * Rotation2D(-rot_j), as OpenSCAD builds it.
Eigen::Matrix2d SliceMatrix(const LinearExtrudeOptions& o, int j, int n) {
  const double rot = o.twist * j / n;
  const Vec2 s(1 - (1 - o.scale.x()) * j / n, 1 - (1 - o.scale.y()) * j / n);
  const double a = -rot * kPi / 180.0;
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return s.asDiagonal() * r;
}

}  // namespace

int LinearExtrudeSlices(const Shape2d& shape, const LinearExtrudeOptions& o) {
  if (o.slices > 0) return o.slices;
  OpenScadFragments f = o.fragments;
  f.fa = std::max(f.fa, 0.01);
  f.fs = std::max(f.fs, 0.01);
  double maxR1Sqr = 0.0, maxDeltaSqr = 0.0;
  for (const Contour2d& c : shape.Contours()) {
    for (const Vec2& v : c) {
      maxR1Sqr = std::max(maxR1Sqr, v.squaredNorm());
      maxDeltaSqr = std::max(maxDeltaSqr, (v - v.cwiseProduct(o.scale)).squaredNorm());
    }
  }
  if (o.twist != 0.0) {
    if (o.chordal > 0.0) {
      const double r = std::sqrt(maxR1Sqr);
      if (r <= o.chordal) return std::max(int(std::ceil(std::fabs(o.twist) / 120.0)), 1);
      const double step = 2.0 * std::acos(1.0 - o.chordal / r);  // radians per slice
      return std::max(int(std::ceil(std::fabs(o.twist) * kPi / 180.0 / step)),
                      std::max(int(std::ceil(std::fabs(o.twist) / 120.0)), 1));
    }
    if (o.scale.x() == 1.0 && o.scale.y() == 1.0) return HelixSlices(maxR1Sqr, o.height, o.twist, f);
    if (o.scale.x() != o.scale.y()) {
      return std::max(ConicalHelixSlices(maxR1Sqr, o.height, o.twist, o.scale.x(), f),
                      DiagonalSlices(maxDeltaSqr, o.height, f));
    }
    return ConicalHelixSlices(maxR1Sqr, o.height, o.twist, o.scale.x(), f);
  }
  if (o.scale.x() != o.scale.y() && o.chordal <= 0.0) return DiagonalSlices(maxDeltaSqr, o.height, f);
  return 1;
}

// The images of the contours' vertices under `map`, a map onto a line (a zero scale), with
// images closer than 1e-12 of the line's extent made one point (sorted along the line).
std::map<std::pair<double, double>, Vec2> MergedTop(const std::vector<Contour2d>& contours, const Eigen::Matrix2d& map) {
  std::vector<std::pair<Vec2, Vec2>> images;  // (vertex, image)
  for (const Contour2d& c : contours)
    for (const Vec2& v : c) images.emplace_back(v, map * v);
  const int axis = map.row(0).isZero() ? 1 : 0;  // the coordinate that varies
  std::sort(images.begin(), images.end(), [axis](const auto& a, const auto& b) { return a.second[axis] < b.second[axis]; });
  double extent = 0.0;
  for (const auto& [v, p] : images) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  std::map<std::pair<double, double>, Vec2> out;
  for (std::size_t i = 0; i < images.size(); ++i) {
    Vec2 p = images[i].second;
    if (i > 0 && (p - images[i - 1].second).norm() <= 1e-12 * extent) p = out.at({images[i - 1].first.x(), images[i - 1].first.y()});
    out[{images[i].first.x(), images[i].first.y()}] = p;
  }
  return out;
}

Solid LinearExtrude(const Shape2d& shape, const LinearExtrudeOptions& o) {
  const char* where = "linear_extrude";
  CheckFinite(o.height, "height", where);
  CheckFinite(o.twist, "twist", where);
  if (!(o.height > 0.0)) throw InvalidInput("linear_extrude: height must be positive, got " + std::to_string(o.height));
  if (!o.scale.allFinite() || o.scale.x() < 0.0 || o.scale.y() < 0.0) {
    throw InvalidInput("linear_extrude: scale must be finite and non-negative");
  }
  if (o.slices < 0) throw InvalidInput("linear_extrude: slices must not be negative");
  const std::vector<Contour2d> contours = UsableContours(shape);
  if (contours.empty()) return {};
  const int n = LinearExtrudeSlices(shape, o);
  if (n > eps::kMaxSegments) throw InvalidInput("linear_extrude: " + std::to_string(n) + " slices are too many");
  const double h1 = o.center ? -o.height / 2.0 : 0.0;
  const double h2 = o.center ? o.height / 2.0 : o.height;

  SoupBuilder soup;
  std::vector<Eigen::Matrix2d> maps;
  std::vector<double> heights;
  for (int j = 0; j <= n; ++j) {
    maps.push_back(SliceMatrix(o, j, n));
    heights.push_back(j == n ? h2 : h1 + (h2 - h1) * j / n);
  }
  // A top scaled to a segment: its points, which lie on one line, merged where they are equal
  // up to the rounding of the rotation (cos(90 degrees) is 6e-17 in radians), so the walls
  // meeting there share their vertices.
  const bool flatTop = o.scale.x() == 0.0 || o.scale.y() == 0.0;
  std::map<std::pair<double, double>, Vec2> top;
  if (flatTop) top = MergedTop(contours, maps[n]);
  auto at = [&](const Vec2& v, int j) {
    const Vec2 p = j == n && flatTop ? top.at({v.x(), v.y()}) : Vec2(maps[j] * v);
    return Vec3(p.x(), p.y(), heights[j]);
  };
  // Caps: the region's triangles, bottom reversed; a top without area has none.
  std::vector<Vec2> flat;
  for (const Contour2d& c : contours) flat.insert(flat.end(), c.begin(), c.end());
  for (const auto& t : internal::TriangulateContours(contours)) {
    soup.Add(at(flat[t[0]], 0), at(flat[t[2]], 0), at(flat[t[1]], 0));
    if (!flatTop) soup.Add(at(flat[t[0]], n), at(flat[t[1]], n), at(flat[t[2]], n));
  }
  // Sides: OpenSCAD 2021.01's add_slice. Each side quad is split along its shorter diagonal in
  // xy; diagonals equal to 1e-12 (symmetric shapes, a vertex on the twist's axis) by the
  // contour's orientation and the twist's direction (what openscad's output shows; its exact
  // comparison of the rounded lengths decides the same on the cases tried, ours cannot see its
  // rounding); except into a top with a zero scale, where
  // the longer diagonal keeps the two walls meeting there from forming ears of no thickness.
  for (int j = 0; j < n; ++j) {
    const double rot1 = o.twist * j / n, rot2 = o.twist * (j + 1) / n;
    const bool backTwist = rot2 <= rot1;
    const bool anyZero = j + 1 == n && flatTop;
    for (const Contour2d& c : contours) {
      const bool positive = ContourArea(c) > 0.0;
      const bool flip = !positive != backTwist;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const Vec2& a = c[i];
        const Vec2& b = c[(i + 1) % c.size()];
        const Vec2 p1 = maps[j] * a, p2 = maps[j + 1] * a, c1 = maps[j] * b, c2 = maps[j + 1] * b;
        const double d1 = (p1 - c2).squaredNorm(), d2 = (c1 - p2).squaredNorm();
        const bool tie = std::fabs(d1 - d2) <= 1e-12 * std::max(d1, d2);
        const bool splitFirst = tie ? !flip : d1 < d2;
        const Vec3 prev1 = at(a, j), prev2 = at(a, j + 1), curr1 = at(b, j), curr2 = at(b, j + 1);
        // Outward for a counter-clockwise contour.
        if (splitFirst != anyZero) {
          soup.Add(prev1, curr1, curr2);
          soup.Add(prev1, curr2, prev2);
        } else {
          soup.Add(prev1, curr1, prev2);
          soup.Add(prev2, curr1, curr2);
        }
      }
    }
  }
  return soup.Finish(where);
}

int RotateExtrudeFragments(const Shape2d& shape, const RotateExtrudeOptions& o) {
  double minX = 0.0, maxX = 0.0;
  for (const Contour2d& c : shape.Contours())
    for (const Vec2& v : c) {
      minX = std::min(minX, v.x());
      maxX = std::max(maxX, v.x());
    }
  const double r = maxX - minX;
  if (o.chordal > 0.0) {
    if (r <= o.chordal) return std::max(int(std::ceil(std::fabs(o.angle) / 120.0)), 1);
    const double step = 2.0 * std::acos(1.0 - o.chordal / r);
    return std::max(int(std::ceil(std::fabs(o.angle) * kPi / 180.0 / step)), std::max(int(std::ceil(std::fabs(o.angle) / 120.0)), 1));
  }
  return int(std::fmax(OpenScadFragmentCount(r, o.fragments) * std::fabs(o.angle) / 360.0, 1.0));
}

Solid RotateExtrude(const Shape2d& shape, const RotateExtrudeOptions& o) {
  const char* where = "rotate_extrude";
  CheckFinite(o.angle, "angle", where);
  if (o.angle == 0.0 || std::fabs(o.angle) > 360.0) {
    throw InvalidInput("rotate_extrude: angle must be in [-360, 360] and not 0, got " + std::to_string(o.angle));
  }
  const std::vector<Contour2d> contours = UsableContours(shape);
  if (contours.empty()) return {};
  double minX = 0.0, maxX = 0.0;
  for (const Contour2d& c : contours)
    for (const Vec2& v : c) {
      minX = std::min(minX, v.x());
      maxX = std::max(maxX, v.x());
    }
  if (minX < 0.0 && maxX > 0.0) {
    throw InvalidInput("rotate_extrude: the profile crosses the axis (x from " + std::to_string(minX) + " to " +
                       std::to_string(maxX) + "); all points must have the same sign of x");
  }
  const bool full = o.angle == 360.0 || o.angle == -360.0;
  const int n = RotateExtrudeFragments(shape, o);
  // Ring j's angle `a` in OpenSCAD's convention: vertex (x sin a, x cos a, y).
  auto angleOf = [&](int j) {
    if (o.angle == 360.0) return -90.0 + ((j % n) * 360.0) / n;
    return 90.0 - (j * o.angle) / n;
  };
  std::vector<double> sines(n + 1), cosines(n + 1);
  for (int j = 0; j <= n; ++j) {
    sines[j] = OpenScadSinDegrees(angleOf(j));
    cosines[j] = OpenScadCosDegrees(angleOf(j));
  }
  if (full) {
    sines[n] = sines[0];
    cosines[n] = cosines[0];
  }
  auto at = [&](const Vec2& v, int j) { return Vec3(v.x() * sines[j], v.x() * cosines[j], v.y()); };

  SoupBuilder soup;
  if (!full) {
    std::vector<Vec2> flat;
    for (const Contour2d& c : contours) flat.insert(flat.end(), c.begin(), c.end());
    for (const auto& t : internal::TriangulateContours(contours)) {
      soup.Add(at(flat[t[0]], 0), at(flat[t[1]], 0), at(flat[t[2]], 0));
      soup.Add(at(flat[t[0]], n), at(flat[t[2]], n), at(flat[t[1]], n));
    }
  }
  // Side quads are planar (an isosceles trapezoid), so the diagonal does not change the shape.
  for (int j = 0; j < n; ++j) {
    for (const Contour2d& c : contours) {
      for (std::size_t i = 0; i < c.size(); ++i) {
        const Vec2& a = c[i];
        const Vec2& b = c[(i + 1) % c.size()];
        soup.Add(at(a, j), at(b, j + 1), at(b, j));
        soup.Add(at(a, j), at(a, j + 1), at(b, j + 1));
      }
    }
  }
  return soup.Finish(where);
}

}  // namespace gestalt
