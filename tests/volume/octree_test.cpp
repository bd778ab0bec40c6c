#include "kernel/volume/octree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/volume/voxel_grid.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

Mesh BoxAt(const Vec3& lo, const Vec3& hi) { return Box(hi - lo).Transformed(Transform::Translate(lo)); }

void ExpectBrackets(const VolumeBounds& b, double exact) {
  EXPECT_LE(b.inner, exact);
  EXPECT_GE(b.outer, exact);
}

TEST(Octree, SphereBoundsBracketTheMeshAndTheAnalyticVolumeAndConverge) {
  // Given a sphere r = 0.8 tessellated to 1e-3 (vertices on the sphere, facets inside it),
  // when octrees of depth 2..7 are built over [-1, 1]^3,
  const Tessellated s = Sphere(0.8, Tolerance::Chordal(1e-3));
  const double meshVolume = SignedVolume(s.mesh);
  const double outerExact = 4.0 / 3.0 * kPi * std::pow(0.8, 3);
  const double innerExact = 4.0 / 3.0 * kPi * std::pow(0.8 - s.chordalError, 3);
  const Cube cube{{-1, -1, -1}, 2.0};
  double previousGap = 1e9;
  for (int depth = 2; depth <= 7; ++depth) {
    const Octree t = Octree::FromMesh(s.mesh, cube, depth);
    const VolumeBounds b = t.Volume();
    // then full <= mesh volume <= full + partial, and so for the exact sphere's bracket,
    ExpectBrackets(b, meshVolume);
    EXPECT_LE(b.inner, outerExact);
    EXPECT_GE(b.outer, innerExact);
    // and the gap (partial cells, about area x cell size) shrinks by about half per level.
    const double gap = b.outer - b.inner;
    if (depth >= 4) {
      EXPECT_LT(gap, 0.62 * previousGap) << "depth " << depth;
    }
    previousGap = gap;
    // Every partial leaf is at maxDepth; the counts add up to the leaves.
    EXPECT_GT(t.LeafCount(OctreeState::kPartial), 0u);
  }
  EXPECT_LT(previousGap / outerExact, 0.12);  // depth 7: cells of 1/64, 4 pi r^2 h / V = 3 h / r
}

TEST(Octree, BoxOffTheLatticeAndOnIt) {
  // Given a box [0.1, 0.7] x [0.2, 0.9] x [0.3, 0.6] in the unit cube (exact volume 0.126),
  const Cube unit{{0, 0, 0}, 1.0};
  const double v = 0.6 * 0.7 * 0.3;
  for (int depth = 1; depth <= 6; ++depth) {
    ExpectBrackets(Octree::FromMesh(BoxAt({0.1, 0.2, 0.3}, {0.7, 0.9, 0.6}), unit, depth).Volume(), v);
  }
  // and a box whose faces lie on lattice planes: the closed cells on both sides of a face
  // touch it, so they are partial (decided exactly), never full outside or empty inside.
  const Octree t = Octree::FromMesh(BoxAt({0.25, 0.25, 0.25}, {0.75, 0.75, 0.75}), unit, 3);
  const VolumeBounds b = t.Volume();
  EXPECT_DOUBLE_EQ(b.inner, std::pow(0.125, 3) * 8.0);            // the 2x2x2 cells strictly inside
  EXPECT_DOUBLE_EQ(b.outer, std::pow(0.125, 3) * 6 * 6 * 6);      // plus one ring of cells each side
  EXPECT_EQ(t.StateAt({0.5, 0.5, 0.5}), OctreeState::kFull);
  EXPECT_EQ(t.StateAt({0.05, 0.05, 0.05}), OctreeState::kEmpty);
}

TEST(Octree, TorusBracketsItsAnalyticVolume) {
  // Given a torus R = 0.6, r = 0.25 (V = 2 pi^2 R r^2) tessellated to 1e-3: its facets lie
  // within 1e-3 of the torus, so the mesh volume is within 1e-3 x area of the exact one.
  const Tessellated tor = Torus(0.6, 0.25, Tolerance::Chordal(1e-3));
  const double exact = 2.0 * kPi * kPi * 0.6 * 0.25 * 0.25;
  const double slack = tor.chordalError * Area(tor.mesh);
  const Octree t = Octree::FromMesh(tor.mesh, {{-1, -1, -1}, 2.0}, 6);
  const VolumeBounds b = t.Volume();
  ExpectBrackets(b, SignedVolume(tor.mesh));
  EXPECT_LE(b.inner, exact + slack);
  EXPECT_GE(b.outer, exact - slack);
  // The hole is empty, the tube full.
  EXPECT_EQ(t.StateAt({0.0, 0.0, 0.0}), OctreeState::kEmpty);
  EXPECT_EQ(t.StateAt({0.6, 0.0, 0.0}), OctreeState::kFull);
}

