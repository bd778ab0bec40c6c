// The Menger sponge by CSG: a cube minus the bars of every level (DESIGN.md, STYLE.md: the
// genus is the invariant Manifold's tests assert: 1:5, 2:81, 3:1409, 4:26433). Level 4 is its
// own test (~75 s and 670 MB on a quiet machine here) so ctest runs it beside the others.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

// Sponge of side 3^level (integer coordinates: every constructed point is exact): the cube
// minus, for each level k and axis, the bars through the holes of the Sierpinski carpet of
// that level (bars inside an earlier hole are left out; the rest are pairwise disjoint).
CsgTree Sponge(int level) {
  const double side = std::pow(3.0, level);
  const Solid cube(Box(Vec3::Constant(side)));
  std::vector<CsgTree> bars;
  for (int k = 1; k <= level; ++k) {
    const double cell = side / std::pow(3.0, k);
    const int n = static_cast<int>(std::pow(3.0, k - 1));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        bool inHole = false;  // (i, j) inside a hole of a coarser level
        for (int a = i, b = j; a > 0 || b > 0; a /= 3, b /= 3)
          if (a % 3 == 1 && b % 3 == 1) inHole = true;
        if (inHole) continue;
        const Vec3 size(cell, cell, side + 2);
        const Mesh bar = Box(size).Transformed(Transform::Translate({(3 * i + 1) * cell, (3 * j + 1) * cell, -1}));
        const Solid z(bar);
        bars.push_back(CsgTree::Leaf(z));
        bars.push_back(CsgTree::Leaf(z, Transform::RotateDegrees(90, {1, 0, 0}) * Transform::Translate({0, 0, -side})));
        bars.push_back(CsgTree::Leaf(z, Transform::RotateDegrees(-90, {0, 1, 0}) * Transform::Translate({0, 0, -side})));
      }
  }
  return CsgTree::Difference(CsgTree::Leaf(cube), std::move(bars));
}

void ExpectSponge(int level, long genus) {
  SCOPED_TRACE(level);
  const auto t0 = std::chrono::steady_clock::now();
  const Solid s = Sponge(level).Evaluate();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Mesh& m = s.ToMesh();
  const Topology topo = ComputeTopology(m);
  EXPECT_EQ(topo.genus, genus);
  EXPECT_EQ(topo.components, 1u);
  EXPECT_TRUE(Validate(m).ValidSolid());
  // 20 of 27 sub-cubes remain at each level.
  EXPECT_DOUBLE_EQ(s.Volume(), std::pow(20.0, level));
  std::printf("  Menger level %d: %zu triangles, %.3f s\n", level, m.TriangleCount(), seconds);
}

TEST(CsgMenger, GenusAndVolumeToLevel3) {
  const long genus[] = {0, 5, 81, 1409};
  for (int level = 1; level <= 3; ++level) ExpectSponge(level, genus[level]);
}

TEST(CsgMenger, GenusAndVolumeAtLevel4) {
  ExpectSponge(4, 26433);
}

}  // namespace
}  // namespace gestalt
