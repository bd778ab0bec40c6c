// SVG drawings as 2D shapes, for OpenSCAD's import() of .svg (2021.01's libsvg and import_svg).
//
// Read: path (M L H V C S Q T A Z, absolute and relative; Bezier pieces as 20 chords, arcs as
// floor(|sweep| * 10 / pi) + 4), rect (rx / ry corners as arcs), circle and ellipse (40 points),
// line, polyline, polygon; transforms (matrix, translate, scale, rotate about a point, skewX,
// skewY) of every element between a shape and the root (not the root's own). Lines, polylines
// and open paths (ends further apart than 0.1) are stroked: stroke-width (attribute, else
// style; below 0.01: 1) with square, butt or round caps (StrokePolyline). Skipped: <defs>,
// text, images, <use> and every other element (their children are read), fill, fill-rule and
// stroke colours: each shape is the even-odd fill of its contours, shapes are united.
// Units as 2021.01: the root's width and height in mm, cm, in, pt (1/72 in), pc, px (1/96 in)
// or without unit (1/dpi in); with a viewBox the drawing is scaled to them (preserveAspectRatio
// align and meet / slice; a missing width or height is the viewBox's at `dpi`). y is flipped:
// y = scale * (-viewBox.y - y) + height (OpenSCAD 2021.01 adds the viewBox's y where the
// standard subtracts it); with `center` the drawing's box is centred on the origin instead.
// The region lands on the 2^-16 grid.
#pragma once

#include <functional>
#include <string>

#include "kernel/shape2d/shape2d.h"

namespace gestalt {

struct SvgImportOptions {
  double dpi = 72.0;  // OpenSCAD's import(dpi): the size of a unitless length, per inch
  bool center = false;
};

// Throws Error when the file cannot be read, ParseError (file:line:column) for XML that is not
// well formed. Numbers SVG does not parse are read as 0, as libsvg reads them.
Shape2d ReadSvg(const std::string& path, const SvgImportOptions& options, const std::function<void(const std::string&)>& warn);

}  // namespace gestalt
