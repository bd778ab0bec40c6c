// Hard case: the teapot's collapsed edges (lid and bottom) and crack-free seams.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace gestalt
