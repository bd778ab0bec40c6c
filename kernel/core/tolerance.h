// Tolerances: the one place where every tolerance and epsilon of gestalt is named.
//
// A Tolerance is what a caller asks of a tessellation: the largest distance between the exact
// surface and its triangles (chordal), and the largest angle between the normals of
// neighbouring facets (angle, radians). Every tessellating call takes one and reports the bound
// it achieved. The constants below are the only fixed epsilons in the code base; each says
// what it is relative to.
#pragma once

#include <numbers>

namespace gestalt {

struct Tolerance {
  double chordal = 1e-3;                  // absolute length, in model units
  double angle = std::numbers::pi / 6.0;  // radians; 0 or negative means "no angle limit"

  // A tolerance that asks only for a chordal bound.
  static Tolerance Chordal(double chordal) { return {chordal, 0.0}; }
};

// Validates a tolerance; throws InvalidInput naming the bad field.
void CheckTolerance(const Tolerance& tol, const char* where);

namespace eps {

// Chordal tolerances below this fraction of a shape's size are refused: they would ask for
// more triangles than double precision can place distinctly (segment counts beyond ~1e7).
inline constexpr double kMinRelativeChordal = 1e-12;

// Largest segment count a primitive may use around a circle; a tolerance asking for more is
// refused rather than allocating without bound.
inline constexpr int kMaxSegments = 1 << 20;

// Patch meshes pursue the angle limit in a cell only while the cell's proven chordal bound is
// above this fraction of the chordal tolerance. A smooth region of radius r reaches the angle
// limit a in cells whose bound is about a² r / 8, so every region with r >= 8 · kAngleRefineFloor
// · chordal / a² (about chordal / 2 at 30°) meets it; a normal that still turns by more than a
// across a cell that close to its triangles is a singular point of the surface (a fold, a
// corner with parallel tangents), where no refinement meets the limit (angleError reports it).
inline constexpr double kAngleRefineFloor = 1.0 / 64.0;

// Two patches meet in a crease (a feature edge, not a tessellation error) where their exact
// normals at a common point differ by more than this angle (radians). Smooth (G1) seams agree to
// rounding: the teapot's 60 shared edges to below 1e-12.
inline constexpr double kCreaseAngle = 1e-4;

// Relative tolerance (to the bbox diagonal) used when asserting floating-point geometry in tests
// and in validations that compare constructed coordinates.
inline constexpr double kRelative = 1e-12;

// Hausdorff distance: relative rounding allowance subtracted from the lower and added to the
// upper bound (times the largest absolute coordinate or the bbox diagonal of both meshes,
// whichever is larger); a requested error below 4x the allowance is raised to it.
inline constexpr double kHausdorffRoundoff = 1e-13;

// Arc length: the smallest relative tolerance accepted; below it the two-level error estimate
// is rounding noise (about 20 ulps of each interval's value) and the halving would never stop.
inline constexpr double kMinArcLengthRelativeTolerance = 1e-14;

}  // namespace eps
}  // namespace gestalt
