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

#include <cstdint>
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

// One placed copy of a geometry (a leaf, a blossom): its frame x = H, y = L, z = U scaled by
// `scale`, origin at the turtle's position.
struct TurtleInstance {
  std::uint32_t geometry = 0;  // index into the geometries given to InstanceMesh
  Vec3 position, heading, left, up;
  double scale = 1.0;
};

// The turtle's state machine, for interpreting a word symbol by symbol (InterpretTurtle, the
// tables of lsystem_interpretation.h, a Python callable per symbol). Angles in degrees; a
// multiple of 90 rotates exactly.
class Turtle {
 public:
  // Throws InvalidInput for bad options (naming the field).
  explicit Turtle(const TurtleOptions& options);

  void Forward(double length);   // draw a segment (length > 0, else InvalidInput)
  void Move(double length);      // move without drawing (ends the current polyline)
  void Turn(double degrees);     // about U: + turns H toward L (the '+' command)
  void Pitch(double degrees);    // about L: + turns H toward -U (the '&' command)
  void Roll(double degrees);     // about H: + turns L toward U (the '\' command)
  void TurnAround();             // 180 degrees about U ('|')
  void Push();                   // save the state; step and width scale by the options' factors
  void Pop();                    // restore the last saved state (InvalidInput when none)
  void SetWidth(double width);   // > 0
  void Instance(std::uint32_t geometry, double scale = 1.0);  // place a copy here (scale > 0)

  const Vec3& Position() const { return s_.pos; }
  const Vec3& Heading() const { return s_.h; }
  const Vec3& Left() const { return s_.l; }
  const Vec3& Up() const { return s_.u; }
  double Step() const { return s_.step; }
  double Width() const { return s_.width; }
  double AngleDeg() const { return options_.angleDeg; }
  int Depth() const { return static_cast<int>(stack_.size()); }

  // What was drawn so far, moved out (the turtle starts a new, empty path); ends the current
  // polyline.
  TurtlePath TakePath();
  const std::vector<TurtleInstance>& Instances() const { return instances_; }

 private:
  struct State {
    Vec3 pos, h, l, u;
    double step = 1.0, width = 1.0;
  };
  void Flush();
  TurtleOptions options_;
  State s_;
  std::vector<State> stack_;
  TurtlePath path_;
  std::vector<Vec3> run_;
  std::vector<TurtleInstance> instances_;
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
