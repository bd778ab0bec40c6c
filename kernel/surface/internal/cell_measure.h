// The measure of one cell of a patch mesh: its proven chordal bound (the argument is in
// kernel/surface/patch_mesh.h), how the error splits between the two directions, and the change
// of the exact normal between its corners (what the angle limit refines on).
#pragma once

#include "kernel/core/vec.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt::internal {

struct CellMeasure {
  double bound = 0.0;   // proven parameter-wise distance of the cell from its two triangles
  double flatU = 0.0;   // deviation of the control net from chords along u
  double flatV = 0.0;
  double angleU = 0.0;  // angle between the exact corner normals along u / v
  double angleV = 0.0;
};

// The cell is the whole of `cell` (a sub-patch). Corners closer than `slack` count as equal (a
// pole). With wantAngle the corner normals are the exact ones: the net's corner legs where
// both are longer than `slack` and not parallel, else the surface's limit normal (a corner on a
// collapsed edge, where a leg is zero up to rounding and its direction is noise).
CellMeasure MeasureCell(const BezierSurface& cell, bool wantAngle, double slack);

// Bound on max over (u, v) of |S(u, v) − L(u, v)|, L the bilinear interpolant of the given
// corner points (corner[i][j] at (u, v) = (i, j)); with the cell's own corners this is the first
// term of the patch-mesh bound (kernel/surface/patch_mesh.h).
double DeviationFromBilinear(const BezierSurface& cell, const Vec3 (&corner)[2][2]);

// Angle (radians, in [0, π]) between two vectors; 0 if either is zero.
double AngleBetween(const Vec3& a, const Vec3& b);

}  // namespace gestalt::internal
