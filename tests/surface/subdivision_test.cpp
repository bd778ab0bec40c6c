// Subdivision surfaces: the cube to level 3 (386 vertices), limit points of a regular grid are
// the bicubic B-spline's, Loop, creases, tolerance, the angle limit.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/bicubic_patch.h"
#include "kernel/surface/subdivision.h"
#include "surface/subdivision_support.h"

namespace gestalt {
namespace {

using test::Cube;
using test::FinestLevel;

TEST(Subdivision, CubeLevel3Has386Vertices) {
  const PolygonMesh r = Refine(Cube(), 3);
  EXPECT_EQ(r.positions.size(), 386u);
  EXPECT_EQ(r.faces.size(), 6u * 64u);
  const Mesh m = r.Triangulated();
  EXPECT_TRUE(Validate(m).ValidSolid());
}

TEST(Subdivision, RegularGridLimitIsBicubicBSpline) {
  // Given an 8 x 8 grid of heights, when the limit of an interior vertex is evaluated, then it is
  // the uniform bicubic B-spline (the window around it) at its knot.
  const int n = 8;
  PolygonMesh g;
  auto h = [](int i, int j) { return 0.3 * std::sin(0.8 * i) + 0.2 * std::cos(1.1 * j) + 0.05 * i * j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.positions.emplace_back(i, j, h(i, j));
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const auto a = static_cast<std::uint32_t>(i * n + j);
      g.faces.push_back({a, a + static_cast<std::uint32_t>(n), a + static_cast<std::uint32_t>(n) + 1, a + 1});
    }
  const std::vector<LimitPoint> lim = LimitPoints(g, 0);
  for (int i = 2; i < n - 2; ++i)
    for (int j = 2; j < n - 2; ++j) {
      BicubicPatch p;
      p.basis = CubicBasis::kBSpline;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) p.g[a][b] = g.positions[static_cast<std::size_t>((i - 1 + b) * n + (j - 1 + a))];
      // The window's (s, t) = (0, 0) is the limit of vertex (i, j).
      EXPECT_LT((lim[static_cast<std::size_t>(i * n + j)].position - p.Evaluate(0, 0)).norm(), 1e-6);
      EXPECT_GT(std::abs(lim[static_cast<std::size_t>(i * n + j)].normal.dot(p.Derivatives(0, 0).normal)), 1.0 - 1e-6);
    }
}

TEST(Subdivision, LoopCreasesAndTolerance) {
  const Mesh ico = Sphere(1.0, Tolerance::Chordal(0.5)).mesh;
  const PolygonMesh cage = PolygonMesh::FromMesh(ico);
  const PolygonMesh loop = Refine(cage, 2, {.scheme = SubdivisionScheme::kLoop});
  EXPECT_EQ(loop.faces.size(), cage.faces.size() * 16);
  const Tessellated t = SubdivisionLimit(Cube(), Tolerance::Chordal(1e-3));
  EXPECT_LE(t.chordalError, 1e-3);
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  // A sharp crease keeps the edge's limit on the cage edge.
  SubdivisionOptions sharp;
  for (const auto& f : Cube().faces)
    for (std::size_t k = 0; k < 4; ++k) sharp.creases.push_back({f[k], f[(k + 1) % 4], 10.0});
  const std::vector<LimitPoint> lp = LimitPoints(Cube(), 2, sharp);
  // With all edges infinitely sharp the limit is the cube itself: corners stay.
  double maxDist = 0.0;
  for (const LimitPoint& p : lp) {
    const Vec3 q = p.position;
    const double d = std::min({q.x(), 1 - q.x(), q.y(), 1 - q.y(), q.z(), 1 - q.z()});
    maxDist = std::max(maxDist, std::abs(d));
  }
  EXPECT_LT(maxDist, 1e-6);
  EXPECT_THROW(Refine(Cube(), 1, {.scheme = SubdivisionScheme::kLoop}), InvalidInput);
  // A crease that is not an edge (0-7 is the cube's diagonal) is refused before OpenSubdiv sees
  // it: its factory would print "Warning: Edge 0 specified to be sharp does not exist" on stderr.
  testing::internal::CaptureStderr();
  EXPECT_THROW(Refine(Cube(), 1, {.creases = {{0, 7, 1.0}}}), InvalidInput);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

struct Case {
  const char* name;
  PolygonMesh cage;
  SubdivisionOptions options;
};

std::vector<Case> BoundCases() {
  SubdivisionOptions creased;  // the cube's top square infinitely sharp, one bottom edge semi-sharp
  creased.creases = {{4, 5, 10.0}, {5, 7, 10.0}, {7, 6, 10.0}, {6, 4, 10.0}, {0, 1, 1.5}};
  SubdivisionOptions loop{.scheme = SubdivisionScheme::kLoop};
  return {{"cube", Cube(), {}},
          {"pentagonal prism", test::PentagonalPrism(), {}},
          {"sheet", test::Sheet(), {}},
          {"creased cube", Cube(), creased},
          {"Loop tetrahedron", test::Tetrahedron(), loop},
          {"Loop octahedron", test::Octahedron(), loop}};
}

TEST(SubdivisionBound, HoldsBothWaysAgainstTheExactLimit) {
  // Given cages with extraordinary vertices, boundaries, creases and Loop triangles, when the
  // limit is tessellated to a tolerance, then the exact limit surface (OpenSubdiv's limit
  // points 2 levels finer than the mesh's finest cells, and the mesh's points to them joined
  // into triangles) is within the reported bound both ways, and the bound within the tolerance.
  for (const Case& c : BoundCases()) {
    for (double tol : {3e-2, 3e-3}) {
      const test::MeasuredLimit m = test::ExpectBoundHoldsBothWays(c.name, c.cage, c.options, tol);
      // Not absurdly loose: the larger measured deviation is a sizeable part of the bound.
      EXPECT_GE(std::max(m.d.meshToSurface, m.d.surfaceToMesh), 0.04 * m.t.chordalError) << c.name;
    }
  }
}

TEST(SubdivisionBound, MeasureLimitMeshRefusesBadInput) {
  const Mesh m = SubdivisionLimit(Cube(), Tolerance::Chordal(3e-2)).mesh;
  EXPECT_THROW(MeasureLimitMesh(Cube(), m, 0), InvalidInput);
  EXPECT_THROW(MeasureLimitMesh(Cube(), m, 11), InvalidInput);
  EXPECT_THROW(MeasureLimitMesh(Cube(), Mesh{}, 2), InvalidInput);
  // Given the cage's own level-3 limit points as the mesh, when measured at reference level 3,
  // then both distances vanish (the reference is that mesh).
  PolygonMesh p = Refine(Cube(), 3);
  const std::vector<LimitPoint> limit = LimitPoints(Cube(), 3);
  for (std::size_t v = 0; v < limit.size(); ++v) p.positions[v] = limit[v].position;
  const LimitDeviation same = MeasureLimitMesh(Cube(), p.Triangulated(), 3);
  EXPECT_LT(std::max(same.meshToSurface, same.surfaceToMesh), 1e-12);
  // Moved by delta along z, the distance is at most delta (a translation), and delta less the
  // tilt of the top's centre, where the limit's normal is z by symmetry.
  const double delta = 1e-2;
  const Mesh moved = p.Triangulated().Transformed(Transform::Translate(Vec3(0, 0, delta)));
  const LimitDeviation off = MeasureLimitMesh(Cube(), moved, 3);
  for (double x : {off.meshToSurface, off.surfaceToMesh}) {
    EXPECT_LE(x, delta * (1 + 1e-9));
    EXPECT_GE(x, 0.99 * delta);
  }
}

// The largest angle between the normals of two triangles sharing an edge, over the edges not
// `excluded(a, b)`: every pair of triangles around an edge, from an edge -> triangles map.
template <typename Excluded>
double NeighbourNormalAngle(const Mesh& m, Excluded excluded) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<Vec3>> around;
  for (const Triangle& t : m.triangles) {
    const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      around[{std::min(a, b), std::max(a, b)}].push_back(n);
    }
  }
  double worst = 0.0;
  for (const auto& [edge, normals] : around) {
    if (excluded(edge.first, edge.second)) continue;
    for (std::size_t i = 0; i < normals.size(); ++i)
      for (std::size_t j = i + 1; j < normals.size(); ++j)
        worst = std::max(worst, std::atan2(normals[i].cross(normals[j]).norm(), normals[i].dot(normals[j])));
  }
  return worst;
}