// Analytic membership of two overlapping balls (strictly inside / outside with a margin).
struct TwoBalls {
  Vec3 ca{-0.2, 0, 0}, cb{0.25, 0.1, 0};
  double ra = 0.5, rb = 0.4;
};

TEST(Octree, SetOperationsKeepFullCellsInsideAndEmptyCellsOutsideTheExactResult) {
  // Given octrees of two balls (tessellated to 1e-3, so the mesh is within 1e-3 of each ball),
  const TwoBalls g;
  const double tol = 1e-3;
  const Mesh a = Sphere(g.ra, Tolerance::Chordal(tol)).mesh.Transformed(Transform::Translate(g.ca));
  const Mesh b = Sphere(g.rb, Tolerance::Chordal(tol)).mesh.Transformed(Transform::Translate(g.cb));
  const Cube cube{{-1, -1, -1}, 2.0};
  const Octree ta = Octree::FromMesh(a, cube, 6), tb = Octree::FromMesh(b, cube, 6);
  const Octree u = Union(ta, tb), i = Intersection(ta, tb), d = Difference(ta, tb);
  // when random points are classified by each result,
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int n = 0; n < 20000; ++n) {
    const Vec3 p(coord(rng), coord(rng), coord(rng));
    const double da = (p - g.ca).norm() - g.ra, db = (p - g.cb).norm() - g.rb;
    if (std::abs(da) < 2 * tol || std::abs(db) < 2 * tol) continue;  // within the tessellation error
    const bool inA = da < 0, inB = db < 0;
    // then a full cell holds only points of the exact result and an empty one none.
    for (const auto& [tree, inside] : {std::pair{&u, inA || inB}, {&i, inA && inB}, {&d, inA && !inB}}) {
      const OctreeState s = tree->StateAt(p);
      if (s == OctreeState::kFull) {
        EXPECT_TRUE(inside) << p.transpose();
      } else if (s == OctreeState::kEmpty) {
        EXPECT_FALSE(inside) << p.transpose();
      }
    }
  }
  // The volumes bracket the exact lens formula: V(A ∩ B) for distance dd between centres.
  const double dd = (g.cb - g.ca).norm(), R = g.ra, r = g.rb;
  const double lens = kPi * std::pow(R + r - dd, 2) * (dd * dd + 2 * dd * r - 3 * r * r + 2 * dd * R + 6 * r * R - 3 * R * R) / (12 * dd);
  const double va = SignedVolume(a), vb = SignedVolume(b);
  const double slack = 2 * tol * (Area(a) + Area(b));
  EXPECT_LE(i.Volume().inner, lens + slack);
  EXPECT_GE(i.Volume().outer, lens - slack);
  EXPECT_LE(u.Volume().inner, va + vb - lens + slack);
  EXPECT_GE(u.Volume().outer, va + vb - lens - slack);
  EXPECT_LE(d.Volume().inner, va - lens + slack);
  EXPECT_GE(d.Volume().outer, va - lens - slack);
}

TEST(Octree, SetOperationsMatchBitwiseOperationsOnTheVoxels) {
  // Given two octrees of the same cube, the full voxels of a op b are the bitwise op of theirs:
  // full(a ∪ b) = full(a) | full(b), full(a ∩ b) = full(a) & full(b), full(a \ b) = full(a) - occupied(b).
  const Cube cube{{-1, -1, -1}, 2.0};
  const Octree ta = Octree::FromMesh(Sphere(0.7, Tolerance::Chordal(1e-2)).mesh, cube, 5);
  const Octree tb = Octree::FromMesh(BoxAt({-0.2, -0.9, -0.3}, {0.9, 0.1, 0.8}), cube, 5);
  auto full = [](const Octree& t) { return VoxelGrid::FromOctree(t, VoxelSelect::kFull); };
  auto occupied = [](const Octree& t) { return VoxelGrid::FromOctree(t, VoxelSelect::kFullOrPartial); };
  EXPECT_EQ(full(Union(ta, tb)).Words(), (full(ta) | full(tb)).Words());
  EXPECT_EQ(full(Intersection(ta, tb)).Words(), (full(ta) & full(tb)).Words());
  EXPECT_EQ(full(Difference(ta, tb)).Words(), (full(ta) - occupied(tb)).Words());
  EXPECT_EQ(occupied(Union(ta, tb)).Words(), (occupied(ta) | occupied(tb)).Words());
  // The voxel export counts what Volume() counts.
  const double h3 = std::pow(full(ta).VoxelSize(), 3);
  EXPECT_NEAR(full(ta).Count() * h3, ta.Volume().inner, 1e-12);
  EXPECT_NEAR(occupied(ta).Count() * h3, ta.Volume().outer, 1e-12);
}

