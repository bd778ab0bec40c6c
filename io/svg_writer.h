// SVG output of a Drawing (render/drawing.h), coordinates in the viewport's pixels, and the
// strokes lines get (shared with the PNG of a drawing, io/render_file.cpp, so both look alike).
//
// Structure, so users can restyle with CSS and tools can read the classes:
//   <svg width height viewBox="0 0 W H">
//     <g class="faces">  painter's polygons, back to front, <polygon class="object-<i>" fill>
//     <g class="object" id="object-<i>">   one group per object
//       <g class="hidden">  <path class="hidden silhouette|crease|boundary|intersection|curve">
//       <g class="visible"> <path class="visible ...">
// Each path holds all polylines of its object, kind and class as subpaths. Hidden lines are
// dashed with stroke-dasharray by default (lecture 3.4.2, approach 2: the viewer places the
// dashes along the length, so their size does not depend on the slope).
#pragma once

#include <string>

#include "render/drawing.h"

namespace gestalt {

struct SvgOptions {
  double visibleWidth = 1.0;      // stroke width of visible creases, curves (pixels)
  double outlineWidth = 1.4;      // visible silhouettes, boundaries and intersections
  double hiddenWidth = 0.6;
  std::string hiddenDash = "4 3";  // stroke-dasharray of hidden lines; empty: solid
  bool drawHidden = true;          // write the hidden lines at all
  std::string stroke = "#000000";
  std::string hiddenStroke = "#555555";
  std::string background;          // fill of a full-size rectangle; empty: transparent
  // Painter's polygons get a hairline in their own colour so neighbours leave no seam.
  double polygonSeamWidth = 0.5;
  int decimals = 2;                // digits after the point; trailing zeros dropped
};

// The stroke a line of `kind` and `edgeClass` gets: width in pixels, colour as written
// ("#rrggbb"), dash array ("" for solid). Visible silhouettes, boundaries and intersections are
// outlines (outlineWidth), other visible lines visibleWidth, hidden ones hiddenWidth, dashed.
struct Stroke {
  double width = 1.0;
  std::string color;
  std::string dash;
};
Stroke LineStroke(const SvgOptions& options, LineKind kind, EdgeClass edgeClass);

// The SVG document as text. Throws InvalidInput for a drawing without a positive size.
std::string SvgString(const Drawing& drawing, const SvgOptions& options = {});

// Writes the document to `path`; throws Error naming the file when it cannot be written.
void WriteSvg(const std::string& path, const Drawing& drawing, const SvgOptions& options = {});

}  // namespace gestalt
