// Octree hard cases: decisions that an epsilon would get wrong, a touching Solid, the node limit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "kernel/volume/octree.h"
#include "kernel/volume/voxel_mesh.h"

namespace gestalt {
namespace {

Mesh BoxAt(const Vec3& lo, const Vec3& hi) { return Box(hi - lo).Transformed(Transform::Translate(lo)); }

TEST(VolumeHard, FacesAnUlpAwayFromTheLatticeAreDecidedExactly) {
  // Given boxes whose faces lie 2^-50 outside or inside the lattice planes 0.25 and 0.75 of
  // the unit cube at depth 2 (cells of 0.25), the 8 central cells are full when the faces are
  // outside them and partial when inside, and the outer ring is partial or empty accordingly.
  const double e = std::ldexp(1.0, -50);
  const Cube unit{{0, 0, 0}, 1.0};
  const Octree grown = Octree::FromMesh(BoxAt(Vec3::Constant(0.25 - e), Vec3::Constant(0.75 + e)), unit, 2);
  EXPECT_DOUBLE_EQ(grown.Volume().inner, 0.125);  // the central 2x2x2 cells
  EXPECT_DOUBLE_EQ(grown.Volume().outer, 1.0);    // every cell touches the grown box
  const Octree shrunk = Octree::FromMesh(BoxAt(Vec3::Constant(0.25 + e), Vec3::Constant(0.75 - e)), unit, 2);
  EXPECT_DOUBLE_EQ(shrunk.Volume().inner, 0.0);
  EXPECT_DOUBLE_EQ(shrunk.Volume().outer, 0.125);  // only the central cells meet it
  EXPECT_EQ(shrunk.StateAt({0.1, 0.1, 0.1}), OctreeState::kEmpty);
}

TEST(VolumeHard, ASolidTouchingItselfAlongAnEdge) {
  // Given the union of two unit cubes that share only an edge (a Solid with the contact
  // duplicated), the bounds bracket 2 and the full region meshes to a valid solid.
  const Solid s = Solid(BoxAt({0, 0, 0}, {1, 1, 1})) + Solid(BoxAt({1, 1, 0}, {2, 2, 1}));
  const Cube cube{{-0.3, -0.3, -0.7}, 2.6};
  for (int depth = 3; depth <= 6; ++depth) {
    const Octree t = Octree::FromSolid(s, cube, depth);
    EXPECT_LE(t.Volume().inner, 2.0);
    EXPECT_GE(t.Volume().outer, 2.0);
    const Mesh m = FullRegionMesh(t);
    EXPECT_TRUE(Validate(m).ValidSolid()) << "depth " << depth;
    EXPECT_NEAR(SignedVolume(m), t.Volume().inner, 1e-12);
  }
}

TEST(VolumeHard, TheNodeLimitStopsTheBuildNamingIt) {
  const Mesh sphere = Sphere(0.8, Tolerance::Chordal(1e-2)).mesh;
  try {
    Octree::FromMesh(sphere, {{-1, -1, -1}, 2.0}, 8, 1000);
    ADD_FAILURE() << "the build passed 1000 nodes";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("maxNodes = 1000"), std::string::npos) << e.what();
  }
  EXPECT_LE(Octree::FromMesh(sphere, {{-1, -1, -1}, 2.0}, 3, 1000).NodeCount(), 1000u);
}

}  // namespace
}  // namespace gestalt
