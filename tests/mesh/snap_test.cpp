// SnapToGrid (kernel/mesh/snap.h) on meshes built by hand: the grids' values, a vertex that
// snaps onto its neighbour, thin parts, inputs that are not solids, coincident copies.
#include "kernel/mesh/snap.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "kernel/mesh/weld.h"

namespace gestalt {
namespace {

// An axis-aligned box from lo to hi: 8 vertices, 12 outward triangles.
Mesh Box(const Vec3& lo, const Vec3& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

bool OnGrid(const Mesh& m, const SnapGrid& g) {
  for (const Vec3& p : m.positions)
    for (int c = 0; c < 3; ++c)
      if (g.Snap(p[c], c) != p[c]) return false;
  return true;
}

TEST(SnapGrid, Float32ValuesAndSpacing) {
  const SnapGrid g = SnapGrid::Float32();
  EXPECT_EQ(g.Snap(0.1, 0), static_cast<double>(0.1f));
  EXPECT_EQ(g.Snap(1e6 + 0.03, 2), 1e6);  // floats near 1e6 are 1/16 apart
  EXPECT_EQ(g.Spacing(10.0), std::ldexp(1.0, -20));
  EXPECT_EQ(g.Spacing(1e6), 0.0625);
}

TEST(SnapGrid, QuantizedValuesAreDracosFloatArithmetic) {
  // Given 2 bits over [0.5, 1.5]: step = 1/3 in float32, values 0.5 + float(q) * step.
  const SnapGrid g = SnapGrid::Quantized({0.5f, 0.5f, 0.5f}, 1.0f, 2);
  const float step = 1.0f / 3.0f;
  EXPECT_EQ(g.step, step);
  EXPECT_EQ(g.maxIndex, 3u);
  EXPECT_EQ(g.Snap(0.8, 1), static_cast<double>(1.0f * step + 0.5f));
  EXPECT_EQ(g.Snap(1.2, 1), static_cast<double>(2.0f * step + 0.5f));
  EXPECT_EQ(g.Snap(9.0, 1), static_cast<double>(3.0f * step + 0.5f));  // clamped to the last index
  EXPECT_EQ(g.Spacing(100.0), static_cast<double>(step));
  EXPECT_EQ(g.Spacing(1e7), 1.0);  // floats near 1e7 are 1 apart: coarser than the step
  EXPECT_THROW(SnapGrid::Quantized({0, 0, 0}, 1.0f, 31), InvalidInput);
}

TEST(SnapToGrid, VertexThatSnapsOntoItsNeighbourIsCollapsed) {
  // Given the box [1,2]^3 with its edge (1,1,1)-(2,1,1) split at x = 1 + 1e-9 (float32 has
  // nothing between 1 and 1 + 1.2e-7), when snapped to float32, then the split vertex merges
  // into the corner: the plain box, 12 triangles, valid, one collapse.
  Mesh m = Box({1, 1, 1}, {2, 2, 2});
  const std::uint32_t s = 8;
  m.positions.emplace_back(1.0 + 1e-9, 1.0, 1.0);
  // The edge 0-1 is used by {0, 2, 1} and {0, 1, 4}: split both.
  m.triangles[0] = {0, 2, s};
  m.triangles.push_back({s, 2, 1});
  m.triangles[4] = {0, s, 4};
  m.triangles.push_back({s, 1, 4});
  ASSERT_TRUE(Validate(m).ValidSolid());
  // Without the repair the float32 mesh has two degenerate triangles.
  Mesh cast = m;
  for (Vec3& p : cast.positions)
    for (int c = 0; c < 3; ++c) {
      volatile float f = static_cast<float>(p[c]);  // volatile: without it the -O3 build of this test left the value unrounded
      p[c] = f;
    }
  const ValidationReport castReport = Validate(cast);
  EXPECT_EQ(castReport.Count(DefectKind::kDegenerateTriangle), 2u);

  const SnapResult r = SnapToGrid(m, SnapGrid::Float32());
  EXPECT_TRUE(r.report.inputWasSolid);
  EXPECT_TRUE(Validate(r.mesh).ValidSolid());
  EXPECT_EQ(r.mesh.TriangleCount(), 12u);
  EXPECT_EQ(r.mesh.VertexCount(), 8u);
  EXPECT_EQ(r.report.collapses, 1u);
  EXPECT_NEAR(r.report.maxVertexMove, 1e-9, 1e-15);
  EXPECT_TRUE(OnGrid(r.mesh, SnapGrid::Float32()));
  EXPECT_DOUBLE_EQ(SignedVolume(r.mesh), 1.0);
}

TEST(SnapToGrid, PartsThinnerThanTheGridVanish) {
  // Given a slab 1e-9 thick at z = 10 (floats 9.5e-7 apart there), a hollow box whose wall is
  // 1e-9 thick (an outer shell and an inward cavity shell: one part) and a unit cube, when
  // snapped to float32, then only the cube is left.
  Mesh m = Box({0, 0, 10}, {10, 10, 10 + 1e-9});
  Mesh hollow = Box({20, 0, 0}, {30, 10, 10});
  hollow.Append(Box({20 + 1e-9, 1e-9, 1e-9}, {30 - 1e-9, 10 - 1e-9, 10 - 1e-9}).Flipped());
  m.Append(hollow);
  m.Append(Box({40, 0, 0}, {41, 1, 1}));
  ASSERT_TRUE(Validate(m).ValidSolid());
  const SnapResult r = SnapToGrid(m, SnapGrid::Float32());
  EXPECT_EQ(r.report.removedParts, 2u);
  EXPECT_EQ(r.report.removedTriangles, 36u);
  ASSERT_EQ(r.mesh.TriangleCount(), 12u);
  EXPECT_TRUE(Validate(r.mesh).ValidSolid());
  EXPECT_DOUBLE_EQ(SignedVolume(r.mesh), 1.0);
  // A slab 1e-5 thick (10 spacings) stays.
  const SnapResult kept = SnapToGrid(Box({0, 0, 10}, {10, 10, 10 + 1e-5}), SnapGrid::Float32());
  EXPECT_EQ(kept.report.removedParts, 0u);
  EXPECT_TRUE(Validate(kept.mesh).ValidSolid());
}

TEST(SnapToGrid, MeshesThatAreNotSolidsAreReturnedAsTheyAre) {
  Mesh open = Box({0.1, 0.1, 0.1}, {1, 1, 1});
  open.triangles.pop_back();
  const SnapResult r = SnapToGrid(open, SnapGrid::Float32());
  EXPECT_FALSE(r.report.inputWasSolid);
  EXPECT_EQ(r.mesh.positions, open.positions);
  // Two boxes crossing each other, with corners that float32 moves: not a solid either.
  Mesh crossing = Box({0.1, 0.1, 0.1}, {1, 1, 1});
  crossing.Append(Box({0.5, 0.5, 0.5}, {1.7, 1.7, 1.7}));
  const SnapResult c = SnapToGrid(crossing, SnapGrid::Float32());
  EXPECT_FALSE(c.report.inputWasSolid);
  EXPECT_EQ(c.mesh.positions, crossing.positions);
}

TEST(SnapToGrid, CoincidentCopiesAreSeparatedWhereTheFileWelds) {
  // Given two unit cubes sharing the edge x = 1, y = 1 (a Solid keeps one vertex copy per cube
  // there), when snapped for a format with shared vertices, then the mesh is kept as it is; for
  // STL, which welds equal positions, one copy at each end moves to a neighbouring float, so
  // the welded mesh (what a reader sees) is a valid solid.
  Mesh m = Box({0, 0, 0}, {1, 1, 1});
  m.Append(Box({1, 1, 0}, {2, 2, 1}));
  ASSERT_TRUE(Validate(m).ValidSolid());
  ASSERT_FALSE(Validate(Weld(m).mesh).ValidSolid());
  const SnapResult r = SnapToGrid(m, SnapGrid::Float32());
  EXPECT_EQ(r.mesh.positions, m.positions);
  EXPECT_EQ(r.report.separated, 0u);
  const SnapResult stl = SnapToGrid(m, SnapGrid::Float32(), {.weldsEqualPositions = true});
  EXPECT_EQ(stl.report.separated, 2u);
  EXPECT_LE(stl.report.maxVertexMove, std::sqrt(3.0) * std::ldexp(1.0, -23));
  const WeldResult welded = Weld(stl.mesh);
  EXPECT_EQ(welded.mergedVertices, 0u);
  EXPECT_TRUE(Validate(welded.mesh).ValidSolid());
  EXPECT_TRUE(OnGrid(stl.mesh, SnapGrid::Float32()));
}

}  // namespace
}  // namespace gestalt