double NeighbourNormalAngle(const Mesh& m) {
  return NeighbourNormalAngle(m, [](std::uint32_t, std::uint32_t) { return false; });
}

// Limit meshes are uniform or adaptive: what is asserted here holds for either (the tolerance
// met, more triangles for a tighter angle, the finest level present from FinestLevel).

TEST(SubdivisionAngle, TightAngleLimitRefinesBeyondTheChordalLevel) {
  // Given the cube at a loose chordal tolerance, when the limit is tessellated with the angle
  // limit off and at 30, 10 and 5 degrees, then each result meets the chordal tolerance, the
  // reported angleError is the largest neighbouring-normal angle measured over the output mesh
  // and within the limit, a limit the previous (looser) result misses takes strictly more
  // triangles, one it meets no fewer, and the angle-free mesh misses 10 and 5 degrees (so the
  // angle, not the chord, decided those).
  const double chordal = 1e-2;
  const Tessellated free = SubdivisionLimit(Cube(), Tolerance::Chordal(chordal));
  EXPECT_LE(free.chordalError, chordal);
  EXPECT_NEAR(free.angleError, NeighbourNormalAngle(free.mesh), 1e-12);
  std::printf("angle off  finest level %d triangles %6zu bound %.3e angleError %.2f deg\n", FinestLevel(Cube(), free.mesh),
              free.mesh.TriangleCount(), free.chordalError, free.angleError * 180 / M_PI);
  const Tessellated* previous = &free;
  std::vector<Tessellated> results;
  results.reserve(3);
  for (double degrees : {30.0, 10.0, 5.0}) {
    const Tolerance tol{chordal, degrees * M_PI / 180};
    const auto start = std::chrono::steady_clock::now();
    results.push_back(SubdivisionLimit(Cube(), tol));
    const Tessellated& t = results.back();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("angle %2.0f   finest level %d triangles %6zu bound %.3e angleError %.2f deg  %.1f ms\n", degrees,
                FinestLevel(Cube(), t.mesh), t.mesh.TriangleCount(), t.chordalError, t.angleError * 180 / M_PI, ms);
    EXPECT_LE(t.chordalError, chordal);
    const double measured = NeighbourNormalAngle(t.mesh);
    EXPECT_NEAR(t.angleError, measured, 1e-12) << degrees;
    EXPECT_LE(measured, tol.angle) << degrees;
    if (NeighbourNormalAngle(previous->mesh) > tol.angle) {
      EXPECT_GT(t.mesh.TriangleCount(), previous->mesh.TriangleCount()) << degrees;
    } else {
      EXPECT_GE(t.mesh.TriangleCount(), previous->mesh.TriangleCount()) << degrees;
    }
    if (degrees < 20) {
      EXPECT_GT(NeighbourNormalAngle(free.mesh), tol.angle) << degrees;
    }
    previous = &t;
  }
}

