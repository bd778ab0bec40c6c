// projection(): cuts and shadows of solids against exact areas.
#include "kernel/shape2d/projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace {

Solid BoxAt(const Vec3& lo, const Vec3& hi) { return Solid(Box(hi - lo, false)).Transformed(Transform::Translate(lo)); }

TEST(ProjectionTest, CutThroughAndOnTheFaces) {
  // Given a box crossing z = 0: its section
  EXPECT_NEAR(Projection(BoxAt({0, 0, -1}, {2, 3, 1}), true).Area(), 6.0, 1e-12);
  // a box standing on z = 0 or hanging under it: the face in the plane (OpenSCAD's Nef cut)
  EXPECT_NEAR(Projection(BoxAt({0, 0, 0}, {2, 3, 1}), true).Area(), 6.0, 1e-12);
  EXPECT_NEAR(Projection(BoxAt({0, 0, -1}, {2, 3, 0}), true).Area(), 6.0, 1e-12);
  // missing the plane: nothing
  EXPECT_TRUE(Projection(BoxAt({0, 0, 1}, {2, 3, 2}), true).Empty());
}

TEST(ProjectionTest, CutOfAPartWithAHole) {
  // A plate with a square hole through it and a pocket above the cut: area 100 - 4
  const Solid plate = CsgTree::Difference(CsgTree::Leaf(BoxAt({0, 0, -2}, {10, 10, 2})),
                                          {CsgTree::Leaf(BoxAt({4, 4, -3}, {6, 6, 3})), CsgTree::Leaf(BoxAt({1, 1, 1}, {3, 3, 3}))})
                          .Evaluate();
  const Shape2d cut = Projection(plate, true);
  EXPECT_NEAR(cut.Area(), 96.0, 1e-12);
  EXPECT_EQ(cut.Contours().size(), 2u);  // the outline and the hole
  // the shadow has the hole too, not the pocket
  EXPECT_NEAR(Projection(plate, false).Area(), 96.0, 1e-12);
}

TEST(ProjectionTest, ShadowOfATiltedCube) {
  // The unit cube turned 45 degrees about x: shadow 1 x sqrt(2), on the 2^-16 grid
  const Solid c = BoxAt({0, 0, 0}, {1, 1, 1}).Transformed(Transform::RotateDegrees(45, Vec3::UnitX()));
  EXPECT_NEAR(Projection(c, false).Area(), std::numbers::sqrt2, 4 * (1 + std::numbers::sqrt2) / 65536);
  // its cut at z = 0 is the bottom edge only: no area
  EXPECT_TRUE(Projection(c, true).Empty());
}

}  // namespace
}  // namespace gestalt
