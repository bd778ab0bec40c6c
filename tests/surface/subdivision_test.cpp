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

namespace gestalt {
namespace {

PolygonMesh Cube() {
  PolygonMesh c;
  for (int i = 0; i < 8; ++i) c.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  c.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return c;
}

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

// A pentagonal prism: its two pentagons give valence-5 vertices after one step.
PolygonMesh PentagonalPrism() {
  PolygonMesh c;
  for (int z = 0; z < 2; ++z)
    for (int k = 0; k < 5; ++k) c.positions.emplace_back(std::cos(2 * M_PI * k / 5), std::sin(2 * M_PI * k / 5), 1.2 * z);
  c.faces = {{4, 3, 2, 1, 0}, {5, 6, 7, 8, 9}};
  for (std::uint32_t k = 0; k < 5; ++k) c.faces.push_back({k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k});
  return c;
}

// A 4 x 4 grid of heights: an open sheet with boundary (valence-2 corners, valence-3 sides).
PolygonMesh Sheet() {
  PolygonMesh c;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) c.positions.emplace_back(i, j, 0.4 * std::sin(1.3 * i) * std::cos(0.9 * j));
  for (std::uint32_t i = 0; i < 3; ++i)
    for (std::uint32_t j = 0; j < 3; ++j) c.faces.push_back({4 * i + j, 4 * (i + 1) + j, 4 * (i + 1) + j + 1, 4 * i + j + 1});
  return c;
}

PolygonMesh Octahedron() {
  PolygonMesh c;
  c.positions = {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)};
  c.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return c;
}

PolygonMesh Tetrahedron() {
  PolygonMesh c;
  c.positions = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
  c.faces = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  return c;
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
  return {{"cube", Cube(), {}},         {"pentagonal prism", PentagonalPrism(), {}}, {"sheet", Sheet(), {}},
          {"creased cube", Cube(), creased}, {"Loop tetrahedron", Tetrahedron(), loop}, {"Loop octahedron", Octahedron(), loop}};
}

