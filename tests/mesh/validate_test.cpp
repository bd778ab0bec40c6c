#include <gtest/gtest.h>

#include "kernel/core/error.h"
#include "kernel/mesh/validate.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

TEST(Validate, AClosedCubeIsAValidSolid) {
  const ValidationReport r = Validate(testing::UnitCube());
  EXPECT_TRUE(r.ValidSolid());
  EXPECT_TRUE(r.closed && r.manifold && r.oriented);
  EXPECT_TRUE(r.defects.empty());
  EXPECT_TRUE(Validate(testing::GridTorus(16, 9)).ValidSolid());
}

TEST(Validate, OpenEdgesNameTheirVerticesAndTriangle) {
  Mesh m = testing::UnitCube();
  m.triangles.erase(m.triangles.begin());  // remove {0, 2, 1}
  const ValidationReport r = Validate(m);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.Count(DefectKind::kOpenEdge), 3u);
  const std::string d = r.defects.front().Describe(m);
  EXPECT_NE(d.find("open edge"), std::string::npos) << d;
  EXPECT_NE(d.find("vertices"), std::string::npos) << d;
}

TEST(Validate, NonManifoldEdgeAndVertex) {
  // Three triangles on one edge.
  Mesh fin;
  fin.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  fin.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  EXPECT_EQ(Validate(fin).Count(DefectKind::kNonManifoldEdge), 1u);
  // Two cubes sharing only a corner vertex: a bow tie.
  Mesh a = testing::UnitCube();
  Mesh b = testing::UnitCube().Transformed(Transform::Translate({1, 1, 1}));
  const std::uint32_t offset = static_cast<std::uint32_t>(a.positions.size());
  a.Append(b);
  for (Triangle& t : a.triangles)
    for (std::uint32_t& v : t)
      if (v == offset) v = 6;  // b's corner (1,1,1) becomes a's vertex 6
  const ValidationReport r = Validate(a);
  EXPECT_EQ(r.Count(DefectKind::kNonManifoldVertex), 1u);
  EXPECT_FALSE(r.manifold);
  EXPECT_FALSE(r.ValidSolid());
}

TEST(Validate, OrientationFlippedTriangleAndInsideOutShell) {
  Mesh m = testing::UnitCube();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const ValidationReport r = Validate(m);
  EXPECT_GT(r.Count(DefectKind::kInconsistentOrientation), 0u);
  EXPECT_FALSE(r.oriented);
  const ValidationReport inside = Validate(testing::UnitCube().Flipped());
  EXPECT_EQ(inside.Count(DefectKind::kInwardOrientation), 1u);
  EXPECT_FALSE(inside.ValidSolid());
  // A cavity (inward shell inside an outward one) is a valid hollow solid.
  Mesh hollow = testing::UnitCube().Transformed(Transform::Scale(4.0));
  hollow.Append(testing::UnitCube().Transformed(Transform::Translate({1, 1, 1})).Flipped());
  EXPECT_EQ(Validate(hollow).Count(DefectKind::kInwardOrientation), 0u);
}

TEST(Validate, DegenerateAndDuplicateTriangles) {
  Mesh m = testing::UnitCube();
  m.positions.push_back({0.5, 0, 0});  // on the edge 0-1: collinear with it
  m.triangles.push_back({0, 1, 8});
  m.triangles.push_back({0, 0, 3});
  m.triangles.push_back(m.triangles[0]);
  const ValidationReport r = Validate(m);
  EXPECT_EQ(r.Count(DefectKind::kDegenerateTriangle), 2u);
  EXPECT_EQ(r.Count(DefectKind::kDuplicateTriangle), 1u);
}

TEST(Validate, SelfIntersectionsAreFoundExactly) {
  // Two cubes overlapping by a third of their size.
  Mesh m = testing::UnitCube();
  m.Append(testing::UnitCube().Transformed(Transform::Translate({0.3, 0.3, 0.3})));
  const ValidationReport r = Validate(m);
  EXPECT_GT(r.Count(DefectKind::kSelfIntersection), 0u);
  EXPECT_FALSE(r.ValidSolid());
  // Disjoint cubes, and cubes 1e-12 apart, do not intersect.
  Mesh apart = testing::UnitCube();
  apart.Append(testing::UnitCube().Transformed(Transform::Translate({1 + 1e-12, 0, 0})));
  EXPECT_EQ(Validate(apart).Count(DefectKind::kSelfIntersection), 0u);
  // Touching (unwelded) cubes do meet: that is a contact the topology does not know of.
  Mesh touching = testing::UnitCube();
  touching.Append(testing::UnitCube().Transformed(Transform::Translate({1, 0, 0})));
  EXPECT_GT(Validate(touching).Count(DefectKind::kSelfIntersection), 0u);
  // A fine torus, whose neighbouring triangles share vertices and edges, has none.
  EXPECT_EQ(Validate(testing::GridTorus(64, 32)).Count(DefectKind::kSelfIntersection), 0u);
}

TEST(Validate, CoplanarFoldIsASelfIntersection) {
  // Two triangles on the edge 0-1 with both apexes on the same side, in one plane.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.2, 1, 0}, {0.8, 0.5, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}};
  EXPECT_EQ(Validate(m).Count(DefectKind::kSelfIntersection), 1u);
  // The same with the apex on the other side is a flat, proper pair.
  m.positions[3] = {0.8, -0.5, 0};
  EXPECT_EQ(Validate(m).Count(DefectKind::kSelfIntersection), 0u);
}

TEST(Validate, BrokenIndicesAreAnError) {
  Mesh m = testing::UnitCube();
  m.triangles.push_back({0, 1, 99});
  EXPECT_THROW(Validate(m), InvalidInput);
}

}  // namespace
}  // namespace gestalt
