// SubdivisionLimit refined where the surface needs it: flat regions keep few triangles, cells
// of different size meet without cracks (closed cages stay closed oriented 2-manifolds, open
// ones keep exactly the limit's boundary), the bound holds both ways against the exact limit,
// and the same cage gives the same mesh. Written before the adaptive refinement (the first test
// fails on a uniform one); the others hold for any correct tessellation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <utility>
#include <vector>

#include "kernel/mesh/validate.h"
#include "kernel/surface/subdivision.h"
#include "surface/subdivision_support.h"

namespace gestalt {
namespace {

using test::FinestLevel;

// A 10 x 10 sheet of unit quads in z = 0 with its vertex (5, 5) raised to z = 1. The limit over
// a face is a bicubic B-spline of the face's 4 x 4 neighbourhood (phantom points across the
// boundary are combinations of boundary points), so it is exactly z = 0 on every face whose
// neighbourhood leaves out the raised vertex: all but faces 3..6 x 3..6.
PolygonMesh BumpSheet() {
  return test::Grid(11, [](int i, int j) { return i == 5 && j == 5 ? 1.0 : 0.0; });
}
bool BumpFace(int i, int j) { return i >= 3 && i <= 6 && j >= 3 && j <= 6; }

// The cube with its corner (1, 1, 1) pulled outward by 0.5.
PolygonMesh PulledCube() {
  PolygonMesh c = test::Cube();
  c.positions[7] += 0.5 * Vec3(1, 1, 1).normalized();
  return c;
}

// The octahedron with its top vertex pulled up by 0.5 (Loop).
PolygonMesh PulledOctahedron() {
  PolygonMesh c = test::Octahedron();
  c.positions[4].z() += 0.5;
  return c;
}

// An open hexagonal tube: rings of 6 vertices at z = 0, 1, 2, 3 (radii 1, 1.4, 0.8, 1.1), 18
// quads facing outward. Its rim vertices are regular boundary vertices (valence 3); the limit's
// boundary, the B-spline of each rim, lies exactly in z = 0 resp. z = 3, and every other limit
// point strictly between (each has a positive weight on a vertex off the rim).
PolygonMesh Tube() {
  PolygonMesh c;
  const double radius[] = {1.0, 1.4, 0.8, 1.1};
  for (int z = 0; z < 4; ++z)
    for (int k = 0; k < 6; ++k)
      c.positions.emplace_back(radius[z] * std::cos(M_PI * k / 3), radius[z] * std::sin(M_PI * k / 3), static_cast<double>(z));
  for (std::uint32_t z = 0; z < 3; ++z)
    for (std::uint32_t k = 0; k < 6; ++k) {
      const std::uint32_t a = 6 * z + k, b = 6 * z + (k + 1) % 6;
      c.faces.push_back({a, b, b + 6, a + 6});
    }
  return c;
}

// The 4 x 4 sheet of heights as Loop triangles, with an infinitely sharp crease along its row
// i = 1 (vertices 4-5-6-7, from boundary to boundary).
struct LoopCreasedSheet {
  PolygonMesh cage = test::Sheet(true);
  SubdivisionOptions options{.scheme = SubdivisionScheme::kLoop, .creases = {{4, 5, 10.0}, {5, 6, 10.0}, {6, 7, 10.0}}};
};

struct EdgeUse {
  int forward = 0;   // triangles traversing it from the smaller index to the larger
  int backward = 0;  // the other way
};

// Every undirected edge of the mesh with the triangles using it, and the vertices used.
struct Topology {
  std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeUse> edges;
  std::size_t vertices = 0;
  long Euler(const Mesh& m) const {
    return static_cast<long>(vertices) - static_cast<long>(edges.size()) + static_cast<long>(m.TriangleCount());
  }
};
Topology TopologyOf(const Mesh& m) {
  Topology t;
  std::vector<char> used(m.positions.size(), 0);
  for (const Triangle& tri : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      EdgeUse& e = t.edges[std::minmax(a, b)];
      ++(a < b ? e.forward : e.backward);
      used[a] = 1;
    }
  for (char u : used) t.vertices += static_cast<std::size_t>(u);
  return t;
}

// Vertex normals unit and on the outer side of every triangle at the vertex.
void ExpectNormalsAgreeWithTriangles(const Mesh& m, const std::string& what) {
  ASSERT_EQ(m.normals.size(), m.positions.size()) << what;
  std::size_t notUnit = 0, inward = 0;
  for (const Triangle& t : m.triangles) {
    const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    for (std::uint32_t v : t) {
      notUnit += std::abs(m.normals[v].norm() - 1.0) > 1e-12;
      inward += !(m.normals[v].dot(n) > 0.0);
    }
  }
  EXPECT_EQ(notUnit, 0u) << what;
  EXPECT_EQ(inward, 0u) << what;
}

TEST(SubdivisionAdaptive, FlatRegionsGetFewTriangles) {
  // Given the bump sheet at 1e-3, when its limit is tessellated, then every triangle over a
  // face away from the bump lies exactly in z = 0; such a face (but the sheet's corners, see
  // below) has at most 12 triangles (2 for one cell; 4 + k for one cell fanned to k vertices of
  // finer cells on its sides, as next to a sheet corner), one sharing an edge with the bump at
  // most 3 + 2^L (one cell fanned from its centre to the finest edge points the bump's side can
  // have, L the mesh's finest level); and the whole mesh has fewer than a quarter of the
  // triangles of the uniform mesh at level L (2 · 100 · 4^L: the bump is 16 of the 100 faces).
  const PolygonMesh cage = BumpSheet();
  const Tessellated t = SubdivisionLimit(cage, Tolerance::Chordal(1e-3));
  int perFace[10][10] = {};
  std::size_t offPlane = 0;
  for (const Triangle& tri : t.mesh.triangles) {
    const Vec3 c = (t.mesh.positions[tri[0]] + t.mesh.positions[tri[1]] + t.mesh.positions[tri[2]]) / 3;
    const int i = std::clamp(static_cast<int>(std::floor(c.x())), 0, 9), j = std::clamp(static_cast<int>(std::floor(c.y())), 0, 9);
    if (BumpFace(i, j)) continue;
    ++perFace[i][j];
    for (std::uint32_t v : tri) offPlane += t.mesh.positions[v].z() != 0.0;
  }
  int away = 0, beside = 0;  // the most triangles on a flat face away from / beside the bump
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      if (BumpFace(i, j)) continue;
      // The sheet's four corner faces are left out: a valence-2 boundary corner is an
      // irregular point whose limit parametrisation shrinks at a rate other than 1/2, so the
      // parameter-wise bound of the cell at it falls only linearly with its size (the
      // surface there is flat: the error is tangential) and that cell splits to ~12 levels.
      if ((i == 0 || i == 9) && (j == 0 || j == 9)) continue;
      const bool besideBump = BumpFace(i - 1, j) || BumpFace(i + 1, j) || BumpFace(i, j - 1) || BumpFace(i, j + 1);
      int& worst = besideBump ? beside : away;
      worst = std::max(worst, perFace[i][j]);
    }
  const int finest = FinestLevel(cage, t.mesh);
  const std::size_t uniform = std::size_t{200} << (2 * finest);
  std::printf("bump sheet 1e-3: %zu triangles (uniform at the finest level %d: %zu), on a flat face at most %d (%d beside the "
              "bump), bound %.3e\n",
              t.mesh.TriangleCount(), finest, uniform, away, beside, t.chordalError);
  EXPECT_LE(t.chordalError, 1e-3);
  EXPECT_EQ(offPlane, 0u);
  EXPECT_LE(away, 12);
  EXPECT_LE(beside, 3 + (1 << finest));
  EXPECT_LT(4 * t.mesh.TriangleCount(), uniform);
}

TEST(SubdivisionAdaptive, ClosedCagesGiveClosedOrientedManifolds) {
  // Given closed cages (a cube with a corner pulled out, a pentagonal prism: its n-gons make
  // level 1 the base, a Loop octahedron with a vertex pulled), when tessellated at 3e-2 and
  // 3e-3, then the mesh is a valid solid (closed, manifold, outward, no degenerate or
  // self-intersecting triangles), every edge is in exactly two triangles that traverse it
  // opposite ways (no crack, no T-junction: a hanging vertex leaves an edge with one), its
  // Euler characteristic is 2 (a sphere), and the vertex normals are unit and outward.
  const SubdivisionOptions loop{.scheme = SubdivisionScheme::kLoop};
  const std::vector<std::pair<const char*, std::pair<PolygonMesh, SubdivisionOptions>>> cages = {
      {"pulled cube", {PulledCube(), {}}},
      {"pentagonal prism", {test::PentagonalPrism(), {}}},
      {"pulled Loop octahedron", {PulledOctahedron(), loop}}};
  for (const auto& [name, c] : cages) {
    for (double tol : {3e-2, 3e-3}) {
      const std::string what = std::string(name) + " at " + std::to_string(tol);
      const Tessellated t = SubdivisionLimit(c.first, Tolerance::Chordal(tol), c.second);
      const ValidationReport v = Validate(t.mesh);
      EXPECT_TRUE(v.ValidSolid()) << what << ": open " << v.Count(DefectKind::kOpenEdge) << ", non-manifold "
                                  << v.Count(DefectKind::kNonManifoldEdge) << ", inconsistent "
                                  << v.Count(DefectKind::kInconsistentOrientation) << ", degenerate "
                                  << v.Count(DefectKind::kDegenerateTriangle) << ", self-intersecting "
                                  << v.Count(DefectKind::kSelfIntersection);
      const Topology topo = TopologyOf(t.mesh);
      std::size_t bad = 0;
      for (const auto& [edge, use] : topo.edges) bad += use.forward != 1 || use.backward != 1;
      EXPECT_EQ(bad, 0u) << what;
      EXPECT_EQ(topo.Euler(t.mesh), 2) << what;
      ExpectNormalsAgreeWithTriangles(t.mesh, what);
    }
  }
}

TEST(SubdivisionAdaptive, OpenCagesKeepExactlyTheLimitBoundary) {
  // Given the open hexagonal tube, when tessellated at 3e-2 and 3e-3, then an edge is in one
  // triangle exactly when both its ends are on a rim's plane (z = 0 or z = 3: the limit's
  // boundary), in two traversing it opposite ways otherwise, never in more; the mesh is an
  // annulus (Euler characteristic 0). Given the 4 x 4 sheet of heights (Catmull-Clark, and the
  // Loop sheet with a sharp crease; at 3e-2 and 1e-2), the mesh is a disc (Euler characteristic
  // 1), every edge in one or two triangles (two: opposite ways). Vertex normals unit and on
  // each triangle's side.
  const PolygonMesh tube = Tube();
  for (double tol : {3e-2, 3e-3}) {
    const std::string what = "tube at " + std::to_string(tol);
    const Tessellated t = SubdivisionLimit(tube, Tolerance::Chordal(tol));
    auto onRim = [&](std::uint32_t v) {
      const double z = t.mesh.positions[v].z();
      return std::abs(z) <= 1e-12 || std::abs(z - 3) <= 1e-12;
    };
    const Topology topo = TopologyOf(t.mesh);
    std::size_t bad = 0, boundary = 0;
    for (const auto& [edge, use] : topo.edges) {
      const bool rim = onRim(edge.first) && onRim(edge.second);
      boundary += rim;
      bad += rim ? use.forward + use.backward != 1 : use.forward != 1 || use.backward != 1;
    }
    EXPECT_EQ(bad, 0u) << what;
    EXPECT_GE(boundary, 12u) << what;  // at least the rims' 6 + 6 cage edges
    EXPECT_EQ(topo.Euler(t.mesh), 0) << what;
    const ValidationReport v = Validate(t.mesh);
    EXPECT_TRUE(v.manifold && v.oriented) << what;
    EXPECT_EQ(v.Count(DefectKind::kDegenerateTriangle), 0u) << what;
    ExpectNormalsAgreeWithTriangles(t.mesh, what);
  }
  const LoopCreasedSheet loop;
  const std::vector<std::pair<const char*, std::pair<PolygonMesh, SubdivisionOptions>>> sheets = {
      {"sheet", {test::Sheet(), {}}}, {"creased Loop sheet", {loop.cage, loop.options}}};
  for (const auto& [name, c] : sheets) {
    for (double tol : {3e-2, 1e-2}) {
      const std::string what = std::string(name) + " at " + std::to_string(tol);
      const Tessellated t = SubdivisionLimit(c.first, Tolerance::Chordal(tol), c.second);
      const Topology topo = TopologyOf(t.mesh);
      std::size_t bad = 0;
      for (const auto& [edge, use] : topo.edges) bad += use.forward > 1 || use.backward > 1 || use.forward + use.backward == 0;
      EXPECT_EQ(bad, 0u) << what;
      EXPECT_EQ(topo.Euler(t.mesh), 1) << what;
      const ValidationReport v = Validate(t.mesh);
      EXPECT_TRUE(v.manifold && v.oriented) << what;
      EXPECT_EQ(v.Count(DefectKind::kDegenerateTriangle), 0u) << what;
      ExpectNormalsAgreeWithTriangles(t.mesh, what);
    }
  }
}

TEST(SubdivisionAdaptive, BoundHoldsBothWays) {
  // Given the closed cages above, the tube, the Loop sheet with boundary and a sharp crease, and
  // the bump sheet (cells of very different size side by side), when tessellated, then the
  // exact limit (MeasureLimitMesh 2 levels finer than the finest cells) is within the reported
  // bound both ways, and the bound within the tolerance.
  const LoopCreasedSheet loop;
  const SubdivisionOptions loopOnly{.scheme = SubdivisionScheme::kLoop};
  for (double tol : {3e-2, 3e-3}) {
    test::ExpectBoundHoldsBothWays("pulled cube", PulledCube(), {}, tol);
    test::ExpectBoundHoldsBothWays("pentagonal prism", test::PentagonalPrism(), {}, tol);
    test::ExpectBoundHoldsBothWays("pulled Loop octahedron", PulledOctahedron(), loopOnly, tol);
    test::ExpectBoundHoldsBothWays("tube", Tube(), {}, tol);
  }
  // The Loop sheet at 3e-2 and 1e-2 (its boundary faces are bounded through their hulls: 3 s at
  // 1e-2, 7 s at 3e-3 uniformly), the bump sheet at 3e-2 (the reference 100 · 4^(L+2) quads).
  for (double tol : {3e-2, 1e-2}) test::ExpectBoundHoldsBothWays("creased Loop sheet", loop.cage, loop.options, tol);
  test::ExpectBoundHoldsBothWays("bump sheet", BumpSheet(), {}, 3e-2);
}

TEST(SubdivisionAdaptive, SameCageSameMesh) {
  // Given a cage (the pulled cube at 3e-3, the bump sheet and the creased Loop sheet at 3e-2,
  // all with a 10 degree angle limit), when tessellated twice, then the two meshes are bitwise
  // the same (positions, triangles, normals) with the same reported errors.
  const LoopCreasedSheet loop;
  struct Case {
    PolygonMesh cage;
    SubdivisionOptions options;
    double chordal;
  };
  const std::vector<Case> cases = {{PulledCube(), {}, 3e-3}, {BumpSheet(), {}, 3e-2}, {loop.cage, loop.options, 3e-2}};
  for (const auto& [cage, options, chordal] : cases) {
    const Tolerance tol{chordal, 10 * M_PI / 180};
    const Tessellated a = SubdivisionLimit(cage, tol, options), b = SubdivisionLimit(cage, tol, options);
    ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
    ASSERT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
    ASSERT_EQ(a.mesh.normals.size(), b.mesh.normals.size());
    EXPECT_EQ(std::memcmp(a.mesh.positions.data(), b.mesh.positions.data(), a.mesh.positions.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(a.mesh.triangles.data(), b.mesh.triangles.data(), a.mesh.triangles.size() * sizeof(Triangle)), 0);
    EXPECT_EQ(std::memcmp(a.mesh.normals.data(), b.mesh.normals.data(), a.mesh.normals.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(&a.chordalError, &b.chordalError, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.angleError, &b.angleError, sizeof(double)), 0);
  }
}

}  // namespace
}  // namespace gestalt
