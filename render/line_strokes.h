// How a Drawing's lines are stroked (width, colour, dashes by kind and class), shared by the
// SVG writer (io/svg_writer.h) and the raster of a drawing, so a PNG and a browser's picture of
// the SVG agree.
#pragma once

#include <string>

#include "render/drawing.h"
#include "render/image.h"

namespace gestalt {

struct LineStrokes {
  double visibleWidth = 1.0;       // stroke width of visible creases, curves (pixels)
  double outlineWidth = 1.4;       // visible silhouettes, boundaries and intersections
  double hiddenWidth = 0.6;
  std::string hiddenDash = "4 3";  // dash array of hidden lines (pixels, on off ...); empty: solid
  bool drawHidden = true;          // draw the hidden lines at all
  std::string stroke = "#000000";
  std::string hiddenStroke = "#555555";
};

// The stroke a line of `kind` and `edgeClass` gets: width in pixels, colour as written
// ("#rrggbb"), dash array ("" for solid). Visible silhouettes, boundaries and intersections are
// outlines (outlineWidth), other visible lines visibleWidth, hidden ones hiddenWidth, dashed.
struct Stroke {
  double width = 1.0;
  std::string color;
  std::string dash;
};
Stroke LineStroke(const LineStrokes& strokes, LineKind kind, EdgeClass edgeClass);

// Draws `drawing` into `image` as the SVG writer strokes it: painter's polygons first, then the
// lines in PaintOrder with LineStroke's widths, colours and dashes, round caps and joins.
// Throws InvalidInput for a stroke colour that is not #rrggbb.
void RasteriseDrawing(const Drawing& drawing, Image& image, const LineStrokes& strokes);

}  // namespace gestalt
