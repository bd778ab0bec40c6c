#include "kernel/csg/csg_tree.h"

#include <gtest/gtest.h>

#include <atomic>


#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

const Solid kCube(Box({1, 1, 1}));

CsgTree CubeAt(const Vec3& at) { return CsgTree::Leaf(kCube, Transform::Translate(at)); }

TEST(CsgTree, DisjointUnionIsJoinedAndProgressReachesTheTotal) {
  // Given four separate cubes, the union keeps all 48 triangles (no boolean ran) and the
  // progress callback counts the three planned operations.
  const CsgTree t = CsgTree::Union({CubeAt({0, 0, 0}), CubeAt({2, 0, 0}), CubeAt({0, 2, 0}), CubeAt({2, 2, 0})});
  EXPECT_EQ(t.PlannedOperations(), 3u);
  std::size_t last = 0, total = 0;
  const Solid s = t.Evaluate({.progress = [&](std::size_t d, std::size_t n) { last = d, total = n; }});
  EXPECT_DOUBLE_EQ(s.Volume(), 4.0);
  EXPECT_EQ(s.TriangleCount(), 48u);
  EXPECT_EQ(total, 3u);
  EXPECT_EQ(last, 3u);
}

TEST(CsgTree, HashIsStructuralAndOrderFreeForUnions) {
  const CsgTree a = CubeAt({0, 0, 0}) + CubeAt({0.5, 0, 0});
  const CsgTree b = CubeAt({0.5, 0, 0}) + CubeAt({0, 0, 0});
  EXPECT_EQ(a.Hash(), b.Hash());
  const CsgTree d1 = CubeAt({0, 0, 0}) - CubeAt({0.5, 0, 0});
  const CsgTree d2 = CubeAt({0.5, 0, 0}) - CubeAt({0, 0, 0});
  EXPECT_NE(d1.Hash(), d2.Hash());
  // Equal subtrees built apart are evaluated once with a shared cache.
  CsgCache cache;
  const Solid s1 = a.Evaluate({.cache = &cache});
  const std::size_t entries = cache.Size();
  const Solid s2 = b.Evaluate({.cache = &cache});
  EXPECT_EQ(cache.Size(), entries);
  EXPECT_EQ(s1.Exact(), s2.Exact());
  EXPECT_DOUBLE_EQ(s1.Volume(), 1.5);
}

TEST(CsgTree, EvaluationIsMemoized) {
  const CsgTree t = CubeAt({0, 0, 0}) & CubeAt({0.5, 0.5, 0.5});
  const Solid a = t.Evaluate();
  const Solid b = t.Evaluate();
  EXPECT_EQ(a.Exact(), b.Exact());
  EXPECT_DOUBLE_EQ(a.Volume(), 0.125);
}

TEST(CsgTree, DifferenceDropsCuttersThatMissTheBase) {
  const CsgTree t = CsgTree::Difference(CubeAt({0, 0, 0}), {CubeAt({5, 5, 5}), CubeAt({0.5, 0.5, 0.5})});
  const Solid s = t.Evaluate();
  EXPECT_DOUBLE_EQ(s.Volume(), 1.0 - 0.125);
  EXPECT_TRUE(Validate(s.ToMesh()).ValidSolid());
  // An intersection with disjoint boxes is empty without evaluation.
  EXPECT_TRUE((CubeAt({0, 0, 0}) & CubeAt({3, 0, 0})).Evaluate().Empty());
}

TEST(CsgTree, TransformedPushesDownToTheLeaves) {
  const CsgTree t = (CubeAt({0, 0, 0}) + CubeAt({0.5, 0, 0})).Transformed(Transform::Scale(2.0));
  const Solid s = t.Evaluate();
  EXPECT_DOUBLE_EQ(s.Volume(), 12.0);
  EXPECT_EQ(s.Bounds().max.x(), 3.0);
  EXPECT_EQ(t.Bounds().max.x() >= 3.0, true);
}

TEST(CsgTree, ParallelAndSerialUnionsOfSpheresAgree) {
  // 27 spheres on a 1.5 grid, as in the benchmark, at a coarse $fn.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 12}));
  std::vector<Solid> spheres;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) spheres.push_back(sphere.Transformed(Transform::Translate({1.5 * i, 1.5 * j, 1.5 * k})));
  const Solid p = UnionAll(spheres, {.parallel = true});
  const Solid q = UnionAll(spheres, {.parallel = false});
  EXPECT_TRUE(Validate(p.ToMesh()).ValidSolid());
  EXPECT_NEAR(p.Volume(), q.Volume(), 1e-12);
  EXPECT_EQ(p.TriangleCount(), q.TriangleCount());
}

TEST(CsgTree, OperatorsOnSolids) {
  const Solid a = kCube, b = kCube.Transformed(Transform::Translate({0.5, 0, 0}));
  EXPECT_DOUBLE_EQ((a + b).Volume(), 1.5);
  EXPECT_DOUBLE_EQ((a - b).Volume(), 0.5);
  EXPECT_DOUBLE_EQ((a & b).Volume(), 0.5);
}

}  // namespace
}  // namespace gestalt

namespace gestalt {
namespace {

CsgTree BoxLeaf(const Vec3& lo, const Vec3& hi) { return CsgTree::Leaf(Solid(Box(hi - lo)), Transform::Translate(lo)); }

TEST(CsgTree, UnionWithAPartialUnionTouchingItselfAlongAnEdgeJoinedAtBothEnds) {
  // Given two blocks touching along the edge x = y = 1, z in [0, 1], with a slab above and a
  // slab below joining both ends of that edge: the union is a Solid (the edge split at its
  // midpoint, one copy per sheet), and a fifth box covering the edge fills the contact.
  const CsgTree pinch = CsgTree::Union({BoxLeaf({0, 0, 0}, {1, 1, 1}), BoxLeaf({1, 1, 0}, {2, 2, 1}),
                                        CsgTree::Union({BoxLeaf({0, 0, 1}, {2, 2, 2}), BoxLeaf({0, 0, -1}, {2, 2, 0})})});
  const Solid p = pinch.Evaluate({.parallel = false});
  EXPECT_TRUE(Validate(p.ToMesh()).ValidSolid());
  EXPECT_EQ(p.Volume(), 10.0);
  const CsgTree all = CsgTree::Union({pinch, BoxLeaf({0.5, 0.5, -0.5}, {1.5, 1.5, 1.5})});
  const Solid s = all.Evaluate({.parallel = false});
  EXPECT_TRUE(Validate(s.ToMesh()).ValidSolid());
  // 1 + 1 + 4 + 4 + 2, less the cover's overlaps 0.25 + 0.25 + 0.5 + 0.5.
  EXPECT_EQ(s.Volume(), 10.5);
}

}  // namespace
}  // namespace gestalt
