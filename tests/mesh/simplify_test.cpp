// Simplification under a Hausdorff bound (kernel/mesh/simplify.h): the bound is never exceeded,
// checked against exact shapes; valid closed input stays valid and closed.
#include "kernel/mesh/simplify.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/core/error.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

TEST(Simplify, ASphereStaysWithinTheToleranceOfTheExactSphere) {
  // Given a unit sphere tessellated to 1e-3 (5780 triangles)
  const Tessellated fine = Sphere(1.0, Tolerance::Chordal(1e-3));
  ASSERT_GT(fine.mesh.TriangleCount(), 5000u);
  for (double tol : {0.03, 0.01}) {
    // When it is simplified to tolerance tol
    const SimplifyResult r = Simplify(fine.mesh, {.tolerance = tol});
    // Then the proven bound is within tol, the result far smaller, valid and closed
    EXPECT_LE(r.hausdorffUpper, tol);
    EXPECT_LT(r.mesh.TriangleCount(), fine.mesh.TriangleCount() / 4) << tol;
    EXPECT_TRUE(r.valid);
    EXPECT_TRUE(Validate(r.mesh).ValidSolid());
    // and, independently of our Hausdorff code, every vertex lies within tol of the exact
    // sphere (plus the input's own chordal error), and no face's centroid sinks deeper than that
    for (const Vec3& p : r.mesh.positions) EXPECT_LE(std::abs(p.norm() - 1.0), tol + fine.chordalError + 1e-12);
    for (const auto& t : r.mesh.triangles) {
      const Vec3 c = (r.mesh.positions[t[0]] + r.mesh.positions[t[1]] + r.mesh.positions[t[2]]) / 3.0;
      EXPECT_LE(1.0 - c.norm(), tol + fine.chordalError + 1e-12);
    }
    // and a finer measurement of the distance agrees with the reported bracket
    const HausdorffResult h = SymmetricHausdorff(fine.mesh, r.mesh, {.relativeError = 1e-6});
    EXPECT_LE(h.upper, tol);
    EXPECT_GE(h.upper, r.hausdorffLower);
  }
}

TEST(Simplify, AFlatGridCollapsesWithoutMovingItsBorder) {
  // Given a 20 x 20 grid of the unit square (800 triangles, open, flat)
  Mesh grid;
  const int n = 20;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid.positions.emplace_back(double(i) / n, double(j) / n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      grid.triangles.push_back({a, b, d});
      grid.triangles.push_back({a, d, c});
    }
  // When simplified with a tiny tolerance
  const SimplifyResult r = Simplify(grid, {.tolerance = 1e-9});
  // Then far fewer triangles remain, with the same area and bounding box (nothing moved off the square)
  EXPECT_LT(r.mesh.TriangleCount(), 200u);
  EXPECT_NEAR(Area(r.mesh), 1.0, 1e-12);
  EXPECT_EQ(r.mesh.Bounds().min, Vec3(0, 0, 0));
  EXPECT_EQ(r.mesh.Bounds().max, Vec3(1, 1, 0));
  EXPECT_LE(r.hausdorffUpper, 1e-9);
  EXPECT_FALSE(r.valid);  // open: not a solid, and it was not one
}

TEST(Simplify, TheBoundHoldsAtEveryToleranceOnATorusAndFewerTrianglesFollow) {
  const Tessellated torus = Torus(1.0, 0.3, Tolerance::Chordal(1e-3));
  std::size_t previous = torus.mesh.TriangleCount();
  for (double tol : {3e-3, 3e-2}) {
    const SimplifyResult r = Simplify(torus.mesh, {.tolerance = tol});
    EXPECT_LE(r.hausdorffUpper, tol);
    EXPECT_TRUE(r.valid);
    EXPECT_LE(r.mesh.TriangleCount(), previous) << tol;
    previous = r.mesh.TriangleCount();
    // The volume moves by at most the area times the distance
    EXPECT_LE(std::abs(SignedVolume(r.mesh) - SignedVolume(torus.mesh)), Area(torus.mesh) * tol);
  }
  EXPECT_LT(previous, torus.mesh.TriangleCount() / 10);
}

TEST(Simplify, BadInputIsRefusedAndNonManifoldInputKept) {
  const Mesh cube = Box({1, 1, 1});
  EXPECT_THROW(Simplify(cube, {.tolerance = 0.0}), InvalidInput);
  EXPECT_THROW(Simplify(Mesh{}, {.tolerance = 0.1}), InvalidInput);
  Mesh fin = cube;  // a third triangle on edge (0, 1): non-manifold
  fin.faceIds.clear();
  fin.positions.emplace_back(0.5, -1.0, 0.5);
  const auto& t0 = cube.triangles[0];
  fin.triangles.push_back({t0[0], t0[1], static_cast<std::uint32_t>(fin.positions.size() - 1)});
  // A non-manifold input is simplified too, within the bound; it was no solid and is none
  const SimplifyResult r = Simplify(fin, {.tolerance = 0.1});
  EXPECT_LE(r.hausdorffUpper, 0.1);
  EXPECT_FALSE(r.valid);
}

}  // namespace
}  // namespace gestalt
