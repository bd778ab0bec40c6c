// Triangular Bézier patches of any degree n (the Loop scheme's regular pieces are quartic):
// S(s, t) = Σ b_ab B^n_{n-a-b,a,b}(1 - s - t, s, t), coefficient b_ab at the domain point
// (a/n, b/n), stored a = 0..n outer, b = 0..n-a inner. Evaluation and sub-triangles are de
// Casteljau's algorithm (sub-triangles by blossoming: b'_ab = blossom(q0^(n-a-b), q1^a, q2^b)).
#pragma once

#include <vector>

#include "kernel/core/vec.h"

namespace gestalt::internal {

struct TriangleBezier {
  int degree = 0;
  std::vector<Vec3> coef;  // (n + 1)(n + 2) / 2

  static int Index(int n, int a, int b) { return a * (n + 1) - a * (a - 1) / 2 + b; }
  // The point and its partial derivatives along s and t.
  void Evaluate(const Vec2& st, Vec3* point, Vec3* ds, Vec3* dt) const;
  // The patch over the triangle q0 q1 q2 of the (s, t) domain, reparametrised so that its
  // corners are (0, 0), (1, 0), (0, 1).
  TriangleBezier Sub(const Vec2& q0, const Vec2& q1, const Vec2& q2) const;
};

}  // namespace gestalt::internal
