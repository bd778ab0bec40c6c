// Minkowski sums of solids of any shape (OpenSCAD's minkowski()).
//
// Each operand is split into pieces: the operands of a union (recursively), and each piece
// that is not convex is taken by its boundary. For a piece P that is not convex and any
// connected set Q, P + Q = (boundary(P) + Q) u (P + q0) with q0 any point of Q: a point
// p = a + b of the sum either has all of p - Q inside P (then p is in P + q0) or p - Q,
// connected, meets the boundary of P. The boundary is a union of planar convex polygons (its
// triangles merged greedily with coplanar neighbours), and convex polygon + convex set = the
// hull of their vertex sums. So
//   convex P, convex Q:        hull(P + Q)
//   non-convex P, convex Q:    u_f hull(f + Q)  u  (P + q0)       (f: faces of P)
//   both non-convex:           u_f u_g hull(f + g)  u  (P + one vertex of each shell of Q)
//                                                    u  (Q + one vertex of each shell of P)
// and the result is the union of the pairwise sums of the pieces (balanced, as CsgTree
// unions are). Equal, as a set, to OpenSCAD's convex decomposition followed by pairwise
// hulls; the union's vertices are the hulls' exact intersections.
#pragma once

#include <vector>

#include "kernel/csg/csg_tree.h"

namespace gestalt {

struct MinkowskiOptions {
  CsgEvaluateOptions evaluate = {};
  // A piece whose hull's volume exceeds its own by at most this (relative) is convex.
  double convexity = 1e-9;
};

// The Minkowski sum of the operands (in order; the empty tree is skipped: OpenSCAD leaves
// empty children out). No operand: the empty solid.
Solid Minkowski(const std::vector<CsgTree>& operands, const MinkowskiOptions& options = {});

}  // namespace gestalt