TEST(SubdivisionAngle, SharpCreaseEdgesAreLeftOut) {
  // Given the cube with its top square infinitely sharp (the facets across it stay ~90 degrees
  // apart at every level), when the limit is tessellated with a 10 degree limit, then
  // angleError is the largest angle over the edges off the crease (the crease's limit lies in
  // the top plane z = 1, which stays flat) and within the limit, while the crease itself is
  // near a right angle; the angle is met, not given up at the floor (the crease counted would
  // refine its cells to the floor, as fine as the chordal tolerance eps::kAngleRefineFloor ·
  // tol.chordal needs, or to the cap, level 9); and the angle forces more than the chord alone,
  // whose mesh misses it off the crease.
  SubdivisionOptions creased;
  creased.creases = {{4, 5, 10.0}, {5, 7, 10.0}, {7, 6, 10.0}, {6, 4, 10.0}};
  const Tolerance tol{3e-2, 10 * M_PI / 180};
  const Tessellated t = SubdivisionLimit(Cube(), tol, creased);
  const int finest = FinestLevel(Cube(), t.mesh, creased, 9);
  const Tessellated atFloor = SubdivisionLimit(Cube(), Tolerance::Chordal(eps::kAngleRefineFloor * tol.chordal), creased);
  const int floorLevel = FinestLevel(Cube(), atFloor.mesh, creased, 9);
  EXPECT_LT(finest, floorLevel);
  EXPECT_LT(finest, 9);
  auto onTop = [](const Mesh& m) {
    return [&m](std::uint32_t a, std::uint32_t b) {
      return std::abs(m.positions[a].z() - 1) < 1e-9 && std::abs(m.positions[b].z() - 1) < 1e-9;
    };
  };
  const double offCrease = NeighbourNormalAngle(t.mesh, onTop(t.mesh));
  EXPECT_NEAR(t.angleError, offCrease, 1e-12);
  EXPECT_LE(t.angleError, tol.angle);
  EXPECT_GT(NeighbourNormalAngle(t.mesh), M_PI / 3);
  const Tessellated chordalOnly = SubdivisionLimit(Cube(), Tolerance::Chordal(tol.chordal), creased);
  EXPECT_GT(NeighbourNormalAngle(chordalOnly.mesh, onTop(chordalOnly.mesh)), tol.angle);
  EXPECT_GT(t.mesh.TriangleCount(), chordalOnly.mesh.TriangleCount());
  std::printf("creased cube 10 deg finest level %d (chordal alone %d, at the floor %d) triangles %zu angleError %.2f deg, "
              "crease %.1f deg\n",
              finest, FinestLevel(Cube(), chordalOnly.mesh, creased), floorLevel, t.mesh.TriangleCount(),
              t.angleError * 180 / M_PI, NeighbourNormalAngle(t.mesh) * 180 / M_PI);
}

