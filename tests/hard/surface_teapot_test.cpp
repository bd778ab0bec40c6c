// Hard case: the teapot's collapsed edges (lid and bottom) and crack-free seams.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "io/bpt_reader.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/patch_mesh.h"
#include "surface/surface_test_support.h"

namespace gestalt {
namespace {

std::vector<BezierSurface> Teapot() {
  const std::string path = test::TeapotPath();
  if (path.empty()) return {};
  return ReadBpt(path);
}

TEST(SurfaceTeapot, CollapsedEdgesHaveFiniteUnitNormals) {
  const auto patches = Teapot();
  if (patches.empty()) GTEST_SKIP() << "teapot.bpt not found";
  int collapsed = 0;
  for (const BezierSurface& p : patches) {
    for (int e = 0; e < 4; ++e) {
      const auto c = p.EdgeHomogeneous(e);
      bool same = true;
      for (const Vec4& q : c) same = same && q == c.front();
      if (!same) continue;
      ++collapsed;
      for (int k = 0; k <= 20; ++k) {
        const double t = k / 20.0;
        const double u = (e == 0 || e == 2) ? t : (e == 1 ? 1.0 : 0.0);
        const double v = (e == 1 || e == 3) ? t : (e == 2 ? 1.0 : 0.0);
        const Vec3 n = p.Normal(u, v);
        ASSERT_TRUE(n.allFinite());
        EXPECT_NEAR(n.norm(), 1.0, 1e-12);
        // The limit: the normal just inside the patch agrees.
        const Vec3 inside = p.Normal(u + (0.5 - u) * 1e-7, v + (0.5 - v) * 1e-7);
        EXPECT_GT(n.dot(inside), 1.0 - 1e-5);
      }
    }
  }
  EXPECT_EQ(collapsed, 8);  // lid patches 21-24 and bottom 29-32 (README)
}

TEST(SurfaceTeapot, NeighbouringPatchesMeet) {
  const auto patches = Teapot();
  if (patches.empty()) GTEST_SKIP() << "teapot.bpt not found";
  // Shared edges, found independently: equal boundary control points either way round.
  auto key = [](std::vector<Vec4> c) {
    std::vector<Vec4> r(c.rbegin(), c.rend());
    auto lex = [](const std::vector<Vec4>& a, const std::vector<Vec4>& b) {
      return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](const Vec4& x, const Vec4& y) {
        return std::lexicographical_compare(x.data(), x.data() + 4, y.data(), y.data() + 4);
      });
    };
    return lex(r, c) ? r : c;
  };
  std::map<std::vector<double>, int> uses;
  auto flat = [](const std::vector<Vec4>& c) {
    std::vector<double> f;
    for (const Vec4& q : c) for (int k = 0; k < 4; ++k) f.push_back(q[k] + 0.0);
    return f;
  };
  for (const BezierSurface& p : patches)
    for (int e = 0; e < 4; ++e) ++uses[flat(key(p.EdgeHomogeneous(e)))];
  for (double tol : {1e-2, 1e-3}) {
    const PatchMeshResult r = TessellatePatches(patches, Tolerance::Chordal(tol));
    const Mesh& m = r.tessellated.mesh;
    EXPECT_LE(r.tessellated.chordalError, tol);
    for (const Vec3& n : m.normals) {
      ASSERT_TRUE(n.allFinite());
      ASSERT_NEAR(n.norm(), 1.0, 1e-12);
    }
    // Every open edge of the mesh lies on a patch side that no other patch shares.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edgeCount;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edgeFace;
    for (std::size_t f = 0; f < m.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        auto a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
        auto e = std::minmax(a, b);
        ++edgeCount[e];
        edgeFace[e] = m.faceIds[f];
      }
    std::size_t open = 0;
    for (const auto& [e, n] : edgeCount) {
      EXPECT_LE(n, 2);
      if (n != 1) continue;
      ++open;
      const std::uint32_t p = edgeFace[e];
      const PatchGrid& g = r.grids[p];
      const auto& ids = r.gridVertices[p];
      const std::size_t nu = g.u.size(), nv = g.v.size();
      bool onFreeSide = false;
      for (int side = 0; side < 4 && !onFreeSide; ++side) {
        if (uses[flat(key(patches[p].EdgeHomogeneous(side)))] > 1) continue;  // shared: must not be open
        std::set<std::uint32_t> sideIds;
        const std::size_t len = (side == 0 || side == 2) ? nu : nv;
        for (std::size_t t = 0; t < len; ++t) {
          const std::size_t i = side == 0 || side == 2 ? t : (side == 1 ? nu - 1 : 0);
          const std::size_t j = side == 1 || side == 3 ? t : (side == 2 ? nv - 1 : 0);
          sideIds.insert(ids[i * nv + j]);
        }
        onFreeSide = sideIds.count(e.first) && sideIds.count(e.second);
      }
      EXPECT_TRUE(onFreeSide) << "open edge " << e.first << "-" << e.second << " on a shared side of patch " << p;
    }
    EXPECT_GT(open, 0u);  // the teapot is not closed (rim, lid rim, spout, handle ends)
  }
}

