// Drawing: the vector result of the renderer (hidden-line removal, painter's algorithm, the
// height-field silhouette algorithm), written by io/svg_writer.h.
//
// Plain data in viewport pixels (x right, y down, origin at the top-left corner; the viewport
// is width x height pixels as the Camera's Viewport). Lines are polylines, each with a kind
// (visible or hidden), a class (why the line is drawn) and the object it belongs to. Filled
// polygons come from the painter's algorithm: their order in `polygons` is the visibility
// (draw first to last, back to front).
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/core/vec.h"
#include "render/image.h"  // Color, the one colour type of the renderer

namespace gestalt {

// Whether a line is seen or covered by some surface.
enum class LineKind : std::uint8_t { kVisible, kHidden };

// Why a line is drawn.
enum class EdgeClass : std::uint8_t {
  kSilhouette,    // contour: between a front-facing and a back-facing triangle (6.2.2)
  kCrease,        // dihedral angle above the crease threshold (a feature edge)
  kBoundary,      // edge of exactly one triangle (an open mesh's border)
  kIntersection,  // where two objects' surfaces cross
  kCurve,         // a curve of a height field (6.3.2) or any other drawn curve
};

// "visible" / "hidden"; the SVG class names.
inline const char* Name(LineKind kind) { return kind == LineKind::kVisible ? "visible" : "hidden"; }

// "silhouette", "crease", "boundary", "intersection", "curve"; the SVG class names.
inline const char* Name(EdgeClass c) {
  switch (c) {
    case EdgeClass::kSilhouette: return "silhouette";
    case EdgeClass::kCrease: return "crease";
    case EdgeClass::kBoundary: return "boundary";
    case EdgeClass::kIntersection: return "intersection";
    case EdgeClass::kCurve: return "curve";
  }
  return "curve";
}

// An open polyline of at least two points (pixels).
struct Polyline {
  std::vector<Vec2> points;
  LineKind kind = LineKind::kVisible;
  EdgeClass edgeClass = EdgeClass::kCrease;
  std::uint32_t object = 0;  // index into Drawing::objects
};

// A filled, flat-shaded convex polygon (pixels, at least three points).
struct FilledPolygon {
  std::vector<Vec2> points;
  Color fill;
  std::uint32_t object = 0;      // index into Drawing::objects
  std::uint32_t sourceFace = 0;  // the triangle of the object's mesh it was cut from
};

struct Drawing {
  int width = 0;   // viewport, pixels
  int height = 0;
  std::vector<std::string> objects;     // one name per object (may be empty strings)
  std::vector<Polyline> lines;          // any order
  std::vector<FilledPolygon> polygons;  // back to front
};

// The order lines are drawn in (SVG groups, PNG strokes): by object, hidden below visible,
// then by class. Lines with the same key keep their drawing order.
inline std::tuple<std::uint32_t, int, int> PaintOrder(const Polyline& line) {
  return {line.object, line.kind == LineKind::kHidden ? 0 : 1, static_cast<int>(line.edgeClass)};
}

// Sum of the lengths (pixels) of the lines of one kind.
inline double TotalLength(const Drawing& d, LineKind kind) {
  double sum = 0.0;
  for (const Polyline& line : d.lines) {
    if (line.kind != kind) continue;
    for (std::size_t i = 1; i < line.points.size(); ++i) sum += (line.points[i] - line.points[i - 1]).norm();
  }
  return sum;
}

}  // namespace gestalt