TEST(SubdivisionAngle, AFoldStopsAtTheFloor) {
  // Given a sheet folded back on itself (its control rows symmetric about the middle, so the
  // limit retraces itself there and the facets across the fold face opposite ways at every
  // level), when tessellated with a 10 degree limit, then refinement goes past what the chord
  // needs but stops at the floor: no cell finer than the chordal tolerance
  // eps::kAngleRefineFloor · tol.chordal needs, far from the cap (level 9); and it reports the
  // angle it could not meet.
  PolygonMesh fold;
  const double x[] = {0.0, 1.0, 1.6, 1.0, 0.0}, z[] = {0.0, 0.4, 0.5, 0.4, 0.0};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) fold.positions.emplace_back(x[i], j, z[i] + 0.1 * j * j);
  for (std::uint32_t i = 0; i < 4; ++i)
    for (std::uint32_t j = 0; j < 3; ++j) fold.faces.push_back({4 * i + j, 4 * (i + 1) + j, 4 * (i + 1) + j + 1, 4 * i + j + 1});
  const Tolerance tol{1e-1, 10 * M_PI / 180};
  const Tessellated t = SubdivisionLimit(fold, tol);
  const int finest = FinestLevel(fold, t.mesh, {}, 9);
  const int chordLevel = FinestLevel(fold, SubdivisionLimit(fold, Tolerance::Chordal(tol.chordal)).mesh);
  const int floorLevel = FinestLevel(fold, SubdivisionLimit(fold, Tolerance::Chordal(eps::kAngleRefineFloor * tol.chordal)).mesh);
  std::printf("fold 10 deg finest level %d (chord %d, floor %d) triangles %zu bound %.3e angleError %.1f deg\n", finest,
              chordLevel, floorLevel, t.mesh.TriangleCount(), t.chordalError, t.angleError * 180 / M_PI);
  EXPECT_GT(finest, chordLevel);
  EXPECT_LE(finest, floorLevel);
  EXPECT_LT(finest, 9);
  EXPECT_LE(t.chordalError, tol.chordal);
  EXPECT_NEAR(t.angleError, NeighbourNormalAngle(t.mesh), 1e-12);
  EXPECT_GT(t.angleError, tol.angle);
}

}  // namespace
}  // namespace gestalt
