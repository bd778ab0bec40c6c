// The 3D turtle that interprets an L-system word (lecture 8.3.2, remark 8.7.3; the command set
// of Prusinkiewicz and Lindenmayer, "The Algorithmic Beauty of Plants", 1990, 1.5).
//
// State: position and a right-handed frame H (heading), L (left), U (up), H x L = U.
//   F G  move forward by the step, drawing a segment     f  move forward without drawing
//   + -  turn left / right: rotate by ±angle about U     & ^  pitch down / up: about L
//   \ /  roll left / right: about H                      |  turn around (180° about U)
//   [ ]  push / pop the state; inside k brackets the step is step · stepScale^k and the
//        width width · widthScale^k (remark 8.7.4: later branches shorter and thinner)
// A command followed by a parenthesised number takes it as its own value (the lecture's "angles
// and branch lengths stored in the derivation strings"): F(2.5) G(2.5) f(2.5) move by 2.5 (no
// depth scaling), +(30) & (30) ... turn by 30 degrees. Every other symbol is ignored (the
// grammar's non-terminals), a '(' after one too. Rotations are positive about
// the named axis (right-hand rule); an angle that is a multiple of 90° rotates exactly (its
// sine and cosine are 0 and ±1, not cos(pi/2) ~ 6e-17), so a 90° curve's points are exact.
#pragma once

#include <string_view>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/core/vec.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {

struct TurtleOptions {
  double angleDeg = 90.0;               // turn angle, degrees
  double step = 1.0;                    // forward step at depth 0 (> 0)
  double width = 0.1;                   // branch diameter at depth 0 (> 0; tubes only)
  double stepScale = 1.0;               // step factor per bracket depth (> 0)
  double widthScale = 1.0;              // width factor per bracket depth (> 0)
  Vec3 start = Vec3::Zero();
  Vec3 heading = Vec3::UnitX();         // H at the start
  Vec3 up = Vec3::UnitZ();              // U at the start (made perpendicular to H)
};

struct TurtleSegment {
  Vec3 start, end;
  Vec3 left, up;  // the turtle's L and U while drawing it (the tube's ring plane)
  double width = 0.0;
  int depth = 0;  // bracket depth
};

struct TurtlePath {
  // Connected runs of drawn segments, each a polyline of at least two points: a run ends at
  // an `f`, a '[' or a ']' (the branch or the parent continues as a new polyline).
  std::vector<std::vector<Vec3>> polylines;
  std::vector<TurtleSegment> segments;  // every F / G, in word order
};

// Interprets `word`. Throws InvalidInput for bad options (naming the field), for unbalanced
// brackets and for a malformed or non-positive step argument (naming the position).
TurtlePath InterpretTurtle(std::string_view word, const TurtleOptions& options = {});

// The segments as tubes: per segment a closed prism of radius width / 2 with the smallest
// number n of sides whose sag r (1 - cos(pi / n)) is at most tol.chordal (and 2 pi / n at most
// tol.angle when that is positive), ring vertex 0 along the segment's L. Each prism is a
// closed, outward 2-manifold; prisms of neighbouring segments overlap at the joints (the mesh
// is for drawing; a union through CSG makes one solid). chordalError is the largest sag (the
// tube's roundness bound), angleError the largest 2 pi / n. faceIds: 0 sides, 1 caps.
// Throws InvalidInput when the tubes would exceed kMaxPrimitiveTriangles.
Tessellated TurtleTubes(const TurtlePath& path, const Tolerance& tol);

}  // namespace gestalt
