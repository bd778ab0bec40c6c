// Minkowski sums of non-convex solids against analytic volumes (orthogonal shapes, whose sums
// are unions of boxes).
#include "kernel/ops/minkowski.h"

#include <gtest/gtest.h>

#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

CsgTree BoxAt(const Vec3& lo, const Vec3& hi) { return CsgTree::Leaf(Solid(Box(hi - lo, false)), Transform::Translate(lo)); }

// An L in xy, extruded over z in [0, h]: [0, a] x [0, b] minus [c, a] x [d, b], as one
// non-convex leaf (a difference, evaluated), so the boundary decomposition is exercised.
CsgTree LeafL(double a, double b, double c, double d, double h) {
  const Solid s = CsgTree::Difference(BoxAt({0, 0, 0}, {a, b, h}), {BoxAt({c, d, -1}, {a + 1, b + 1, h + 1})}).Evaluate();
  return CsgTree::Leaf(s);
}

void ExpectSolid(const Solid& s, double volume) {
  EXPECT_TRUE(Validate(s.ToMesh()).ValidSolid());
  EXPECT_NEAR(s.Volume(), volume, 1e-9 * volume);
}

TEST(MinkowskiTest, ConvexOperands) {
  // Given two boxes: the box of the summed sizes
  ExpectSolid(Minkowski({BoxAt({0, 0, 0}, {1, 2, 3}), BoxAt({-1, -1, -1}, {1, 1, 1})}), 3 * 4 * 5);
}

TEST(MinkowskiTest, ConcaveLWithABox) {
  // L = [0,10]x[0,8] minus [2,10]x[2,8], height 3, plus the cube [-0.5, 0.5]^3: the L grown by
  // 0.5 on every side: ([-0.5,10.5]x[-0.5,2.5] u [-0.5,2.5]x[-0.5,8.5]) x [-0.5, 3.5]
  ExpectSolid(Minkowski({LeafL(10, 8, 2, 2, 3), BoxAt({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5})}), (11 * 3 + 3 * 9 - 3 * 3) * 4);
  // the same L given as a union of two boxes (pieces taken from the tree)
  ExpectSolid(Minkowski({BoxAt({0, 0, 0}, {10, 2, 3}) + BoxAt({0, 0, 0}, {2, 8, 3}), BoxAt({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5})}),
              (11 * 3 + 3 * 9 - 3 * 3) * 4);
}

TEST(MinkowskiTest, BothNonConvex) {
  // A = [0,4]^2 minus [2,4]^2 and B = [0,1]^2 minus [0.5,1]^2, both of height 1: the union of
  // the four box sums, a staircase of area 2.5*5 + 0.5*4.5 + 1.5*3 + 0.5*2.5 = 20.5, height 2
  ExpectSolid(Minkowski({LeafL(4, 4, 2, 2, 1), LeafL(1, 1, 0.5, 0.5, 1)}), 20.5 * 2);
}

TEST(MinkowskiTest, TwoShellsAndEmptyOperands) {
  // A box cut in two by a slab (one leaf, two shells) plus a small box: each half grows
  const Solid halves = CsgTree::Difference(BoxAt({0, 0, 0}, {4, 1, 1}), {BoxAt({1, -1, -1}, {3, 2, 2})}).Evaluate();
  // halves [0,1] and [3,4] in x; plus [0,0.5]^3 -> [0,1.5] and [3,4.5] x [0,1.5]^2, disjoint
  ExpectSolid(Minkowski({CsgTree::Leaf(halves), BoxAt({0, 0, 0}, {0.5, 0.5, 0.5})}), 2 * 1.5 * 1.5 * 1.5);
  // an empty operand is left out; a single operand is itself
  ExpectSolid(Minkowski({CsgTree(), BoxAt({0, 0, 0}, {1, 1, 2})}), 2.0);
  EXPECT_TRUE(Minkowski({}).Empty());
}

}  // namespace
}  // namespace gestalt