TEST(Octree, EightEqualChildrenCollapse) {
  // Given A = the half x < 0.6 and B = the half x > 0.4 of the unit cube (boxes reaching past it),
  const Cube unit{{0, 0, 0}, 1.0};
  const Octree a = Octree::FromMesh(BoxAt({-1, -1, -1}, {0.6, 2, 2}), unit, 4);
  const Octree b = Octree::FromMesh(BoxAt({0.4, -1, -1}, {2, 2, 2}), unit, 4);
  EXPECT_GT(a.NodeCount(), 1u);
  // when united, every child of the root is full in one of them: the root collapses to a leaf.
  const Octree u = Union(a, b);
  EXPECT_EQ(u.NodeCount(), 1u);
  EXPECT_EQ(u.Nodes()[0].state, OctreeState::kFull);
  EXPECT_DOUBLE_EQ(u.Volume().inner, 1.0);
  // Subtracting the (full) union leaves the empty root.
  const Octree none = Difference(Intersection(a, b), Union(a, b));
  EXPECT_EQ(none.NodeCount(), 1u);
  EXPECT_EQ(none.Nodes()[0].state, OctreeState::kEmpty);
}

TEST(Octree, SolidFromCsgAndEmptyInputs) {
  // A CSG result (box minus box) gives the exact difference's bounds.
  const Cube unit{{0, 0, 0}, 1.0};
  const Solid s = Solid(BoxAt({0.1, 0.1, 0.1}, {0.9, 0.9, 0.9})) - Solid(BoxAt({0.3, 0.3, 0.3}, {0.7, 0.7, 1.0}));
  ExpectBrackets(Octree::FromSolid(s, unit, 5).Volume(), 0.8 * 0.8 * 0.8 - 0.4 * 0.4 * 0.6);
  // The empty solid and a cube inside a solid: empty and full roots.
  EXPECT_EQ(Octree::FromSolid(Solid(), unit, 5).NodeCount(), 1u);
  const Octree inside = Octree::FromMesh(BoxAt({-1, -1, -1}, {2, 2, 2}), unit, 5);
  EXPECT_EQ(inside.NodeCount(), 1u);
  EXPECT_DOUBLE_EQ(inside.Volume().inner, 1.0);
}

TEST(Octree, CubeAroundABoxIsCentredAndGrown) {
  BBox box;
  box.Add({0, 0, 0});
  box.Add({1, 2, 3});
  const Cube c = Cube::Around(box, 0.05);
  EXPECT_DOUBLE_EQ(c.size, 3.0 * 1.1);
  EXPECT_TRUE(c.min.isApprox(Vec3(0.5, 1.0, 1.5) - Vec3::Constant(1.65)));
  EXPECT_THROW(Cube::Around(BBox{}), InvalidInput);
}

TEST(Octree, BadInputIsRefusedWithAClearError) {
  const Cube unit{{0, 0, 0}, 1.0};
  Mesh open = testing::UnitCube();
  open.triangles.pop_back();
  try {
    Octree::FromMesh(open, unit, 3);
    ADD_FAILURE() << "an open mesh was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Octree(unit, -1), InvalidInput);
  EXPECT_THROW(Octree(unit, kMaxOctreeDepth + 1), InvalidInput);
  EXPECT_THROW(Octree(Cube{{0, 0, 0}, 0.0}, 3), InvalidInput);
  EXPECT_THROW(Octree(Cube{{0, 0, 0}, std::nan("")}, 3), InvalidInput);
  EXPECT_THROW(Union(Octree(unit, 2), Octree(Cube{{0, 0, 0}, 2.0}, 2)), InvalidInput);
  // Too fine for the voxel export: GeometryError naming the limit.
  try {
    VoxelGrid::FromOctree(Octree(unit, 12), VoxelSelect::kFull);
    ADD_FAILURE() << "a 4096^3 grid was allocated";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("kMaxVoxels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gestalt
