#include "kernel/volume/level_set.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/deviation.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "support/test_meshes.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

Mesh BoxAt(const Vec3& lo, const Vec3& hi) { return Box(hi - lo).Transformed(Transform::Translate(lo)); }

double SphereDeviation(const Mesh& m, double r) { return SphereHausdorff(m, Vec3::Zero(), r); }

// The unit sphere tessellated to 3e-4 (inscribed: within 3e-4 inside the exact sphere).
constexpr double kInputChordal = 3e-4;
const Mesh& UnitSphere() {
  static const Mesh m = Sphere(1.0, Tolerance::Chordal(kInputChordal)).mesh;
  return m;
}

std::string GeometryErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "(no GeometryError)";
}

TEST(LevelSet, SphereRoundTripMeetsTheExactSphereCloserAsVoxelsShrink) {
  // Given the unit sphere, when it goes to a level set of voxel size h and back to triangles,
  // then the result is a valid solid within h^2 (measured 0.6-0.8 h^2) of the exact sphere,
  // and its volume and area errors shrink like h^2 too.
  for (double h : {0.2, 0.1, 0.05}) {
    const LevelSet s = LevelSet::FromMesh(UnitSphere(), {.voxelSize = h});
    EXPECT_DOUBLE_EQ(s.VoxelSize(), h);
    EXPECT_FALSE(s.Empty());
    const LevelSetMesh out = s.ToMesh();
    EXPECT_TRUE(Validate(out.mesh).ValidSolid()) << "h " << h;
    EXPECT_LE(SphereDeviation(out.mesh, 1.0), h * h + kInputChordal) << "h " << h;
    EXPECT_LE(std::abs(SignedVolume(out.mesh) / (4.0 / 3.0 * kPi) - 1.0), 1.5 * h * h) << "h " << h;
    EXPECT_LE(std::abs(Area(out.mesh) / (4.0 * kPi) - 1.0), h * h) << "h " << h;
    // The reported deviation from the field's zero surface is below a voxel.
    EXPECT_GE(out.levelSetDeviation, 0.0);
    EXPECT_LT(out.levelSetDeviation, h);
    // The field is the distance within the band, clamped to the band's half width beyond it.
    EXPECT_NEAR(s.SignedDistance({0, 0, 1 + h}), h, 0.2 * h);
    EXPECT_NEAR(s.HalfWidth(), 3 * h, 1e-6);  // OpenVDB stores floats
    EXPECT_NEAR(s.SignedDistance({0, 0, 0}), -s.HalfWidth(), 1e-6);
  }
}

TEST(LevelSet, OffsetSphereIsTheSphereOfRadiusRPlusD) {
  // Given the unit sphere at voxel 0.1, offset by +-0.3, then the result lies within h^2 / r of
  // the exact sphere of radius r = 1 +- 0.3 (measured 0.0054 and 0.0089), as a round trip does.
  const double h = 0.1;
  const LevelSet s = LevelSet::FromMesh(UnitSphere(), {.voxelSize = h});
  for (double d : {0.3, -0.3}) {
    const LevelSetMesh out = s.Offset(d).ToMesh();
    EXPECT_TRUE(Validate(out.mesh, {.selfIntersections = false}).ValidSolid());
    EXPECT_LE(SphereDeviation(out.mesh, 1.0 + d), h * h / (1.0 + d)) << "offset " << d;
  }
  // Eroding by more than the radius leaves nothing.
  const LevelSet gone = LevelSet::FromMesh(UnitSphere(), {.voxelSize = 0.2}).Offset(-1.2);
  EXPECT_TRUE(gone.Empty());
  EXPECT_TRUE(gone.ToMesh().mesh.Empty());
}

TEST(LevelSet, CsgOfTwoBoxesHasTheExactVolume) {
  // Given the unit cube and a 1 x 0.5 x 0.5 bar half inside it, the level-set booleans' volumes
  // are the exact ones within 2 h^2 (the cut edges: measured 1.6 h^2 for the union).
  const Mesh a = BoxAt({0, 0, 0}, {1, 1, 1}), b = BoxAt({0.5, 0.25, 0.25}, {1.5, 0.75, 0.75});
  const double va = 1.0, vb = 0.25, vi = 0.5 * 0.5 * 0.5;
  for (double h : {0.05, 0.025}) {
    const LevelSet la = LevelSet::FromMesh(a, {.voxelSize = h}), lb = LevelSet::FromMesh(b, {.voxelSize = h});
    const Mesh u = Union(la, lb).ToMesh().mesh, i = Intersection(la, lb).ToMesh().mesh, d = Difference(la, lb).ToMesh().mesh;
    EXPECT_NEAR(SignedVolume(u), va + vb - vi, 2 * h * h);
    EXPECT_NEAR(SignedVolume(i), vi, 2 * h * h);
    EXPECT_NEAR(SignedVolume(d), va - vi, 2 * h * h);
    for (const Mesh* m : {&u, &i, &d}) EXPECT_TRUE(Validate(*m, {.selfIntersections = false}).ValidSolid());
    // The operands are unchanged (OpenVDB's csg* would empty the second grid).
    EXPECT_NEAR(SignedVolume(lb.ToMesh().mesh), vb, 2 * h * h);
  }
}

