// OpenSCAD-compatible tessellation: the same parameters give, vertex for vertex, the mesh
// OpenSCAD 2021.01 makes (its `get_fragments_from_r` rule and vertex placement, including its
// exact sin/cos at multiples of 30 and 90 degrees). The CSG issue compares against OpenSCAD
// with these.
#pragma once

#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// OpenSCAD's special variables. fn > 0 fixes the count (max(floor(fn), 3)); otherwise the
// count is ceil(max(min(360 / fa, 2 pi r / fs), 5)), fa and fs first raised to at least 0.01
// as OpenSCAD does (with a warning there); r below 2^-20 gives 3.
struct OpenScadFragments {
  double fn = 0.0;
  double fa = 12.0;
  double fs = 2.0;
};

// OpenSCAD's sin_degrees / cos_degrees: the angle folded into [0, 90], exact at 0, 30, 45,
// 60 and 90 degrees, so quarter and twelfth points of circles land exactly.
double OpenScadSinDegrees(double degrees);
double OpenScadCosDegrees(double degrees);

// The number of segments OpenSCAD uses for a circle of radius r. Throws InvalidInput for
// non-finite values, fa or fs <= 0 when fn is 0, or a count above eps::kMaxSegments.
int OpenScadFragmentCount(double r, const OpenScadFragments& f);

// circle(r): the polygon's vertices, counter-clockwise from (r, 0). Throws InvalidInput for
// r <= 0 or not finite (OpenSCAD makes nothing there).
std::vector<Vec2> OpenScadCircle(double r, const OpenScadFragments& f);

// sphere(r): (n + 1) / 2 rings of n vertices at polar angles 180 (i + 0.5) / rings, no vertex
// at the poles; caps are fans. Throws InvalidInput for r <= 0 or not finite.
Mesh OpenScadSphere(double r, const OpenScadFragments& f);

// cylinder(h, r1, r2, center): r1 at the bottom, r2 at the top (either may be 0: one apex
// vertex). Throws InvalidInput for h <= 0, a negative or non-finite radius, or both radii 0.
Mesh OpenScadCylinder(double h, double r1, double r2, bool center, const OpenScadFragments& f);

}  // namespace gestalt
