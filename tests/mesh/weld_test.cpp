#include <gtest/gtest.h>

#include <random>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/mesh/weld.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

// The cube as a soup: every triangle with its own three vertices (as STL stores it).
Mesh Soup(const Mesh& m) {
  Mesh s;
  for (const Triangle& t : m.triangles) {
    const auto base = static_cast<std::uint32_t>(s.positions.size());
    for (std::uint32_t v : t) s.positions.push_back(m.positions[v]);
    s.triangles.push_back({base, base + 1, base + 2});
  }
  return s;
}

TEST(Weld, ExactWeldOfASoupRestoresTheClosedCube) {
  const Mesh soup = Soup(testing::UnitCube());
  EXPECT_FALSE(Validate(soup).closed);
  const WeldResult w = Weld(soup);
  EXPECT_EQ(w.mesh.VertexCount(), 8u);
  EXPECT_EQ(w.mergedVertices, 36u - 8u);
  EXPECT_TRUE(Validate(w.mesh).ValidSolid());
}

TEST(Weld, MinusZeroAndPlusZeroAreOnePosition) {
  PositionWelder welder;
  EXPECT_EQ(welder.Insert({0.0, 1, 2}), 0u);
  EXPECT_EQ(welder.Insert({-0.0, 1, 2}), 0u);
  EXPECT_EQ(welder.Insert({1e-300, 1, 2}), 1u);
}

TEST(Weld, WelderMatchesAMapThroughManyRehashes) {
  // Given a stream with many repeats (and signed zeros), the open-addressing welder gives the
  // indices a plain map of first appearances gives, while growing from a tiny table.
  std::mt19937_64 rng(42);
  PositionWelder welder(3);
  std::vector<Vec3> firsts;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 p(static_cast<double>(rng() % 17) - 8, static_cast<double>(rng() % 13) * 0.1,
                 (rng() % 5) == 0 ? -0.0 : static_cast<double>(rng() % 11));
    std::uint32_t expected = static_cast<std::uint32_t>(firsts.size());
    for (std::size_t k = 0; k < firsts.size(); ++k)
      if (firsts[k] == p) expected = static_cast<std::uint32_t>(k);
    if (expected == firsts.size()) firsts.push_back(p);
    ASSERT_EQ(welder.Insert(p), expected) << i;
  }
  EXPECT_EQ(welder.TakePositions(), firsts);
}

TEST(Weld, EpsilonWeldMergesJitteredCopiesAndDropsCollapsedTriangles) {
  // Given a soup whose vertices are jittered by at most 1e-9, when welded at 1e-7, then the
  // cube comes back; a sliver triangle narrower than epsilon collapses and is dropped.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> j(-1e-9, 1e-9);
  Mesh soup = Soup(testing::UnitCube());
  for (Vec3& p : soup.positions) p += Vec3(j(rng), j(rng), j(rng));
  soup.positions.push_back({0.5, 0.5, 0.5});
  soup.positions.push_back({0.5 + 1e-8, 0.5, 0.5});
  soup.positions.push_back({2, 2, 2});
  soup.triangles.push_back({36, 37, 38});
  const WeldResult w = Weld(soup, 1e-7);
  EXPECT_EQ(w.droppedTriangles, 1u);
  EXPECT_EQ(w.mesh.TriangleCount(), 12u);
  EXPECT_EQ(ComputeTopology(w.mesh).genus, 0);
  EXPECT_THROW(Weld(soup, -1.0), InvalidInput);
}

}  // namespace
}  // namespace gestalt