TEST(SubdivisionBound, HoldsBothWaysAgainstTheExactLimit) {
  // Given cages with extraordinary vertices, boundaries, creases and Loop triangles, when the
  // limit is tessellated to a tolerance, then the exact limit surface (OpenSubdiv's limit
  // points 3 levels finer, at their parameters in each face) is within the reported bound both
  // ways, and the bound within the tolerance.
  for (const Case& c : BoundCases()) {
    for (double tol : {3e-2, 3e-3}) {
      const Tessellated t = SubdivisionLimit(c.cage, Tolerance::Chordal(tol), c.options);
      const LimitDeviation d = MeasureLimitMesh(c.cage, t.mesh, 2, c.options);
      std::printf("%-18s tol %.0e level %d triangles %7zu bound %.3e mesh->surf %.3e surf->mesh %.3e\n", c.name, tol, d.level,
                  t.mesh.TriangleCount(), t.chordalError, d.meshToSurface, d.surfaceToMesh);
      std::fflush(stdout);
      EXPECT_LE(t.chordalError, tol) << c.name;
      EXPECT_LE(d.meshToSurface, t.chordalError) << c.name;
      EXPECT_LE(d.surfaceToMesh, t.chordalError) << c.name;
      // Not absurdly loose: the larger measured deviation is a sizeable part of the bound.
      EXPECT_GE(std::max(d.meshToSurface, d.surfaceToMesh), 0.04 * t.chordalError) << c.name;
    }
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

// The uniform level of a Catmull-Clark limit mesh of the cube: 6 · 4^L quads, 2 triangles each.
int CubeLevel(const Mesh& m) {
  int level = 0;
  while (12u << (2 * level) < m.TriangleCount()) ++level;
  EXPECT_EQ(12u << (2 * level), m.TriangleCount());
  return level;
}

// The limit mesh of the cube at `level`, built from the public API (Refine's faces at
// LimitPoints' positions): what SubdivisionLimit returns at that level.
Mesh CubeLimitMesh(int level, const SubdivisionOptions& options = {}) {
  PolygonMesh p = Refine(Cube(), level, options);
  const std::vector<LimitPoint> limit = LimitPoints(Cube(), level, options);
  for (std::size_t v = 0; v < limit.size(); ++v) p.positions[v] = limit[v].position;
  return p.Triangulated();
}

TEST(SubdivisionAngle, TightAngleLimitRefinesBeyondTheChordalLevel) {
  // Given the cube at a loose chordal tolerance, when the limit is tessellated with the angle
  // limit off and at 30, 10 and 5 degrees, then the angle-free level is the chordal one, a tight
  // limit forces deeper levels, the reported angleError is the largest neighbouring-normal angle
  // measured over the output mesh and within the limit, and one level coarser misses it.
  const double chordal = 1e-2;
  const Tessellated free = SubdivisionLimit(Cube(), Tolerance::Chordal(chordal));
  const int chordalLevel = CubeLevel(free.mesh);
  EXPECT_LE(free.chordalError, chordal);
  EXPECT_EQ(free.angleError, NeighbourNormalAngle(free.mesh));
  std::printf("angle off  level %d triangles %6zu bound %.3e angleError %.2f deg\n", chordalLevel, free.mesh.TriangleCount(),
              free.chordalError, free.angleError * 180 / M_PI);
  int previous = chordalLevel;
  for (double degrees : {30.0, 10.0, 5.0}) {
    const Tolerance tol{chordal, degrees * M_PI / 180};
    const auto start = std::chrono::steady_clock::now();
    const Tessellated t = SubdivisionLimit(Cube(), tol);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const int level = CubeLevel(t.mesh);
    std::printf("angle %2.0f   level %d triangles %6zu bound %.3e angleError %.2f deg  %.1f ms\n", degrees, level,
                t.mesh.TriangleCount(), t.chordalError, t.angleError * 180 / M_PI, ms);
    EXPECT_LE(t.chordalError, chordal);
    const double measured = NeighbourNormalAngle(t.mesh);
    EXPECT_EQ(t.angleError, measured) << degrees;
    EXPECT_LE(measured, tol.angle) << degrees;
    EXPECT_GE(level, previous) << degrees;
    if (level > chordalLevel) {
      EXPECT_GT(NeighbourNormalAngle(CubeLimitMesh(level - 1)), tol.angle) << degrees;
    }
    previous = level;
  }
  EXPECT_GT(previous, chordalLevel);  // 5 degrees needs more than the chordal level
}

TEST(SubdivisionAngle, SharpCreaseEdgesAreLeftOut) {
  // Given the cube with its top square infinitely sharp (the facets across it stay ~90 degrees
  // apart at every level), when the limit is tessellated with a 10 degree limit, then the level
  // stops below the cap, angleError is the largest angle over the edges off the crease (the
  // crease's limit lies in the top plane z = 1, which stays flat) and within the limit, while
  // the crease itself is near a right angle.
  SubdivisionOptions creased;
  creased.creases = {{4, 5, 10.0}, {5, 7, 10.0}, {7, 6, 10.0}, {6, 4, 10.0}};
  const Tolerance tol{3e-2, 10 * M_PI / 180};
  const Tessellated t = SubdivisionLimit(Cube(), tol, creased);
  const int level = CubeLevel(t.mesh);
  // Met by the angle, not stopped by the floor (the crease counted would refine to it or the cap).
  EXPECT_LT(level, 9);
  EXPECT_GT(t.chordalError, eps::kAngleRefineFloor * tol.chordal);
  auto onTop = [&](std::uint32_t a, std::uint32_t b) {
    return std::abs(t.mesh.positions[a].z() - 1) < 1e-9 && std::abs(t.mesh.positions[b].z() - 1) < 1e-9;
  };
  const double offCrease = NeighbourNormalAngle(t.mesh, onTop);
  EXPECT_EQ(t.angleError, offCrease);
  EXPECT_LE(t.angleError, tol.angle);
  EXPECT_GT(NeighbourNormalAngle(t.mesh), M_PI / 3);
  // The angle forces a deeper level than the chord alone, and one level coarser misses it.
  const Tessellated chordalOnly = SubdivisionLimit(Cube(), Tolerance::Chordal(tol.chordal), creased);
  EXPECT_GT(level, CubeLevel(chordalOnly.mesh));
  if (level > CubeLevel(chordalOnly.mesh)) {
    const Mesh coarser = CubeLimitMesh(level - 1, creased);
    auto onTopCoarser = [&](std::uint32_t a, std::uint32_t b) {
      return std::abs(coarser.positions[a].z() - 1) < 1e-9 && std::abs(coarser.positions[b].z() - 1) < 1e-9;
    };
    EXPECT_GT(NeighbourNormalAngle(coarser, onTopCoarser), tol.angle);
  }
  std::printf("creased cube 10 deg level %d (chordal alone %d) triangles %zu angleError %.2f deg, crease %.1f deg\n", level,
              CubeLevel(chordalOnly.mesh), t.mesh.TriangleCount(), t.angleError * 180 / M_PI,
              NeighbourNormalAngle(t.mesh) * 180 / M_PI);
}


TEST(SubdivisionAngle, AFoldStopsAtTheFloor) {
  // Given a sheet folded back on itself (its control rows symmetric about the middle, so the
  // limit retraces itself there and the facets across the fold face opposite ways at every
  // level), when tessellated with a 10 degree limit, then refinement stops once the proven bound
  // is within eps::kAngleRefineFloor of the tolerance and reports the angle it could not meet.
  PolygonMesh fold;
  const double x[] = {0.0, 1.0, 1.6, 1.0, 0.0}, z[] = {0.0, 0.4, 0.5, 0.4, 0.0};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) fold.positions.emplace_back(x[i], j, z[i] + 0.1 * j * j);
  for (std::uint32_t i = 0; i < 4; ++i)
    for (std::uint32_t j = 0; j < 3; ++j) fold.faces.push_back({4 * i + j, 4 * (i + 1) + j, 4 * (i + 1) + j + 1, 4 * i + j + 1});
  const Tolerance tol{1e-1, 10 * M_PI / 180};
  const Tessellated t = SubdivisionLimit(fold, tol);
  int level = 0;  // 12 quads, 2 triangles each, times 4^level
  while (24u << (2 * level) < t.mesh.TriangleCount()) ++level;
  std::printf("fold 10 deg level %d triangles %zu bound %.3e angleError %.1f deg\n", level, t.mesh.TriangleCount(),
              t.chordalError, t.angleError * 180 / M_PI);
  EXPECT_LT(level, 9);
  EXPECT_LE(t.chordalError, eps::kAngleRefineFloor * tol.chordal);
  EXPECT_EQ(t.angleError, NeighbourNormalAngle(t.mesh));
  EXPECT_GT(t.angleError, tol.angle);
}

}  // namespace
}  // namespace gestalt
