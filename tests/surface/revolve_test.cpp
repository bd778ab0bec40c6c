// Surfaces of revolution and the interpolating Bézier surface (example 9.8).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "kernel/curve/conic.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/interpolate_surface.h"
#include "kernel/surface/patch_mesh.h"
#include "kernel/surface/revolve.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

// A closed mesh whose vertices lie on the exact surface within `bound` (both ways) has area and
// volume within these bounds of the exact ones (to first order in bound): |ΔV| <= A·bound and
// |ΔA| <= A·(2·bound·κmax + angle terms); we use the safe |ΔA| <= 2·A·bound·κmax + A·θ²/2.
TEST(Revolve, TorusVolumeAndAreaWithinBound) {
  const double R = 2.0, a = 0.5;
  for (double tol : {1e-2, 1e-3}) {
    const Tessellated t = Revolve(Circle(Vec2(R, 0.0), a), {.tolerance = Tolerance::Chordal(tol)});
    EXPECT_LE(t.chordalError, tol);
    const ValidationReport rep = Validate(t.mesh);
    EXPECT_TRUE(rep.ValidSolid());
    EXPECT_EQ(ComputeTopology(t.mesh).genus, 1);
    const double area = 4 * kPi * kPi * R * a, volume = 2 * kPi * kPi * R * a * a;
    EXPECT_NEAR(SignedVolume(t.mesh), volume, area * t.chordalError);
    EXPECT_NEAR(Area(t.mesh), area, area * (2.0 * t.chordalError / a + 4.0 * t.chordalError / a));
    // The vertices lie on the torus.
    for (const Vec3& p : t.mesh.positions) {
      const double d = std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - a;
      ASSERT_LT(std::abs(d), 1e-12);
    }
  }
}

TEST(Revolve, SphereFromSemicircleHasPoles) {
  const double r = 1.5;
  const Nurbs<2> half = CircularArc(Vec2(0, 0), r, -kPi / 2, kPi / 2);
  const Tessellated t = Revolve(half, {.tolerance = Tolerance::Chordal(1e-3)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  const double area = 4 * kPi * r * r, volume = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(SignedVolume(t.mesh), volume, area * t.chordalError);
  EXPECT_NEAR(Area(t.mesh), area, area * 6.0 * t.chordalError / r);
  for (const Vec3& n : t.mesh.normals) ASSERT_NEAR(n.norm(), 1.0, 1e-12);
}

TEST(Revolve, CapsPartialAngleAndRefusal) {
  // A segment off the axis: a cylinder wall, capped to a closed solid.
  const Nurbs<2> seg = Nurbs<2>::FromBSpline(BSpline<2>::Clamped(1, {Vec2(1, 0), Vec2(1, 2)}));
  const Tessellated c = Revolve(seg, {.tolerance = Tolerance::Chordal(1e-3)});
  EXPECT_TRUE(Validate(c.mesh).ValidSolid());
  EXPECT_NEAR(SignedVolume(c.mesh), 2 * kPi, 2 * kPi * 3e-3);
  // Without caps it stays open.
  EXPECT_FALSE(Validate(Revolve(seg, {.caps = false, .tolerance = Tolerance::Chordal(1e-3)}).mesh).closed);
  // A partial turn of the torus profile, 270°, capped: closed; volume 3/4 of the torus.
  const Tessellated p = Revolve(Circle(Vec2(2, 0), 0.5), {.angle = 1.5 * kPi, .tolerance = Tolerance::Chordal(1e-3)});
  EXPECT_TRUE(Validate(p.mesh).ValidSolid());
  EXPECT_NEAR(SignedVolume(p.mesh), 0.75 * 2 * kPi * kPi * 2 * 0.25, 0.05);
  // Half a sphere turned by 90°: a profile on the axis at both ends, partial, capped.
  const Tessellated q = Revolve(CircularArc(Vec2(0, 0), 1.0, -kPi / 2, kPi / 2), {.angle = kPi / 2, .tolerance = Tolerance::Chordal(1e-3)});
  EXPECT_TRUE(Validate(q.mesh).ValidSolid());
  EXPECT_NEAR(SignedVolume(q.mesh), kPi / 3.0, 0.01);
  // A profile crossing the axis is refused, saying so.
  const Nurbs<2> crossing = Nurbs<2>::FromBSpline(BSpline<2>::Clamped(1, {Vec2(1, 0), Vec2(-1, 1)}));
  try {
    Revolve(crossing);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("crosses the axis"), std::string::npos);
  }
  EXPECT_THROW(Revolve(seg, {.angle = 0.0}), InvalidInput);
}

TEST(InterpolateGrid, SevenBySevenPassesThroughItsPoints) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) pts.emplace_back(i, j, std::sin(0.9 * i) * std::cos(0.7 * j));
  const std::vector<BezierSurface> patches = InterpolateGrid(pts, 7, 7);
  ASSERT_EQ(patches.size(), 36u);
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const BezierSurface& s = patches[static_cast<std::size_t>(a * 6 + b)];
      EXPECT_EQ(s.Evaluate(0, 0), pts[static_cast<std::size_t>(a * 7 + b)]);
      EXPECT_EQ(s.Evaluate(1, 1), pts[static_cast<std::size_t>((a + 1) * 7 + b + 1)]);
      // C¹ across the edge to the next patch in v: equal tangents (same parameter scale).
      if (b < 5) {
        const BezierSurface& n = patches[static_cast<std::size_t>(a * 6 + b + 1)];
        EXPECT_LT((s.Derivative(0.4, 1.0, 0, 1) - n.Derivative(0.4, 0.0, 0, 1)).norm(), 1e-12);
        EXPECT_LT((s.Evaluate(0.4, 1.0) - n.Evaluate(0.4, 0.0)).norm(), 1e-15);
      }
    }
  // Its mesh is one crack-free sheet: the only open edges are on the outer border.
  const PatchMeshResult r = TessellatePatches(patches, Tolerance::Chordal(1e-3));
  EXPECT_EQ(r.sharedEdges, 2u * 60u);
  const ValidationReport rep = Validate(r.tessellated.mesh, {.selfIntersections = false});
  EXPECT_TRUE(rep.manifold);
  EXPECT_THROW(InterpolateGrid(pts, 7, 6), InvalidInput);
}

}  // namespace
}  // namespace gestalt
