// Creases of a surface of revolution (a C0 knot of the profile, the rims where caps meet the
// wall) lie between patches: the angle limit costs no refinement there, the crease edges are
// reported as such, and the mesh stays within the chordal tolerance both ways, crack-free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel/curve/closest_point.h"
#include "kernel/mesh/deviation.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/patch_mesh.h"
#include "kernel/surface/revolve.h"

namespace gestalt {
namespace {

// Degree 2 with a double knot at 1: C0 there, at (1, 0.3), where the tangent turns from
// straight up, (0, 1), to (0.5, 0.7) (35.5°). Both ends are off the axis, so both get caps: the
// top one meets the wall in a crease, the bottom one continues the profile's flat start (G1).
Nurbs<2> CorneredProfile() {
  const std::vector<Vec2> p = {Vec2(0.2, 0.0), Vec2(1.0, 0.0), Vec2(1.0, 0.3), Vec2(1.5, 1.0), Vec2(0.8, 2.1)};
  return Nurbs<2>::FromBSpline(BSpline<2>(2, p, {0, 0, 0, 1, 1, 2, 2, 2}));
}

// Distance from p to the exact capped surface: in the meridian half-plane through p, the
// distance from (r, z) to the profile or to one of the two cap segments (r0, z0)-(0, z0).
double DistanceToSurface(const Nurbs<2>& profile, const Vec3& p) {
  const Vec2 q(std::hypot(p.x(), p.y()), p.z());
  double d = ClosestPoint(profile, q).distance;
  const auto [a, b] = profile.Domain();
  for (const Vec2& end : {profile.Evaluate(a), profile.Evaluate(b)}) {
    const double r = std::clamp(q.x(), 0.0, end.x());
    d = std::min(d, (q - Vec2(r, end.y())).norm());
  }
  return d;
}

TEST(RevolveCrease, AngleLimitCostsNothingAtACreaseAndBothWaysWithinTolerance) {
  // Given the cornered profile revolved with caps (creases at the C0 knot and the top rim),
  const Nurbs<2> profile = CorneredProfile();
  const double tol = 2e-3;
  const Tessellated chordal = Revolve(profile, {.tolerance = Tolerance::Chordal(tol)});
  // when it is tessellated with the default 30° angle limit as well,
  const Tessellated angled = Revolve(profile, {.tolerance = {.chordal = tol, .angle = std::numbers::pi / 6}});
  // then it needs about as many triangles as the chordal limit alone (measured: 10752 both, a
  // ratio of 1.00; before the corner normals at the pole were exact, the rounding noise of the
  // top cap's collapsed edge (z = 2.1 is not exact in the rational arcs) read as a 90° turn and
  // it took 115192, 10.7x, until a cap on refinement rounds stopped it),
  const double ratio = static_cast<double>(angled.mesh.TriangleCount()) / chordal.mesh.TriangleCount();
  EXPECT_LE(ratio, 1.5) << angled.mesh.TriangleCount() << " vs " << chordal.mesh.TriangleCount();
  // meets the angle limit away from the creases,
  EXPECT_LE(angled.angleError, std::numbers::pi / 6);
  // is a closed 2-manifold (crack-free: every seam welded),
  const ValidationReport rep = Validate(angled.mesh);
  EXPECT_TRUE(rep.ValidSolid()) << rep.Count(DefectKind::kOpenEdge) << " open edges";
  // and lies within the tolerance of the exact surface both ways (measured densely).
  EXPECT_LE(angled.chordalError, tol);
  double meshToSurface = 0.0;
  for (const Triangle& t : angled.mesh.triangles) {
    const Vec3 &a = angled.mesh.positions[t[0]], &b = angled.mesh.positions[t[1]], &c = angled.mesh.positions[t[2]];
    for (const Vec3& x : {a, Vec3((a + b) / 2), Vec3((b + c) / 2), Vec3((c + a) / 2), Vec3((a + b + c) / 3)}) {
      meshToSurface = std::max(meshToSurface, DistanceToSurface(profile, x));
    }
  }
  EXPECT_LE(meshToSurface, tol);
  double surfaceToMesh = 0.0;
  const auto [u0, u1] = profile.Domain();
  for (int i = 0; i <= 48; ++i) {
    const Vec2 rz = profile.Evaluate(u0 + (u1 - u0) * i / 48.0);
    for (int k = 0; k < 40; ++k) {
      const double phi = 2.0 * std::numbers::pi * (k + 0.5 * (i % 2)) / 40.0;
      surfaceToMesh = std::max(surfaceToMesh, DistanceToMesh(angled.mesh, Vec3(rz.x() * std::cos(phi), rz.x() * std::sin(phi), rz.y())));
    }
  }
  EXPECT_LE(surfaceToMesh, tol);
}

TEST(RevolveCrease, CreaseEdgesAreCountedAndSmoothSeamsAreNot) {
  // Given the capped profile's patches,
  const Nurbs<2> profile = CorneredProfile();
  RevolveOptions o;
  o.caps = true;
  const std::vector<BezierSurface> patches = RevolvePatches(profile, o);
  ASSERT_EQ(patches.size(), 4u * 4u);  // bottom cap, two spans, top cap; four quarter turns each
  // when tessellated with an angle limit,
  const PatchMeshResult r = TessellatePatches(patches, {.chordal = 2e-3, .angle = std::numbers::pi / 6});
  // then exactly the edges around the two crease circles (C0 knot, top rim) are creases: each
  // circle has as many mesh edges as v samples of the four quarters; none lie on the G1 seams
  // (between quarters, and where the bottom cap continues the profile's flat start).
  std::size_t circle = 0;
  for (std::size_t k = 0; k < 4; ++k) circle += r.grids[k].v.size() - 1;  // bottom cap's v samples
  EXPECT_EQ(r.creaseEdges, 2 * circle);
  // and the angle measured elsewhere meets the limit.
  EXPECT_LE(r.tessellated.angleError, std::numbers::pi / 6);
}

}  // namespace
}  // namespace gestalt
