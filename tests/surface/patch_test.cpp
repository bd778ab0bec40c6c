// Patches: matrix form against hand values, basis conversions, Bézier / NURBS agreement,
// derivatives and normals, and tessellation within the stated bound.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel/core/error.h"
#include "kernel/curve/knot_vector.h"
#include "kernel/surface/bicubic_patch.h"
#include "kernel/surface/nurbs_surface.h"
#include "kernel/surface/patch_mesh.h"
#include "surface/surface_test_support.h"

namespace gestalt {
namespace {

BicubicPatch Wavy() {
  BicubicPatch p;
  p.basis = CubicBasis::kBezier;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.g[i][j] = Vec3(j, i, 0.3 * std::sin(1.0 + i * 1.7 + j * 0.9));
  return p;
}

TEST(BicubicPatch, BezierHandValue) {
  // Given a flat 4x4 net with only G(1,1) raised to z = 1,
  BicubicPatch p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p.g[i][j] = Vec3(j / 3.0, i / 3.0, (i == 1 && j == 1) ? 1.0 : 0.0);
  // then Q(1/2, 1/2) = (1/2, 1/2, B1(1/2)²) = (1/2, 1/2, 9/64), and Q(s, t) = (s, t, ...).
  const Vec3 q = p.Evaluate(0.5, 0.5);
  EXPECT_NEAR(q.x(), 0.5, 1e-15);
  EXPECT_NEAR(q.y(), 0.5, 1e-15);
  EXPECT_NEAR(q.z(), 9.0 / 64.0, 1e-15);
  EXPECT_NEAR(p.Evaluate(0.25, 0.75).x(), 0.25, 1e-15);
  EXPECT_NEAR(p.Evaluate(0.25, 0.75).y(), 0.75, 1e-15);
  // Corners are interpolated; Qs(0,0) = 3 (G(0,1) − G(0,0)).
  EXPECT_LT((p.Evaluate(0, 0) - p.g[0][0]).norm(), 1e-15);
  EXPECT_LT((p.Evaluate(1, 1) - p.g[3][3]).norm(), 1e-15);
  EXPECT_LT((p.Evaluate(0, 0, 1, 0) - 3.0 * (p.g[0][1] - p.g[0][0])).norm(), 1e-14);
}

TEST(BicubicPatch, BasesAgreeWhereTheorySays) {
  const BicubicPatch b = Wavy();
  const BicubicPatch h = b.InBasis(CubicBasis::kHermite);
  const BicubicPatch s = b.InBasis(CubicBasis::kBSpline);
  // The Hermite geometry holds corner points, tangents 3(P2 − P1) and twists 9(...).
  EXPECT_LT((h.g[0][0] - b.g[0][0]).norm(), 1e-13);
  EXPECT_LT((h.g[0][1] - b.g[0][3]).norm(), 1e-13);
  EXPECT_LT((h.g[0][2] - 3.0 * (b.g[0][1] - b.g[0][0])).norm(), 1e-13);
  EXPECT_LT((h.g[2][0] - 3.0 * (b.g[1][0] - b.g[0][0])).norm(), 1e-13);
  EXPECT_LT((h.g[2][2] - 9.0 * (b.g[1][1] - b.g[0][1] - b.g[1][0] + b.g[0][0])).norm(), 1e-12);
  for (double u : {0.0, 0.3, 0.77, 1.0}) {
    for (double v : {0.0, 0.5, 0.91}) {
      for (int du = 0; du <= 2; ++du) {
        EXPECT_LT((h.Evaluate(u, v, du, 0) - b.Evaluate(u, v, du, 0)).norm(), 1e-12);
        EXPECT_LT((s.Evaluate(u, v, 0, du) - b.Evaluate(u, v, 0, du)).norm(), 1e-11);
      }
      // The general-degree Bézier surface (de Casteljau) agrees with the matrix form.
      const BezierSurface z = b.ToBezier();
      const SurfacePoint sp = z.Derivatives(u, v);
      EXPECT_LT((sp.point - b.Evaluate(u, v)).norm(), 1e-14);
      EXPECT_LT((sp.du - b.Evaluate(u, v, 1, 0)).norm(), 1e-12);
      EXPECT_LT((sp.dv - b.Evaluate(u, v, 0, 1)).norm(), 1e-12);
      EXPECT_LT((sp.duv - b.Evaluate(u, v, 1, 1)).norm(), 1e-12);
      EXPECT_LT((sp.dvv - b.Evaluate(u, v, 0, 2)).norm(), 1e-12);
      EXPECT_NEAR(sp.normal.norm(), 1.0, 1e-14);
      EXPECT_NEAR(std::abs(sp.normal.dot(sp.du.normalized())), 0.0, 1e-12);
    }
  }
  // Round trip back to Bézier.
  const BicubicPatch back = s.InBasis(CubicBasis::kBezier);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_LT((back.g[i][j] - b.g[i][j]).norm(), 1e-12);
}

TEST(NurbsSurface, UnitWeightsClampedIsBezierAndPiecesReproduce) {
  const BezierSurface z = Wavy().ToBezier();
  const NurbsSurface n = NurbsSurface::BSpline(3, 3, 4, 4, z.ControlPoints(), ClampedKnots(4, 3), ClampedKnots(4, 3));
  for (double u : {0.0, 0.2, 0.6, 1.0})
    for (double v : {0.0, 0.45, 1.0}) {
      EXPECT_LT((n.Evaluate(u, v) - z.Evaluate(u, v)).norm(), 1e-14);
      EXPECT_LT((n.Derivatives(u, v).duv - z.Derivative(u, v, 1, 1)).norm(), 1e-12);
    }
  // A 6 x 5 rational surface: its Bézier pieces reproduce it piece by piece.
  std::vector<Vec3> pts;
  std::vector<double> w;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 5; ++j) {
      pts.emplace_back(i, j, std::cos(i + 2.0 * j));
      w.push_back(1.0 + 0.5 * ((i + j) % 3));
    }
  const NurbsSurface r(3, 2, 6, 5, pts, w, ClampedKnots(6, 3), ClampedKnots(5, 2));
  std::vector<std::array<double, 4>> spans;
  const std::vector<BezierSurface> pieces = r.BezierPatches(&spans);
  EXPECT_EQ(pieces.size(), 3u * 3u);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    for (double a : {0.0, 0.35, 1.0})
      for (double b : {0.0, 0.6, 1.0}) {
        const double u = spans[k][0] + a * (spans[k][1] - spans[k][0]);
        const double v = spans[k][2] + b * (spans[k][3] - spans[k][2]);
        EXPECT_LT((pieces[k].Evaluate(a, b) - r.Evaluate(u, v)).norm(), 1e-12);
      }
  }
  // Derivatives against central differences.
  const double h = 1e-5;
  const SurfacePoint sp = r.Derivatives(0.4, 0.55);
  EXPECT_LT((sp.du - (r.Evaluate(0.4 + h, 0.55) - r.Evaluate(0.4 - h, 0.55)) / (2 * h)).norm(), 1e-6);
  EXPECT_LT((sp.dv - (r.Evaluate(0.4, 0.55 + h) - r.Evaluate(0.4, 0.55 - h)) / (2 * h)).norm(), 1e-6);
  EXPECT_THROW(NurbsSurface(3, 2, 6, 5, pts, std::vector<double>(30, -1.0), ClampedKnots(6, 3), ClampedKnots(5, 2)),
               InvalidInput);
}

