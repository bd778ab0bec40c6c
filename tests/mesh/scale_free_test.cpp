// Verdicts that must not depend on the scale (issue 16): cubes of side 2^-500 (~3e-151) to 2^1000
// (~1e301) are valid outward solids, their area and volume are exact where a double holds them
// (inf or 0 where it cannot, never NaN); transforms scaled by 1e-300 or 1e300 invert, and a tiny
// mirror still swaps handedness.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/core/error.h"
#include "kernel/core/transform.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

TEST(ScaleFree, CubesFromTwoToTheMinus500ToTwoToThe1000) {
  for (int k : {-500, -300, -40, 0, 40, 300, 1000}) {
    // Given the cube [0, 2^k]^3 (exact corners), also moved off the origin by 3 sides
    const double side = std::ldexp(1.0, k);
    for (double offset : {0.0, 3.0}) {
      const Mesh cube = Box(Vec3(side, side, side)).Transformed(Transform::Translate(Vec3(offset * side, 0, 0)));
      // then a valid outward solid at every scale
      const ValidationReport r = Validate(cube);
      EXPECT_TRUE(r.ValidSolid()) << "2^" << k;
      EXPECT_EQ(r.Count(DefectKind::kInwardOrientation), 0u) << "2^" << k;
      // and 6 s^2, s^3 exactly where representable (2^-1500 underflows to 0, 2^2000 and 2^3000 overflow)
      EXPECT_EQ(Area(cube), std::ldexp(6.0, 2 * k)) << "2^" << k;
      EXPECT_EQ(SignedVolume(cube), std::ldexp(1.0, 3 * k)) << "2^" << k;
      EXPECT_FALSE(std::isnan(SignedVolume(cube)));
    }
  }
  // The reversed tiny cube is inward
  EXPECT_GT(Validate(Box(Vec3(1e-150, 1e-150, 1e-150)).Flipped()).Count(DefectKind::kInwardOrientation), 0u);
}

TEST(ScaleFree, TransformsJudgedAtTheirOwnScale) {
  for (double s : {1e-300, 1e-150, 1e150, 1e300}) {
    // Given a uniform scale and a general matrix with entries of size s
    const Transform t = Transform::Scale(s);
    const Vec3 p(3, -2, 5);
    EXPECT_NEAR((t.Inverse().Point(t.Point(p)) - p).norm(), 0.0, 1e-15);
    Mat4 m = Mat4::Identity();
    m.topLeftCorner<3, 3>() << 2 * s, s, 0, 0, 3 * s, -s, s, 0, s;
    m.block<3, 1>(0, 3) = Vec3(s, 2 * s, 3 * s);
    const Transform g = Transform::FromMatrix(m);
    EXPECT_NEAR((g.Inverse().Point(g.Point(p)) - p).norm(), 0.0, 1e-14) << s;  // before: "singular" below 1e-103
    EXPECT_FALSE(g.SwapsHandedness());
    EXPECT_TRUE(Transform::Scale(Vec3(-s, s, s)).SwapsHandedness()) << s;
  }
  // A matrix singular at its own scale stays singular
  Mat4 flat = Mat4::Identity();
  flat.topLeftCorner<3, 3>() << 1e-300, 2e-300, 0, 2e-300, 4e-300, 0, 0, 0, 1e-300;
  EXPECT_THROW(Transform::FromMatrix(flat), InvalidInput);
}

}  // namespace
}  // namespace gestalt
