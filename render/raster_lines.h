// Lines and polygons into an Image: anti-aliased, with width and dash patterns (lecture 3.4).
//
// A stroke of width d is the rectangle around the segment (3.4.1, approach 1; round caps make
// it the "circular brush"). Each pixel gets its coverage by that rectangle, computed separably
// across and along the segment with the pixel's extent in those directions (exact for
// axis-parallel strokes; at other slopes the ink still equals length x width). Dashes follow 3.4.2, approach 2: the length and
// place of each dash is computed along the polyline (the pattern runs on across vertices) and
// each dash is drawn as its own stroke, so dash lengths do not depend on the slope.
#pragma once

#include <vector>

#include "kernel/core/vec.h"
#include "render/image.h"

namespace gestalt {

// How a line is drawn. Lengths in pixels.
struct LineStyle {
  Color color = {0, 0, 0, 1};
  double width = 1.0;
  std::vector<double> dashes = {};  // on, off, on, off, ... lengths; empty = solid
  double dashOffset = 0;       // how far into the pattern the line starts
  bool roundCaps = false;      // round caps and joins (the circular brush); else butt caps
  bool antialias = true;       // false: a pixel is covered when its centre is inside the stroke
};

// Draws the segment a-b (pixel coordinates, x right, y down; pixel (i, j) centred at
// (i + 0.5, j + 0.5)). Parts outside the image are skipped.
void DrawLine(Image& image, const Vec2& a, const Vec2& b, const LineStyle& style);
// Draws a polyline; each pixel is blended once per polyline with its largest coverage, so
// joins and dash ends do not darken. `closed` adds the segment from the last point to the first.
void DrawPolyline(Image& image, const std::vector<Vec2>& points, const LineStyle& style, bool closed = false);
// The dashes of a polyline as separate polylines (3.4.2 approach 2), in drawing order.
std::vector<std::vector<Vec2>> SplitDashes(const std::vector<Vec2>& points, const std::vector<double>& dashes,
                                           double offset);
// Fills a polygon (even-odd rule, several rings allowed, no anti-aliasing) sampling pixel
// centres with half-open rules (a centre on an edge belongs to the polygon right of / below
// it), so polygons that share an edge cover each pixel exactly once (3.3.2).
void FillPolygon(Image& image, const std::vector<std::vector<Vec2>>& rings, const Color& color);

}  // namespace gestalt
