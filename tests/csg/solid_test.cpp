#include "kernel/csg/solid.h"

#include <gtest/gtest.h>

#include <set>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

Solid Cube(const Vec3& lo, const Vec3& hi) { return Solid(Box(hi - lo).Transformed(Transform::Translate(lo))); }

std::string ErrorOf(const Mesh& m) {
  try {
    Solid s(m);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

TEST(Solid, AValidMeshBecomesASolidWithItsTrianglesAndIds) {
  // Given a box with face ids 0..5, when it becomes a Solid, then nothing is lost.
  const Solid s(Box({1, 2, 3}));
  EXPECT_FALSE(s.Empty());
  EXPECT_EQ(s.TriangleCount(), 12u);
  EXPECT_DOUBLE_EQ(s.Volume(), 6.0);
  EXPECT_TRUE(Validate(s.ToMesh()).ValidSolid());
  const std::set<std::uint32_t> ids(s.ToMesh().faceIds.begin(), s.ToMesh().faceIds.end());
  EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(Solid().Empty());
  EXPECT_TRUE(Solid(Mesh{}).Empty());
}

TEST(Solid, AnOpenMeshIsRefusedNamingTheEdges) {
  Mesh m = testing::UnitCube();
  m.triangles.erase(m.triangles.begin());
  const std::string e = ErrorOf(m);
  EXPECT_NE(e.find("open mesh: 3 open edges, e.g."), std::string::npos) << e;
  EXPECT_NE(e.find("vertices"), std::string::npos) << e;
}

TEST(Solid, ANonManifoldMeshIsRefused) {
  // Two cubes sharing one corner vertex (a bow tie): a non-manifold vertex.
  Mesh a = testing::UnitCube();
  Mesh b = testing::UnitCube().Transformed(Transform::Translate({1, 1, 1}));
  const auto offset = static_cast<std::uint32_t>(a.positions.size());
  a.Append(b);
  for (std::size_t f = 12; f < a.triangles.size(); ++f)
    for (std::uint32_t& v : a.triangles[f])
      if (v == offset) v = 6;  // b's corner (1,1,1) welded onto a's
  const std::string e = ErrorOf(a);
  EXPECT_NE(e.find("non-manifold"), std::string::npos) << e;
}

TEST(Solid, ASelfIntersectingMeshIsRefused) {
  // Two overlapping cubes in one mesh: closed and manifold, but intersecting.
  Mesh a = testing::UnitCube();
  a.Append(testing::UnitCube().Transformed(Transform::Translate({0.5, 0.5, 0.5})));
  const std::string e = ErrorOf(a);
  EXPECT_NE(e.find("self-intersecting mesh"), std::string::npos) << e;
}

TEST(Solid, AnInwardMeshIsRefused) {
  const std::string e = ErrorOf(testing::UnitCube().Flipped());
  EXPECT_NE(e.find("inward"), std::string::npos) << e;
}

TEST(Solid, TransformsAreExactAndMirrorsStayOutward) {
  const Solid s = Cube({0, 0, 0}, {1, 2, 3});
  const Solid m = s.Transformed(Transform::Mirror({1, 0, 0}));
  EXPECT_DOUBLE_EQ(m.Volume(), 6.0);
  EXPECT_TRUE(Validate(m.ToMesh()).ValidSolid());
  const Solid t = s.Transformed(Transform::Translate({1e6, 0, 0}));
  EXPECT_EQ(t.Bounds().min.x(), 1e6);
  EXPECT_THROW(s.Transformed(Transform::FromMatrix((Mat4() << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1).finished())),
               InvalidInput);
}

TEST(Solid, ATransformFollowedByItsInverseGivesTheExactOriginal) {
  // Given a sphere moved by (0.1, 0.2, 0.3) (sums that are not doubles: the moved solid holds
  // them as exact rationals) and then moved back, and the same with a rotation by 90 degrees
  // about z (matrix entries 0, 1, -1: exact inverses), then the result has exactly the
  // original's coordinates: nothing was rounded on the way. (The exact representation: a
  // solid on the fast engine maps its doubles, and rounds.)
  const Mesh sphere = Sphere(1.0, Tolerance::Chordal(1e-2)).mesh;
  const Solid s = Solid::FromExact(Solid(sphere).Exact());
  const Vec3 t(0.1, 0.2, 0.3);
  const Solid moved = s.Transformed(Transform::Translate(t));
  const Solid back = moved.Transformed(Transform::Translate(-t));
  bool someSumIsNotADouble = false;
  for (const Vec3& p : sphere.positions)
    for (int i = 0; i < 3; ++i) someSumIsNotADouble |= (p[i] + t[i]) - t[i] != p[i];
  EXPECT_TRUE(someSumIsNotADouble);  // (else this test could not tell exact from rounded)
  const Mat4 quarter = (Mat4() << 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1).finished();
  const Solid turnedBack =
      moved.Transformed(Transform::FromMatrix(quarter)).Transformed(Transform::FromMatrix(quarter.inverse())).Transformed(Transform::Translate(-t));
  for (const Solid* r : {&back, &turnedBack}) {
    const Mesh& m = r->ToMesh();
    ASSERT_EQ(m.positions.size(), s.ToMesh().positions.size());
    EXPECT_EQ(m.positions, s.ToMesh().positions);
  }
}

TEST(Solid, BooleansOfOverlappingCubes) {
  // Given two unit cubes overlapping by half, the three results have the analytic volumes.
  const Solid a = Cube({0, 0, 0}, {1, 1, 1});
  const Solid b = Cube({0.5, 0, 0}, {1.5, 1, 1});
  EXPECT_DOUBLE_EQ((a + b).Volume(), 1.5);
  EXPECT_DOUBLE_EQ((a & b).Volume(), 0.5);
  EXPECT_DOUBLE_EQ((a - b).Volume(), 0.5);
  // The exact engine's coplanar merge: each result is a box, 12 triangles.
  constexpr BooleanOptions kExact{BooleanEngine::kExact};
  EXPECT_EQ(Union(a, b, kExact).TriangleCount(), 12u);
  EXPECT_EQ(Intersection(a, b, kExact).TriangleCount(), 12u);
  EXPECT_EQ(Difference(a, b, kExact).TriangleCount(), 12u);
  for (const Solid& s : {a + b, a & b, a - b}) EXPECT_TRUE(Validate(s.ToMesh()).ValidSolid());
}

TEST(Solid, FaceIdsSurviveBooleans) {
  // Given a cube with ids 0..5 and a cube with ids 10..15 cutting a corner out of it, then every
  // output triangle keeps the id of the input face it lies in.
  const Solid a = Cube({0, 0, 0}, {2, 2, 2});
  const Solid b = Cube({1, 1, 1}, {3, 3, 3}).OffsetFaceIds(10);
  const Solid d = a - b;
  EXPECT_DOUBLE_EQ(d.Volume(), 7.0);
  const Mesh& m = d.ToMesh();
  std::set<std::uint32_t> ids;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const std::uint32_t id = m.faceIds[f];
    ids.insert(id);
    const Vec3 c = (m.positions[m.triangles[f][0]] + m.positions[m.triangles[f][1]] + m.positions[m.triangles[f][2]]) / 3;
    // Box faceIds: 0..5 for -x, +x, -y, +y, -z, +z; b's -x, -y, -z faces (10, 12, 14) show in the cut.
    switch (id) {
      case 0: EXPECT_EQ(c.x(), 0.0); break;
      case 1: EXPECT_EQ(c.x(), 2.0); break;
      case 2: EXPECT_EQ(c.y(), 0.0); break;
      case 3: EXPECT_EQ(c.y(), 2.0); break;
      case 4: EXPECT_EQ(c.z(), 0.0); break;
      case 5: EXPECT_EQ(c.z(), 2.0); break;
      case 10: EXPECT_EQ(c.x(), 1.0); break;
      case 12: EXPECT_EQ(c.y(), 1.0); break;
      case 14: EXPECT_EQ(c.z(), 1.0); break;
      default: ADD_FAILURE() << "unexpected face id " << id;
    }
  }
  EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 1, 2, 3, 4, 5, 10, 12, 14}));
  // Union: every face of both keeps its id (b's -x, -y, -z faces show where they leave a).
  const Solid u = a + b;
  EXPECT_DOUBLE_EQ(u.Volume(), 15.0);
  const std::set<std::uint32_t> uids(u.ToMesh().faceIds.begin(), u.ToMesh().faceIds.end());
  EXPECT_EQ(uids, (std::set<std::uint32_t>{0, 1, 2, 3, 4, 5, 10, 11, 12, 13, 14, 15}));
}

