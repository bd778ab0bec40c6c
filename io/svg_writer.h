// SVG output of a Drawing (render/drawing.h), coordinates in the viewport's pixels, the lines
// stroked as render/line_strokes.h says (so the PNG of a drawing looks alike).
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
#include "render/line_strokes.h"

namespace gestalt {

// The line strokes (render/line_strokes.h: widths, colours, dashes, whether hidden lines are
// drawn) and what only the SVG has.
struct SvgOptions : LineStrokes {
  std::string background;          // fill of a full-size rectangle; empty: transparent
  // Painter's polygons get a hairline in their own colour so neighbours leave no seam.
  double polygonSeamWidth = 0.5;
  int decimals = 2;                // digits after the point; trailing zeros dropped
};

// The SVG document as text. Throws InvalidInput for a drawing without a positive size.
std::string SvgString(const Drawing& drawing, const SvgOptions& options = {});

// Writes the document to `path`; throws Error naming the file when it cannot be written.
void WriteSvg(const std::string& path, const Drawing& drawing, const SvgOptions& options = {});

}  // namespace gestalt