TEST(BezierSurface, CollapsedEdgeHasLimitNormal) {
  // Given a patch whose v = 0 edge is one point (a cone-like cap), when the normal is asked on
  // that edge, then it is the limit normal: finite, unit, the same as just inside.
  std::vector<Vec3> pts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double a = i * 0.5, r = j / 3.0;
      pts.emplace_back(r * std::cos(a), r * std::sin(a), 1.0 - r * r);
    }
  const BezierSurface s(3, 3, pts);
  for (double u : {0.0, 0.3, 1.0}) {
    const Vec3 n = s.Normal(u, 0.0);
    ASSERT_TRUE(n.allFinite());
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    EXPECT_GT(n.dot(s.Normal(u, 1e-6)), 1.0 - 1e-6);
  }
}

TEST(PatchMesh, WithinBoundBothWaysMeasuredDensely) {
  const BezierSurface z = Wavy().ToBezier();
  for (double tol : {3e-2, 3e-3}) {
    const PatchMeshResult r = TessellatePatches({z}, Tolerance::Chordal(tol));
    EXPECT_LE(r.tessellated.chordalError, tol);
    // Mesh to surface through a reference mesh 20x finer (its own bound subtracted).
    const PatchMeshResult fine = TessellatePatches({z}, Tolerance::Chordal(tol / 20));
    const double m2s = test::MeshToReference(r.tessellated.mesh, fine.tessellated.mesh, 3) - fine.tessellated.chordalError;
    const double s2m = test::SurfaceToMesh([&](double u, double v) { return z.Evaluate(u, v); }, r.tessellated.mesh, 30);
    EXPECT_LE(m2s, r.tessellated.chordalError);
    EXPECT_LE(s2m, r.tessellated.chordalError);
    EXPECT_GT(std::max(m2s, s2m), 0.1 * r.tessellated.chordalError);  // the bound is not absurdly loose
  }
  // Adaptive: a flat patch is two triangles.
  std::vector<Vec3> flat;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) flat.emplace_back(i, j, 0.0);
  EXPECT_EQ(TessellatePatches({BezierSurface(3, 3, flat)}, Tolerance::Chordal(1e-6)).tessellated.mesh.TriangleCount(), 2u);
  EXPECT_THROW(TessellatePatches({}, Tolerance::Chordal(1e-3)), InvalidInput);
  EXPECT_THROW(TessellatePatches({z}, Tolerance::Chordal(-1.0)), InvalidInput);
}

TEST(PatchMesh, AngleLimitAtASingularPointTerminates) {
  // Given a bilinear patch whose corner legs are parallel (P10 - P00 = (1,0,0), P01 - P00 =
  // (2,0,0)): Su x Sv = (u - 2v)(0,-1,1) + O(uv), so the normal flips along the line u = 2v,
  // and no refinement brings the corner normals of the cells there within an angle limit,
  const BezierSurface fold(1, 1, {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 1)});
  // when tessellated with one,
  const PatchMeshResult r = TessellatePatches({fold}, {.chordal = 1e-2, .angle = 0.5});
  // then the refinement stops (cells within eps::kAngleRefineFloor of the tolerance are not cut
  // for the angle), the chordal bound holds, and the angle reported is the flip, not hidden.
  EXPECT_LE(r.tessellated.chordalError, 1e-2);
  EXPECT_GT(r.tessellated.angleError, 3.0);
  EXPECT_LT(r.tessellated.mesh.TriangleCount(), 200000u);
}

}  // namespace
}  // namespace gestalt
