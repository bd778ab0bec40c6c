// Extrusions of 2D shapes into Solids: OpenSCAD's linear_extrude and rotate_extrude.
//
// Both follow OpenSCAD 2021.01 (vertex for vertex with the fragment rules below, checked
// against the real program by tests/conformance/) and return closed, outward-oriented,
// 2-manifold Solids; vertices at one position (a profile touching the axis, a top scaled to a
// point) are welded and the triangles that collapse dropped. Caps are constrained Delaunay
// triangulations of the region; a top scaled to a segment (a scale of 0 in x or y) has none,
// and wall triangles that meet there in both orientations cancel. A shape that cannot give a
// valid solid (contours that touch in a point, a segment top whose two sides' vertices do not
// match, as for a shape not symmetric about it) throws GeometryError from Solid.
#pragma once

#include "kernel/csg/solid.h"
#include "kernel/shape2d/shape2d.h"

namespace gestalt {

// linear_extrude(height, center, twist, slices, scale). The shape at z = 0 (or -height / 2)
// rises to z = height, turning by -twist degrees (clockwise seen from +z for positive twist)
// and scaling by `scale` linearly along the way, in `slices` equal steps.
struct LinearExtrudeOptions {
  double height = 1.0;
  bool center = false;
  double twist = 0.0;            // degrees
  int slices = 0;                // 0: LinearExtrudeSlices' rule
  Vec2 scale = Vec2(1.0, 1.0);   // of the top relative to the bottom; >= 0
  OpenScadFragments fragments = {};
  // > 0: choose slices so that no vertex path (a helix) deviates more than this from its
  // chords, instead of $fn / $fa / $fs. Ignored when slices > 0.
  double chordal = 0.0;
};

// The slice count linear_extrude uses when none is given (OpenSCAD 2021.01, calc.cc):
// no twist and uniform scale: 1. Twist, scale 1: max(ceil(|twist| / 120), 1) at least, $fn > 0:
// ceil(|twist| / 360 * $fn), else min(ceil(|twist| / $fa), ceil(helix length / $fs)) with the
// helix of the farthest vertex. Twist and uniform scale: the same with the conical spiral's
// length. Non-uniform scale: also at least $fn, or the longest vertex path / $fs.
int LinearExtrudeSlices(const Shape2d& shape, const LinearExtrudeOptions& options);

// Throws InvalidInput for height <= 0, a negative or non-finite scale or twist, slices < 0.
// The empty shape gives the empty solid.
Solid LinearExtrude(const Shape2d& shape, const LinearExtrudeOptions& options);

// rotate_extrude(angle): the shape in the (x, z) half-plane x >= 0 (or x <= 0) swept about the
// z axis by `angle` degrees (counter-clockwise seen from +z, starting on +x; a full turn starts
// on -x, as OpenSCAD does for compatibility). Fragments: max(floor(n * |angle| / 360), 1) with n
// = OpenScadFragmentCount(max |x|), ring j at OpenSCAD's degree-exact angle.
struct RotateExtrudeOptions {
  double angle = 360.0;  // degrees, in [-360, 360], not 0
  OpenScadFragments fragments = {};
  double chordal = 0.0;  // > 0: the fewest fragments whose chords deviate at most this
};

int RotateExtrudeFragments(const Shape2d& shape, const RotateExtrudeOptions& options);

// Throws InvalidInput when the profile has points on both sides of the axis ("crosses the
// axis"), for a zero or out-of-range angle; the empty shape gives the empty solid.
Solid RotateExtrude(const Shape2d& shape, const RotateExtrudeOptions& options);

}  // namespace gestalt