TEST(SurfaceTeapot, OpenBoundaryAndTouchingVertexAreTheData) {
  // Given the teapot's patches (0-3 rim, 4-11 body, 12-15 handle, 16-19 spout, 20-27 lid,
  // 28-31 bottom), tessellated,
  const auto patches = Teapot();
  if (patches.empty()) GTEST_SKIP() << "teapot.bpt not found";
  const PatchMeshResult r = TessellatePatches(patches, Tolerance::Chordal(1e-2));
  const Mesh& m = r.tessellated.mesh;
  // then the open edges form exactly the data's six free boundary curves, each the free sides
  // of its patches: the rim's inner edge (r = 1.4, z = 2.4) and the lid's outer edge (r = 1.3,
  // z = 2.4) with the ring between them left open, the spout's base (x = 1.7, inside the body)
  // and mouth (z = 2.4), and the handle's two ends (against the body).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> face;
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const auto e = std::minmax(m.triangles[f][k], m.triangles[f][(k + 1) % 3]);
      ++uses[e];
      face[e] = m.faceIds[f];
    }
  std::map<std::uint32_t, std::uint32_t> parent;
  std::function<std::uint32_t(std::uint32_t)> find = [&](std::uint32_t x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (const auto& [e, n] : uses) {
    ASSERT_LE(n, 2);
    if (n != 1) continue;
    parent.emplace(e.first, e.first);
    parent.emplace(e.second, e.second);
    parent[find(e.first)] = find(e.second);
  }
  std::map<std::uint32_t, std::set<std::uint32_t>> loopPatches;
  std::map<std::uint32_t, std::vector<std::uint32_t>> loopVertices;
  for (const auto& [e, n] : uses) {
    if (n == 1) loopPatches[find(e.first)].insert(face[e]);
  }
  for (const auto& [v, p] : parent) loopVertices[find(v)].push_back(v);
  std::set<std::set<std::uint32_t>> found;
  for (const auto& [root, ps] : loopPatches) found.insert(ps);
  const std::set<std::set<std::uint32_t>> expected = {{0, 1, 2, 3}, {24, 25, 26, 27}, {16, 17}, {18, 19}, {12, 13}, {14, 15}};
  EXPECT_EQ(found, expected);
  for (const auto& [root, ps] : loopPatches) {
    for (std::uint32_t v : loopVertices[root]) {
      const Vec3& x = m.positions[v];
      const double radius = std::hypot(x.x(), x.y());
      if (ps.count(0)) {  // the rim's inner edge: quarter arcs from r = 1.4 (bulging 0.4% between)
        EXPECT_NEAR(x.z(), 2.4, 1e-12);
        EXPECT_TRUE(radius >= 1.4 - 1e-12 && radius <= 1.41) << radius;
      }
      if (ps.count(24)) {  // the lid's outer edge
        EXPECT_NEAR(x.z(), 2.4, 1e-12);
        EXPECT_TRUE(radius >= 1.3 - 1e-12 && radius <= 1.31) << radius;
      }
      if (ps.count(16)) {
        EXPECT_NEAR(x.x(), 1.7, 1e-12);  // the spout's base, a planar loop in the body
      }
      if (ps.count(18)) {
        EXPECT_NEAR(x.z(), 2.4, 1e-12);  // the spout's mouth
      }
    }
  }
  // The one non-manifold vertex is the data's too: the handle's lower end (patches 14 and 15)
  // ends exactly on the corner (-2, 0, 0.9) of body patches 5, 6, 9 and 10, so two sheets touch
  // in that one point. No degenerate or duplicate triangles, no edge used three times.
  const ValidationReport rep = Validate(m, {.selfIntersections = false});
  EXPECT_EQ(rep.Count(DefectKind::kNonManifoldVertex), 1u);
  EXPECT_EQ(rep.Count(DefectKind::kNonManifoldEdge), 0u);
  EXPECT_EQ(rep.Count(DefectKind::kDegenerateTriangle), 0u);
  EXPECT_EQ(rep.Count(DefectKind::kDuplicateTriangle), 0u);
  for (const Defect& d : rep.defects) {
    if (d.kind == DefectKind::kNonManifoldVertex) {
      EXPECT_EQ(m.positions[d.vertices.front()], Vec3(-2.0, 0.0, 0.9));
    }
  }
  EXPECT_EQ(patches[14].ControlPoint(3, 0), Vec3(-2.0, 0.0, 0.9));
  EXPECT_EQ(patches[15].ControlPoint(3, 3), Vec3(-2.0, 0.0, 0.9));
  EXPECT_EQ(patches[5].ControlPoint(3, 3), Vec3(-2.0, 0.0, 0.9));
}

}  // namespace
}  // namespace gestalt
