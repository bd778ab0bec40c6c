// Hard cases for the exit from exact arithmetic: results whose exact form is valid but whose
// rounding to double is not without repair (kernel/csg/rounding.cpp). Every Mesh out of
// Solid::ToMesh must be a valid solid (Validate with the exact self-intersection test), and
// volumes must agree with inclusion-exclusion over the other booleans (exact results rounded
// once: 1e-12) and with the analytic value within the tessellation's bound.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectValid(const Solid& s, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(s.Empty());
  const ValidationReport r = Validate(s.ToMesh());
  EXPECT_TRUE(r.ValidSolid()) << r.Count(DefectKind::kSelfIntersection) << " self-intersections, "
                              << r.Count(DefectKind::kDegenerateTriangle) << " degenerate";
}

// Given A and B, the three booleans are valid and their volumes satisfy inclusion-exclusion.
void ExpectConsistentBooleans(const Solid& a, const Solid& b, const char* what) {
  SCOPED_TRACE(what);
  const Solid u = a + b, i = a & b, d = a - b;
  ExpectValid(u, "union");
  ExpectValid(i, "intersection");
  ExpectValid(d, "difference");
  const double tol = 1e-12 * (a.Volume() + b.Volume());
  EXPECT_NEAR(u.Volume(), a.Volume() + b.Volume() - i.Volume(), tol);
  EXPECT_NEAR(d.Volume(), a.Volume() - i.Volume(), tol);
}

// The chordal error of an OpenSCAD circle of radius r with n segments (vertices on the circle).
double Chordal(double r, int n) { return r * (1.0 - std::cos(kPi / n)); }

TEST(CsgRounding, SphereMinusThreeOrthogonalCylinders) {
  // Given the bench's part at $fn = 32 (cylinder edges pass within 1e-17 of sphere vertices),
  // when it is evaluated, then the mesh is a valid solid, the volume agrees with
  // sphere - (sphere & cylinders) and with the analytic value within the tessellation bound.
  const int fn = 32;
  const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
  const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = double(fn)}));
  const std::vector<CsgTree> cutters = {CsgTree::Leaf(cyl), CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {1, 0, 0})),
                                        CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {0, 1, 0}))};
  const Solid result = CsgTree::Difference(CsgTree::Leaf(sphere), cutters).Evaluate();
  ExpectValid(result, "sphere - 3 cylinders");
  const Solid inside = CsgTree::Intersection({CsgTree::Leaf(sphere), CsgTree::Union(cutters)}).Evaluate();
  ExpectValid(inside, "sphere & cylinders");
  EXPECT_NEAR(result.Volume() + inside.Volume(), sphere.Volume(), 1e-12);
  // Analytic: the volume of {|p| <= 1, x^2+y^2 >= 1/4, y^2+z^2 >= 1/4, z^2+x^2 >= 1/4}, by
  // quadrature of the z-extent over (x, y) (1.19873, error < 1e-5). The polyhedra lie within
  // the chordal error of the true surfaces (sphere: rings and segments; cylinders: segments),
  // over an area below the sphere's plus the three cylinders' walls inside it.
  const double analytic = 1.19873;
  const double chordal = std::max(Chordal(1.0, fn) + Chordal(1.0, fn / 2), Chordal(0.5, fn));
  const double area = 4 * kPi + 3 * (2 * kPi * 0.5 * 2.0);
  EXPECT_NEAR(result.Volume(), analytic, chordal * area);
}

TEST(CsgRounding, SphereMinusRotatedCylinders) {
  // Cutters at arbitrary angles: long rational intersection points, all rounded once.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 24}));
  const Solid cyl(OpenScadCylinder(3.0, 0.4, 0.4, true, {.fn = 24}));
  for (double degrees : {17.0, 45.0, 89.999}) {
    SCOPED_TRACE(degrees);
    const Solid c = cyl.Transformed(Transform::RotateDegrees(degrees, Vec3(1, 1, 0.3)));
    ExpectConsistentBooleans(sphere, c, "rotated cylinder");
  }
}

TEST(CsgRounding, CylinderGrazingASphere) {
  // A cylinder whose axis is 1e-6 and 1e-9 short of touching the sphere's ring vertex at (1,0,0)
  // ($fn = 32 puts a ring vertex on the x axis only for rings at odd polar indices; the
  // sphere's outermost points are within the chordal error of 1): grazing intersections.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 32}));
  const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = 32}));
  const double extent = sphere.Bounds().max.x();
  for (double depth : {1e-6, 1e-9}) {
    SCOPED_TRACE(depth);
    const Solid c = cyl.Transformed(Transform::Translate({extent + 0.5 - depth, 0, 0}));
    ExpectConsistentBooleans(sphere, c, "grazing cylinder");
    EXPECT_GT((sphere & c).Volume(), 0.0);
    const Solid tilted = cyl.Transformed(Transform::Translate({extent + 0.5 - depth, 0, 0}) *
                                         Transform::RotateDegrees(0.001, {1, 0, 0}));
    ExpectConsistentBooleans(sphere, tilted, "grazing tilted cylinder");
  }
}

TEST(CsgRounding, SpheresOfSlightlyDifferentTessellation) {
  // Two unit spheres, $fn 32 and 33, and a sphere against itself scaled by 1 + 1e-9: nearly
  // coincident surfaces crossing each other everywhere at grazing angles.
  const Solid a(OpenScadSphere(1.0, {.fn = 32}));
  const Solid b(OpenScadSphere(1.0, {.fn = 33}));
  ExpectConsistentBooleans(a, b, "fn 32 vs 33");
  const Solid s(OpenScadSphere(1.0, {.fn = 16}));
  const Solid c = s.Transformed(Transform::Scale(1.0 + 1e-9) * Transform::RotateDegrees(1.0, {0, 0, 1}));
  ExpectConsistentBooleans(s, c, "scaled by 1 + 1e-9 and turned");
}

}  // namespace
}  // namespace gestalt