TEST(Solid, ConvexHullOfACubesCornersAndOfASolid) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  pts.emplace_back(0.5, 0.5, 0.5);  // inside
  pts.emplace_back(0.5, 0.5, 1.0);  // on a face
  const Solid h = ConvexHull(pts);
  EXPECT_DOUBLE_EQ(h.Volume(), 1.0);
  EXPECT_EQ(h.TriangleCount(), 12u);
  EXPECT_TRUE(Validate(h.ToMesh()).ValidSolid());
  // Hull of an L-shaped solid (union of two boxes) is a prism.
  const Solid l = Cube({0, 0, 0}, {2, 1, 1}) + Cube({0, 0, 0}, {1, 2, 1});
  EXPECT_DOUBLE_EQ(l.Volume(), 3.0);
  EXPECT_DOUBLE_EQ(ConvexHull(l).Volume(), 3.5);
  // Flat point sets span no volume.
  EXPECT_TRUE(ConvexHull(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}).Empty());
}

TEST(Solid, JoinDisjointRefusesOverlaps) {
  const Solid a = Cube({0, 0, 0}, {1, 1, 1});
  const Solid b = Cube({2, 0, 0}, {3, 1, 1});
  const std::vector<Solid> both = {a, b};
  EXPECT_DOUBLE_EQ(JoinDisjoint(both).Volume(), 2.0);
  const std::vector<Solid> overlapping = {a, Cube({0.5, 0, 0}, {3, 1, 1})};
  EXPECT_THROW(JoinDisjoint(overlapping), InvalidInput);
}

}  // namespace
}  // namespace gestalt
