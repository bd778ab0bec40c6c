// Shape2d: planar regions (polygons with holes), 2D booleans and offsets, and the OpenSCAD 2D
// primitives square, circle and polygon.
//
// A Shape2d is a set of closed contours under the non-zero winding rule: outer boundaries
// counter-clockwise, holes clockwise, as Clipper returns them. Booleans and offsets run in
// Clipper (libpolyclipping) on integers: every coordinate is multiplied by `Grid2d::scale`,
// truncated toward zero (as OpenSCAD 2021.01 converts to ClipperLib::IntPoint), operated on
// exactly, and divided back. The default scale is OpenSCAD 2021.01's CLIPPER_SCALE, 2^16 (a
// resolution of 1.53e-5 units), so results land on the same grid points as OpenSCAD's and a
// .csg file gives the same vertices; pass a finer grid (up to 2^40 for coordinates below
// ~4e6) where that resolution is too coarse. Clipper's integer arithmetic is exact, so the
// only error is the one truncation per input vertex (less than a grid step per coordinate);
// its results are simple polygons (StrictlySimple). Primitives (Square, Circle, Polygon) are
// not snapped: their vertices are the exact doubles OpenSCAD makes.
#pragma once

#include <vector>

#include "kernel/core/bbox.h"
#include "kernel/core/tolerance.h"
#include "kernel/core/vec.h"
#include "kernel/mesh/openscad_primitives.h"

namespace gestalt {

// One closed polyline (the last vertex joins the first).
using Contour2d = std::vector<Vec2>;

// The fixed-point grid of the 2D booleans: coordinates are multiplied by `scale` and truncated
// toward zero.
struct Grid2d {
  double scale = 65536.0;  // 2^16, OpenSCAD 2021.01's CLIPPER_SCALE
};

// A 2D affine map x -> linear * x + translation.
struct Affine2d {
  Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
  Vec2 translation = Vec2::Zero();
};

class Shape2d {
 public:
  Shape2d() = default;  // the empty shape
  // Contours as given (non-zero winding is how they are read by the booleans).
  explicit Shape2d(std::vector<Contour2d> contours) : contours_(std::move(contours)) {}

  const std::vector<Contour2d>& Contours() const { return contours_; }
  bool Empty() const { return contours_.empty(); }
  std::size_t VertexCount() const;
  // Signed area: the sum of the contours' shoelace areas (holes count negative).
  double Area() const;
  // Bounds in x and y (z = 0); empty box for the empty shape.
  BBox Bounds() const;

  // Every vertex mapped by `t`; a mirror (negative determinant) also reverses every contour,
  // so outer boundaries stay counter-clockwise. Not snapped.
  Shape2d Transformed(const Affine2d& t) const;
  // The region under the non-zero rule as simple contours on the grid (outer CCW, holes CW).
  Shape2d Normalized(const Grid2d& grid = {}) const;

 private:
  std::vector<Contour2d> contours_;
};

// Regularized 2D booleans (non-zero fill of both operands), results snapped to the grid.
// Throws InvalidInput for non-finite coordinates or ones beyond the grid's range.
Shape2d Union(const Shape2d& a, const Shape2d& b, const Grid2d& grid = {});
Shape2d Difference(const Shape2d& a, const Shape2d& b, const Grid2d& grid = {});
Shape2d Intersection(const Shape2d& a, const Shape2d& b, const Grid2d& grid = {});
Shape2d UnionAll(const std::vector<Shape2d>& shapes, const Grid2d& grid = {});

// OpenSCAD's offset(). Round: offset(r) with arcs of OpenScadFragmentCount(|r|) segments per
// full turn (Clipper's jtRound with arc tolerance |r| (1 - cos(180 / n)), as OpenSCAD sets it).
// Delta: offset(delta) with mitred corners (miter limit 10^6, as OpenSCAD) or, with chamfer,
// corners cut square at distance |delta| from the vertex (jtSquare). Negative values shrink.
struct OffsetOptions {
  enum class Kind { kRound, kDelta };
  Kind kind = Kind::kDelta;
  double amount = 0.0;  // r or delta
  bool chamfer = false; // delta only
  OpenScadFragments fragments = {};  // round only
  double chordal = 0.0;              // round only: > 0 overrides fragments (arc tolerance)
};
Shape2d Offset(const Shape2d& shape, const OffsetOptions& options, const Grid2d& grid = {});

// The outline of an open polyline stroked `width` wide, as OpenSCAD 2021.01's SVG import
// strokes lines, polylines and open paths (libsvg's offset_path): the points multiplied by
// `scale` and truncated to integers, offset by width / 2 with mitred joins (Clipper's miter
// limit 2) and butt, round or square ends, divided back. Not snapped to a Grid2d; the contours
// are Clipper's (outer counter-clockwise). Empty for fewer than 2 points or a width <= 0.
enum class LineCap { kButt, kRound, kSquare };
Shape2d StrokePolyline(const std::vector<Vec2>& line, double width, LineCap cap, double scale = 10000.0);

// The convex hull of all vertices (one counter-clockwise contour; empty when they span no area).
Shape2d ConvexHull2d(const Shape2d& shape);
// Minkowski sum of two shapes whose regions are convex: hull of the pairwise vertex sums.
Shape2d MinkowskiConvex2d(const Shape2d& a, const Shape2d& b);
// Minkowski sum of any two shapes, as OpenSCAD 2021.01 computes it: the union (non-zero) of
// Clipper's convolution of every outline of `a` with every outline of `b`, and of each
// operand moved by the first vertex of every outer outline of the other (which fills the
// inside). Both operands are snapped to the grid first.
Shape2d Minkowski2d(const Shape2d& a, const Shape2d& b, const Grid2d& grid = {});

// square(size, center): [0, size] or centred. Throws InvalidInput for a non-positive size.
Shape2d Square(const Vec2& size, bool center = false);
// circle(r) with OpenSCAD's fragment rule and vertex placement (OpenScadCircle).
Shape2d Circle(double r, const OpenScadFragments& fragments = {});
// circle(r) with the fewest segments whose chord deviates at most tol.chordal from the circle;
// vertex 0 at angle 0.
Shape2d Circle(double r, const Tolerance& tol);
// polygon(points, paths): each path (indices into points; all points in order when paths is
// empty) is a contour; the region is their even-odd fill, as OpenSCAD sanitizes it (so a
// path inside another is a hole whatever its orientation). Snapped to the grid. Throws
// InvalidInput for an index out of range or a non-finite point.
Shape2d Polygon(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& paths = {},
                const Grid2d& grid = {});

}  // namespace gestalt
