// Shape2d through Clipper 6.4 (libpolyclipping): fixed-point conversion, booleans, offsets.
#include "kernel/shape2d/shape2d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <polyclipping/clipper.hpp>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"

namespace gestalt {
namespace {

namespace cl = ClipperLib;
constexpr double kPi = 3.14159265358979323846;

// Coordinates beyond this (in grid units) are refused: Clipper's own limit is 2^62.
constexpr double kMaxGridCoordinate = 4.0e18;

cl::cInt ToGrid(double v, const Grid2d& grid, const char* where) {
  const double s = std::trunc(v * grid.scale);
  if (!std::isfinite(s) || std::fabs(s) > kMaxGridCoordinate) {
    throw InvalidInput(std::string(where) + ": coordinate " + std::to_string(v) +
                       " is not finite or beyond the 2D grid's range (scale " + std::to_string(grid.scale) + ")");
  }
  return static_cast<cl::cInt>(s);
}

void CheckGrid(const Grid2d& grid, const char* where) {
  if (!(grid.scale > 0.0) || !std::isfinite(grid.scale)) {
    throw InvalidInput(std::string(where) + ": Grid2d.scale must be positive and finite");
  }
}

cl::Paths ToPaths(const Shape2d& shape, const Grid2d& grid, const char* where) {
  cl::Paths paths;
  paths.reserve(shape.Contours().size());
  for (const Contour2d& c : shape.Contours()) {
    cl::Path p;
    p.reserve(c.size());
    for (const Vec2& v : c) p.emplace_back(ToGrid(v.x(), grid, where), ToGrid(v.y(), grid, where));
    if (p.size() >= 3) paths.push_back(std::move(p));
  }
  return paths;
}

Shape2d FromPaths(const cl::Paths& paths, const Grid2d& grid) {
  std::vector<Contour2d> contours;
  contours.reserve(paths.size());
  for (const cl::Path& given : paths) {
    // As OpenSCAD 2021.01's ClipperUtils::toPolygon2d: CleanPolygon (default distance 1.415
    // grid steps) drops vertices that nearly repeat their neighbour or lie on the line through
    // their neighbours, and so the slivers a union of many polygons leaves along its outline.
    cl::Path p;
    cl::CleanPolygon(given, p);
    if (p.size() < 3) continue;
    Contour2d c;
    c.reserve(p.size());
    for (const cl::IntPoint& q : p) c.emplace_back(double(q.X) / grid.scale, double(q.Y) / grid.scale);
    contours.push_back(std::move(c));
  }
  return Shape2d(std::move(contours));
}

// True when some edge of the paths is traversed in both directions: Clipper 6.4 with
// StrictlySimple occasionally leaves the union of two polygons sharing an edge as two
// contours along that edge, split at a scanbeam (OpenSCAD's example020 spring: quads sharing
// an edge came out as two contours, each with a new vertex on the shared edge), which an
// extrusion turns into an inner wall (non-manifold edges, duplicate triangles).
bool HasOppositeEdges(const cl::Paths& paths) {
  std::vector<std::array<cl::cInt, 4>> edges;
  for (const cl::Path& p : paths)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const cl::IntPoint &a = p[i], &b = p[(i + 1) % p.size()];
      edges.push_back({a.X, a.Y, b.X, b.Y});
    }
  std::sort(edges.begin(), edges.end());
  for (const auto& e : edges)
    if (std::binary_search(edges.begin(), edges.end(), std::array<cl::cInt, 4>{e[2], e[3], e[0], e[1]})) return true;
  return false;
}

// Runs one Clipper operation; Clipper reports trouble by throwing clipperException.
// Output whose contours run along each other (above) is united once more, which merges them.
Shape2d Clip(const cl::Paths& subject, const cl::Paths& clip, cl::ClipType type, cl::PolyFillType fill,
             const Grid2d& grid, const char* where) {
  cl::Paths out;
  // Clipper reports no solution for input without area (it has no scanbeam): that is empty.
  auto hasArea = [](const cl::Paths& paths) {
    for (const cl::Path& p : paths)
      if (cl::Area(p) != 0.0) return true;
    return false;
  };
  if (!hasArea(subject) && (type != cl::ctUnion || !hasArea(clip))) return {};
  try {
    cl::Clipper c;
    c.StrictlySimple(true);
    c.AddPaths(subject, cl::ptSubject, true);
    if (!clip.empty()) c.AddPaths(clip, cl::ptClip, true);
    if (!c.Execute(type, out, fill, fill)) throw GeometryError(std::string(where) + ": Clipper failed");
    for (int pass = 0; pass < 2 && HasOppositeEdges(out); ++pass) {
      cl::Clipper again;
      again.StrictlySimple(true);
      again.AddPaths(out, cl::ptSubject, true);
      cl::Paths merged;
      if (!again.Execute(cl::ctUnion, merged, cl::pftNonZero, cl::pftNonZero)) break;
      out = std::move(merged);
    }
  } catch (const cl::clipperException& e) {
    throw InvalidInput(std::string(where) + ": " + e.what());
  }
  return FromPaths(out, grid);
}

double ContourArea(const Contour2d& c) {
  double a = 0.0;
  for (std::size_t i = 0, n = c.size(); i < n; ++i) {
    const Vec2& p = c[i];
    const Vec2& q = c[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

}  // namespace

std::size_t Shape2d::VertexCount() const {
  std::size_t n = 0;
  for (const auto& c : contours_) n += c.size();
  return n;
}

double Shape2d::Area() const {
  double a = 0.0;
  for (const auto& c : contours_) a += ContourArea(c);
  return a;
}

BBox Shape2d::Bounds() const {
  BBox b;
  for (const auto& c : contours_)
    for (const Vec2& v : c) b.Add(Vec3(v.x(), v.y(), 0.0));
  return b;
}

Shape2d Shape2d::Transformed(const Affine2d& t) const {
  const bool mirror = t.linear.determinant() < 0.0;
  std::vector<Contour2d> out = contours_;
  for (Contour2d& c : out) {
    for (Vec2& v : c) v = t.linear * v + t.translation;
    if (mirror) std::reverse(c.begin(), c.end());
  }
  return Shape2d(std::move(out));
}

Shape2d Shape2d::Normalized(const Grid2d& grid) const {
  CheckGrid(grid, "Shape2d::Normalized");
  return Clip(ToPaths(*this, grid, "Shape2d::Normalized"), {}, cl::ctUnion, cl::pftNonZero, grid,
              "Shape2d::Normalized");
}

Shape2d Union(const Shape2d& a, const Shape2d& b, const Grid2d& grid) {
  CheckGrid(grid, "Union");
  return Clip(ToPaths(a, grid, "Union"), ToPaths(b, grid, "Union"), cl::ctUnion, cl::pftNonZero, grid, "Union");
}

Shape2d Difference(const Shape2d& a, const Shape2d& b, const Grid2d& grid) {
  CheckGrid(grid, "Difference");
  return Clip(ToPaths(a, grid, "Difference"), ToPaths(b, grid, "Difference"), cl::ctDifference, cl::pftNonZero,
              grid, "Difference");
}

Shape2d Intersection(const Shape2d& a, const Shape2d& b, const Grid2d& grid) {
  CheckGrid(grid, "Intersection");
  const cl::Paths pa = ToPaths(a, grid, "Intersection"), pb = ToPaths(b, grid, "Intersection");
  if (pa.empty() || pb.empty()) return {};
  return Clip(pa, pb, cl::ctIntersection, cl::pftNonZero, grid, "Intersection");
}

Shape2d UnionAll(const std::vector<Shape2d>& shapes, const Grid2d& grid) {
  CheckGrid(grid, "UnionAll");
  cl::Paths all;
  for (const Shape2d& s : shapes) {
    cl::Paths p = ToPaths(s, grid, "UnionAll");
    all.insert(all.end(), p.begin(), p.end());
  }
  return Clip(all, {}, cl::ctUnion, cl::pftNonZero, grid, "UnionAll");
}

Shape2d Offset(const Shape2d& shape, const OffsetOptions& o, const Grid2d& grid) {
  CheckGrid(grid, "Offset");
  if (!std::isfinite(o.amount)) throw InvalidInput("Offset: the amount must be finite");
  const cl::Paths input = ToPaths(shape.Normalized(grid), grid, "Offset");
  if (o.amount == 0.0) return FromPaths(input, grid);
  cl::JoinType join = cl::jtMiter;
  double arcTolerance = 0.25;  // Clipper's default; only used by jtRound
  if (o.kind == OffsetOptions::Kind::kRound) {
    join = cl::jtRound;
    const double r = std::fabs(o.amount);
    if (o.chordal > 0.0) {
      arcTolerance = std::min(o.chordal, r);
    } else {
      const int n = OpenScadFragmentCount(r, o.fragments);
      arcTolerance = r * (1.0 - std::cos(kPi / n));  // OpenSCAD: |r| (1 - cos_degrees(180 / n))
    }
    arcTolerance *= grid.scale;
  } else if (o.chamfer) {
    join = cl::jtSquare;
  }
  cl::ClipperOffset co(1000000.0, arcTolerance);
  cl::Paths out;
  try {
    co.AddPaths(input, join, cl::etClosedPolygon);
    co.Execute(out, o.amount * grid.scale);
  } catch (const cl::clipperException& e) {
    throw InvalidInput(std::string("Offset: ") + e.what());
  }
  // Clipper's offset output may touch itself; one union makes it simple again.
  return Clip(out, {}, cl::ctUnion, cl::pftNonZero, grid, "Offset");
}

Shape2d StrokePolyline(const std::vector<Vec2>& line, double width, LineCap cap, double scale) {
  if (line.size() < 2 || !(width > 0.0)) return {};
  const Grid2d grid{scale};
  CheckGrid(grid, "StrokePolyline");
  cl::Path p;
  for (const Vec2& v : line) p.emplace_back(ToGrid(v.x(), grid, "StrokePolyline"), ToGrid(v.y(), grid, "StrokePolyline"));
  const cl::EndType end = cap == LineCap::kButt ? cl::etOpenButt : cap == LineCap::kRound ? cl::etOpenRound : cl::etOpenSquare;
  cl::ClipperOffset co;  // miter limit 2, arc tolerance 0.25 grid units: Clipper's defaults
  cl::Paths out;
  co.AddPath(p, cl::jtMiter, end);
  co.Execute(out, width / 2.0 * scale);
  std::vector<Contour2d> contours;
  for (const cl::Path& q : out) {
    Contour2d c;
    for (const cl::IntPoint& v : q) c.emplace_back(double(v.X) / scale, double(v.Y) / scale);
    contours.push_back(std::move(c));
  }
  return Shape2d(std::move(contours));
}

Shape2d ConvexHull2d(const Shape2d& shape) {
  std::vector<Vec2> pts;
  for (const auto& c : shape.Contours()) pts.insert(pts.end(), c.begin(), c.end());
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  // Andrew's monotone chain. The orientation test is the plain double determinant: hull
  // vertices are input vertices, so a misjudged nearly-collinear point changes the hull by at
  // most that point's distance from the chord (~1e-16 relative).
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  if (hull.size() < 3) return {};
  return Shape2d({hull});
}

Shape2d MinkowskiConvex2d(const Shape2d& a, const Shape2d& b) {
  std::vector<Vec2> sums;
  for (const auto& ca : a.Contours())
    for (const Vec2& p : ca)
      for (const auto& cb : b.Contours())
        for (const Vec2& q : cb) sums.push_back(p + q);
  return ConvexHull2d(Shape2d({sums}));
}

Shape2d Minkowski2d(const Shape2d& a, const Shape2d& b, const Grid2d& grid) {
  CheckGrid(grid, "Minkowski2d");
  const cl::Paths lhs = ToPaths(a.Normalized(grid), grid, "Minkowski2d");
  const cl::Paths rhs = ToPaths(b.Normalized(grid), grid, "Minkowski2d");
  if (lhs.empty() || rhs.empty()) return {};
  cl::Paths terms;
  // The outlines convolved pairwise (Clipper's quads, each turned counter-clockwise) ...
  for (const cl::Path& q : rhs) {
    for (const cl::Path& p : lhs) {
      cl::Paths sum;
      cl::MinkowskiSum(p, q, sum, true);
      terms.insert(terms.end(), sum.begin(), sum.end());
    }
  }
  // ... and the insides: each operand moved by a vertex of each outer outline of the other.
  auto fill = [&terms](const cl::Paths& x, const cl::Paths& y) {
    for (const cl::Path& q : y) {
      if (q.empty() || !cl::Orientation(q)) continue;
      for (const cl::Path& p : x) {
        cl::Path moved;
        for (const cl::IntPoint& v : p) moved.emplace_back(v.X + q[0].X, v.Y + q[0].Y);
        terms.push_back(std::move(moved));
      }
    }
  };
  fill(lhs, rhs);
  fill(rhs, lhs);
  return Clip(terms, {}, cl::ctUnion, cl::pftNonZero, grid, "Minkowski2d");
}

Shape2d Square(const Vec2& size, bool center) {
  if (!(size.x() > 0.0) || !(size.y() > 0.0) || !size.allFinite()) {
    throw InvalidInput("Square: size must be positive and finite in x and y");
  }
  const Vec2 lo = center ? Vec2(-size / 2.0) : Vec2::Zero();
  const Vec2 hi = lo + size;
  return Shape2d({{lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())}});
}

Shape2d Circle(double r, const OpenScadFragments& fragments) { return Shape2d({OpenScadCircle(r, fragments)}); }

Shape2d Circle(double r, const Tolerance& tol) {
  CheckTolerance(tol, "Circle");
  if (!(r > 0.0) || !std::isfinite(r)) throw InvalidInput("Circle: r must be positive and finite");
  if (!(tol.chordal < r)) throw InvalidInput("Circle: the chordal tolerance must be below the radius");
  int n = 3;
  while (r * (1.0 - std::cos(kPi / n)) > tol.chordal || (tol.angle > 0.0 && 2.0 * kPi / n > tol.angle)) {
    if (++n > eps::kMaxSegments) throw InvalidInput("Circle: the tolerance asks for too many segments");
  }
  Contour2d c;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    c.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return Shape2d({c});
}

Shape2d Polygon(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& paths, const Grid2d& grid) {
  CheckGrid(grid, "Polygon");
  std::vector<Contour2d> contours;
  auto point = [&](long i) {
    if (i < 0 || std::size_t(i) >= points.size()) {
      throw InvalidInput("Polygon: path index " + std::to_string(i) + " out of range (" +
                         std::to_string(points.size()) + " points)");
    }
    return points[std::size_t(i)];
  };
  if (paths.empty()) {
    contours.push_back(points);
  } else {
    for (const auto& path : paths) {
      Contour2d c;
      for (int i : path) c.push_back(point(i));
      contours.push_back(std::move(c));
    }
  }
  return Clip(ToPaths(Shape2d(std::move(contours)), grid, "Polygon"), {}, cl::ctUnion, cl::pftEvenOdd, grid, "Polygon");
}

}  // namespace gestalt
