// DXF drawings as 2D shapes, for OpenSCAD's import() of .dxf (2021.01's DxfData).
//
// Read: LINE, LWPOLYLINE and POLYLINE (closed by flag 1; bulges are straight), CIRCLE and ARC
// (OpenSCAD's fragment count, vertices at its angles in radians), and INSERT of a BLOCK (its
// lines scaled by codes 41/42, rotated by 50, moved to the insertion point), in the ENTITIES
// section, of the given layer (all layers when empty). Coordinates are (value - origin) *
// scale; every end point is then snapped to the 2^-10 grid (OpenSCAD's GRID_COARSE), to an occupied neighbouring cell
// when its own is empty (OpenSCAD's Grid2d::align), which joins ends that nearly meet.
// The lines are joined into paths as OpenSCAD joins them (open ones first, from an end no
// other line meets, then closed ones); an open path is closed by joining its ends, as OpenSCAD
// does; the region is the paths' even-odd fill (OpenSCAD sanitizes it so).
// Other entities (ELLIPSE, SPLINE, TEXT, DIMENSION, ...) are skipped, each kind with one warning.
#pragma once

#include <functional>
#include <string>

#include "kernel/mesh/openscad_primitives.h"
#include "kernel/shape2d/shape2d.h"

namespace gestalt {

struct DxfOptions {
  std::string layer;               // empty: every layer
  Vec2 origin = Vec2::Zero();
  double scale = 1.0;
  OpenScadFragments fragments = {};
};

// Throws Error when the file cannot be read, ParseError (file:line) for a group code or value
// that is not a number where one is needed.
Shape2d ReadDxf(const std::string& path, const DxfOptions& options, const std::function<void(const std::string&)>& warn);

}  // namespace gestalt
