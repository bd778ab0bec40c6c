#include "kernel/volume/voxel_mesh.h"

#include <gtest/gtest.h>

#include <random>

#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

VoxelGrid Grid(int n, std::initializer_list<std::array<int, 3>> on) {
  VoxelGrid g({{0, 0, 0}, double(n)}, n);
  for (const auto& v : on) g.Set(v[0], v[1], v[2], true);
  return g;
}

void ExpectValidSolidOfVolume(const VoxelGrid& g, const char* what) {
  const Mesh m = BoundaryMesh(g);
  const ValidationReport r = Validate(m);
  EXPECT_TRUE(r.ValidSolid()) << what << ": " << (r.defects.empty() ? "" : r.defects[0].Describe(m));
  EXPECT_NEAR(SignedVolume(m), g.Volume(), 1e-9 * (1.0 + g.Volume())) << what;
}

TEST(VoxelMesh, OneVoxelIsACubeOf12Triangles) {
  const Mesh m = BoundaryMesh(Grid(3, {{1, 1, 1}}));
  EXPECT_EQ(m.TriangleCount(), 12u);
  EXPECT_EQ(m.VertexCount(), 8u);
  EXPECT_TRUE(Validate(m).ValidSolid());
  EXPECT_DOUBLE_EQ(SignedVolume(m), 1.0);
  EXPECT_EQ(ComputeTopology(m).genus, 0);
}

TEST(VoxelMesh, ContactsAlongAnEdgeOrInACornerAreSplitIntoSheets) {
  // Two voxels sharing only an edge, only a corner, and the configurations around a lattice
  // point whose cycles meet at both ends of a diagonal edge (a ring closed above and below).
  ExpectValidSolidOfVolume(Grid(3, {{0, 0, 0}, {1, 1, 0}}), "edge contact");
  ExpectValidSolidOfVolume(Grid(3, {{0, 0, 0}, {1, 1, 1}}), "corner contact");
  ExpectValidSolidOfVolume(Grid(4, {{1, 1, 1}, {2, 2, 1}, {1, 1, 2}, {2, 1, 2}, {2, 2, 2}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}}),
                           "diagonal edge inside a ring");
  // A 2x2x2 block with two opposite corners removed: two cone-like sheets at the centre.
  VoxelGrid g = Grid(2, {});
  for (int c = 1; c < 7; ++c) g.Set(c & 1, (c >> 1) & 1, (c >> 2) & 1, true);
  ExpectValidSolidOfVolume(g, "block without two opposite corners");
  // The edge-contact pair is still two components of genus 0.
  const Topology t = ComputeTopology(BoundaryMesh(Grid(3, {{0, 0, 0}, {1, 1, 0}})));
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.genus, 0);
}

TEST(VoxelMesh, RandomGridsGiveValidSolidsOfTheirVolume) {
  // Given random grids (fixed seeds, densities 0.2..0.8: every contact configuration occurs),
  // the boundary is a valid closed solid whose volume is the voxel count.
  for (int seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    std::bernoulli_distribution on(0.2 + 0.02 * seed);
    const int n = 4 + seed % 3;
    VoxelGrid g({{-1, 2, 0.5}, 0.7}, n);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) g.Set(i, j, k, on(rng));
    ExpectValidSolidOfVolume(g, ("seed " + std::to_string(seed)).c_str());
  }
}

TEST(VoxelMesh, FullRegionOfASphereOctreeIsAValidSolidOfTheInnerVolume) {
  const Octree t = Octree::FromMesh(Sphere(0.9, Tolerance::Chordal(1e-3)).mesh, {{-1, -1, -1}, 2.0}, 5);
  const Mesh m = FullRegionMesh(t);
  EXPECT_TRUE(Validate(m).ValidSolid());
  EXPECT_NEAR(SignedVolume(m), t.Volume().inner, 1e-12);
  EXPECT_TRUE(BoundaryMesh(VoxelGrid({{0, 0, 0}, 1.0}, 4)).Empty());
}

}  // namespace
}  // namespace gestalt
