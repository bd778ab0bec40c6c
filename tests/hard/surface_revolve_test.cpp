// Hard case: revolution of profiles that touch the axis at one or both ends (poles): the result
// is a closed 2-manifold (Validate(...).ValidSolid()), with finite unit normals at the poles.
#include <gtest/gtest.h>

#include "kernel/curve/bezier.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/revolve.h"

namespace gestalt {
namespace {

Nurbs<2> Cubic(std::vector<Vec2> p) { return Nurbs<2>::FromBSpline(BSpline<2>::Clamped(3, std::move(p))); }

TEST(SurfaceRevolve, TouchesAxisAtBothEnds) {
  // A vase-like cubic from the axis at z=0 to the axis at z=2 (poles at both ends).
  const Nurbs<2> p = Cubic({Vec2(0, 0), Vec2(1.5, 0.2), Vec2(0.3, 1.8), Vec2(0, 2)});
  for (double tol : {1e-2, 1e-3}) {
    const Tessellated t = Revolve(p, {.tolerance = Tolerance::Chordal(tol)});
    const ValidationReport r = Validate(t.mesh);
    EXPECT_TRUE(r.ValidSolid()) << r.Count(DefectKind::kOpenEdge) << " open, " << r.Count(DefectKind::kNonManifoldVertex) << " nm vertices";
    EXPECT_EQ(ComputeTopology(t.mesh).genus, 0);
    for (const Vec3& n : t.mesh.normals) ASSERT_NEAR(n.norm(), 1.0, 1e-12);
  }
}

TEST(SurfaceRevolve, TouchesAxisAtOneEnd) {
  // From the axis out to r = 1 at the top: the open end is closed by a disk cap; also the same
  // with the profile reversed, and about a tilted axis.
  const Nurbs<2> p = Cubic({Vec2(0, 0), Vec2(0.8, 0.1), Vec2(1.2, 0.6), Vec2(1.0, 1.0)});
  const Nurbs<2> q = Cubic({Vec2(1.0, 1.0), Vec2(1.2, 0.6), Vec2(0.8, 0.1), Vec2(0, 0)});
  for (const Nurbs<2>& c : {p, q}) {
    const Tessellated t = Revolve(c, {.tolerance = Tolerance::Chordal(1e-3)});
    EXPECT_TRUE(Validate(t.mesh).ValidSolid());
    EXPECT_GT(SignedVolume(t.mesh), 0.0);
  }
  const Tessellated tilted = Revolve(p, {.tolerance = Tolerance::Chordal(1e-3), .axisOrigin = Vec3(1, 2, 3),
                                         .axisDirection = Vec3(1, 1, 0.5)});
  EXPECT_TRUE(Validate(tilted.mesh).ValidSolid());
  // Partial turn with a pole: still closed.
  const Tessellated part = Revolve(p, {.angle = 2.0, .tolerance = Tolerance::Chordal(1e-3)});
  EXPECT_TRUE(Validate(part.mesh).ValidSolid());
}

}  // namespace
}  // namespace gestalt
