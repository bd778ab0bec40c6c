#include <gtest/gtest.h>

#include "kernel/mesh/measures.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

TEST(Measures, CubeAreaVolumeCentroidAreExact) {
  const Mesh cube = testing::UnitCube();
  EXPECT_DOUBLE_EQ(Area(cube), 6.0);
  EXPECT_DOUBLE_EQ(SignedVolume(cube), 1.0);
  EXPECT_TRUE(Centroid(cube).isApprox(Vec3(0.5, 0.5, 0.5)));
  EXPECT_DOUBLE_EQ(SignedVolume(cube.Flipped()), -1.0);
}

TEST(Measures, VolumeIsAccurateFarFromTheOrigin) {
  // Given a unit cube moved 1e8 away, the volume is still 1 to 1e-7 (an origin-based sum of
  // tetrahedra would lose about 16 digits of 1e24-sized terms).
  const Mesh far = testing::UnitCube().Transformed(Transform::Translate({1e8, -1e8, 1e8}));
  EXPECT_NEAR(SignedVolume(far), 1.0, 1e-7);
  EXPECT_TRUE(Centroid(far).isApprox(Vec3(1e8 + 0.5, -1e8 + 0.5, 1e8 + 0.5), 1e-15));
}

TEST(Measures, TransformScalesVolumeByTheDeterminant) {
  const Mesh t = testing::Tetrahedron().Transformed(Transform::Scale({2, 3, 4}) * Transform::RotateDegrees(30, {1, 1, 0}));
  EXPECT_NEAR(SignedVolume(t), 24.0 / 6.0, 1e-12);
  // A mirror keeps the mesh outward (triangles reversed), so the volume stays positive.
  EXPECT_NEAR(SignedVolume(testing::Tetrahedron().Transformed(Transform::Mirror({1, 0, 0}))), 1.0 / 6.0, 1e-15);
}

TEST(Topology, GenusOfSphereTorusAndTwoShells) {
  Topology cube = ComputeTopology(testing::UnitCube());
  EXPECT_EQ(cube.euler, 2);
  EXPECT_EQ(cube.genus, 0);
  EXPECT_EQ(cube.edges, 18u);
  Topology torus = ComputeTopology(testing::GridTorus(12, 8));
  EXPECT_EQ(torus.euler, 0);
  EXPECT_EQ(torus.genus, 1);
  Mesh two = testing::UnitCube();
  two.Append(testing::GridTorus(6, 5).Transformed(Transform::Translate({10, 0, 0})));
  Topology both = ComputeTopology(two);
  EXPECT_EQ(both.components, 2u);
  EXPECT_EQ(both.genus, 1);
}

TEST(Topology, GenusIsUndefinedForAnOpenMesh) {
  Mesh open = testing::UnitCube();
  open.triangles.pop_back();
  const Topology t = ComputeTopology(open);
  EXPECT_EQ(t.genus, -1);
  EXPECT_EQ(t.euler, 1);
}

}  // namespace
}  // namespace gestalt