TEST(LevelSet, EmptyResults) {
  const LevelSetOptions o{.voxelSize = 0.1};
  const LevelSet a = LevelSet::FromMesh(BoxAt({0, 0, 0}, {1, 1, 1}), o), b = LevelSet::FromMesh(BoxAt({2, 0, 0}, {3, 1, 1}), o);
  EXPECT_TRUE(Intersection(a, b).Empty());
  EXPECT_TRUE(Intersection(a, b).ToMesh().mesh.Empty());
  EXPECT_TRUE(Difference(a, a).Empty());
  EXPECT_TRUE(LevelSet().Empty());
  const LevelSet none = LevelSet::FromMesh(Mesh{}, o);
  EXPECT_TRUE(none.Empty());
  EXPECT_TRUE(none.Bounds().Empty());
  EXPECT_NEAR(SignedVolume(Union(none, a).ToMesh().mesh), 1.0, 0.02);
  // The default empty level set (voxel size 1) combines with any voxel size.
  EXPECT_DOUBLE_EQ(Union(LevelSet(), a).VoxelSize(), 0.1);
  EXPECT_TRUE(Intersection(a, LevelSet()).Empty());
  EXPECT_EQ(Difference(a, LevelSet()).ActiveVoxelCount(), a.ActiveVoxelCount());
  EXPECT_TRUE(Difference(LevelSet(), a).Empty());
  // Fewer triangles where adaptivity merges flat regions.
  EXPECT_LT(a.ToMesh(0.5).mesh.TriangleCount(), a.ToMesh(0.0).mesh.TriangleCount());
}

TEST(LevelSet, BadInputIsRefusedWithAClearError) {
  Mesh open = testing::UnitCube();
  open.triangles.pop_back();
  const std::string e = GeometryErrorOf([&] { LevelSet::FromMesh(open, {.voxelSize = 0.1}); });
  EXPECT_NE(e.find("open"), std::string::npos) << e;
  const Mesh cube = testing::UnitCube();
  EXPECT_THROW(LevelSet::FromMesh(cube, {.voxelSize = 0.0}), InvalidInput);
  EXPECT_THROW(LevelSet::FromMesh(cube, {.voxelSize = -0.1}), InvalidInput);
  EXPECT_THROW(LevelSet::FromMesh(cube, {.voxelSize = std::nan("")}), InvalidInput);
  EXPECT_THROW(LevelSet::FromMesh(cube, {.voxelSize = 0.1, .halfWidth = 1.0}), InvalidInput);
  EXPECT_THROW(LevelSetOptions::FromTolerance(Tolerance::Chordal(-1.0)), InvalidInput);
  // Too many voxels: refused before any allocation, naming the limit.
  const std::string fine = GeometryErrorOf([&] { LevelSet::FromMesh(cube, {.voxelSize = 1e-5}); });
  EXPECT_NE(fine.find("kMaxLevelSetVoxels"), std::string::npos) << fine;
  const LevelSet s = LevelSet::FromMesh(cube, {.voxelSize = 0.1});
  // An offset of more than kMaxOffsetVoxels voxels (half a voxel per step) is refused up front.
  const std::string far = GeometryErrorOf([&] { s.Offset(30.0); });
  EXPECT_NE(far.find("kMaxOffsetVoxels"), std::string::npos) << far;
  EXPECT_NE(GeometryErrorOf([&] { s.Offset(-1e4); }).find("kMaxOffsetVoxels"), std::string::npos);
  EXPECT_THROW(s.Offset(std::nan("")), InvalidInput);
  EXPECT_THROW(s.ToMesh(1.5), InvalidInput);
  EXPECT_THROW(Union(s, LevelSet::FromMesh(cube, {.voxelSize = 0.2})), InvalidInput);
}

}  // namespace
}  // namespace gestalt
