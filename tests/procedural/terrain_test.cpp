// Fractal terrain: on-demand regeneration is bitwise, the level bound holds against the finest
// level measured exactly, the block is a valid closed solid.
#include "kernel/procedural/terrain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

TerrainOptions Options(double h = 0.7, std::uint64_t seed = 42) {
  TerrainOptions o;
  o.cellSize = 2.0;
  o.amplitude = 0.5;
  o.roughness = h;
  o.seed = seed;
  return o;
}

TEST(Terrain, TileGeneratedAloneEqualsTheRegionOfALargerGenerationBitwise) {
  // Given a 40 x 30 block at level 6 and tiles inside it (including negative indices)
  const FractalTerrain t(Options());
  const HeightGrid big = t.Heights(6, -17, -5, 40, 30);
  for (const auto& [i0, j0, nx, ny] : {std::array<int, 4>{-17, -5, 1, 1}, {-3, 4, 7, 3}, {5, 11, 18, 14}, {22, 24, 1, 1}}) {
    // When the tile is generated alone
    const HeightGrid tile = t.Heights(6, i0, j0, nx, ny);
    // Then every height is bitwise the larger block's
    for (int j = j0; j < j0 + ny; ++j)
      for (int i = i0; i < i0 + nx; ++i) ASSERT_EQ(tile.At(i, j), big.At(i, j)) << i << "," << j;
  }
}

TEST(Terrain, CoarseLevelVerticesAreTheFineLevelsAtTheSamePoints) {
  const FractalTerrain t(Options());
  const HeightGrid coarse = t.Heights(3, -4, -4, 9, 9);
  const HeightGrid fine = t.Heights(7, -64, -64, 129, 129);
  for (int j = -4; j <= 4; ++j)
    for (int i = -4; i <= 4; ++i) ASSERT_EQ(coarse.At(i, j), fine.At(16 * i, 16 * j));
}

TEST(Terrain, NewPointIsTheEdgeMidpointPlusABoundedDisplacement) {
  // Given level 0 and 1 over one cell: the five new points of level 1 lie within
  // amplitude 2^-H of the midpoints of the edges they split (by hand: the lecture's rule).
  const FractalTerrain t(Options(0.7));
  const HeightGrid l0 = t.Heights(0, 0, 0, 2, 2), l1 = t.Heights(1, 0, 0, 3, 3);
  const double d = 0.5 * std::exp2(-0.7);
  EXPECT_EQ(t.DisplacementBound(1), d);
  const auto near = [&](double v, double a, double b) { return std::abs(v - 0.5 * (a + b)) < d; };
  EXPECT_TRUE(near(l1.At(1, 0), l0.At(0, 0), l0.At(1, 0)));
  EXPECT_TRUE(near(l1.At(0, 1), l0.At(0, 0), l0.At(0, 1)));
  EXPECT_TRUE(near(l1.At(1, 1), l0.At(0, 0), l0.At(1, 1)));  // the diagonal
  EXPECT_TRUE(near(l1.At(2, 1), l0.At(1, 0), l0.At(1, 1)));
  EXPECT_TRUE(near(l1.At(1, 2), l0.At(0, 1), l0.At(1, 1)));
  for (double h : l0.heights) EXPECT_LT(std::abs(h), 0.5);
  // and a different seed gives different heights, the same seed the same
  EXPECT_NE(FractalTerrain(Options(0.7, 43)).Heights(1, 0, 0, 3, 3).heights, l1.heights);
  EXPECT_EQ(FractalTerrain(Options(0.7, 42)).Heights(1, 0, 0, 3, 3).heights, l1.heights);
}

// The level-k mesh (linear on its triangles) at lattice point (I, J) of level K > k.
double CoarseMeshAt(const TerrainTessellated& coarse, std::int64_t I, std::int64_t J, int K) {
  const int s = 1 << (K - coarse.level);
  const std::int64_t a = I / s, b = J / s;  // the tests use non-negative indices
  const double u = double(I - a * s) / s, v = double(J - b * s) / s;
  const int nx = coarse.cellsX + 1;
  const auto z = [&](std::int64_t da, std::int64_t db) {
    const std::int64_t ia = std::min<std::int64_t>(a + da - coarse.i0, coarse.cellsX);
    const std::int64_t jb = std::min<std::int64_t>(b + db - coarse.j0, coarse.cellsY);
    return coarse.mesh.positions[static_cast<std::size_t>(jb * nx + ia)].z();
  };
  if (u >= v) return z(0, 0) + u * (z(1, 0) - z(0, 0)) + v * (z(1, 1) - z(1, 0));
  return z(0, 0) + u * (z(1, 1) - z(0, 1)) + v * (z(0, 1) - z(0, 0));
}

TEST(Terrain, MeshAtTheChosenLevelIsWithinTheReportedBoundOfTheFinestLevel) {
  for (double h : {0.4, 0.8, 1.2}) {
    const FractalTerrain t(Options(h));
    const TerrainRegion region{{0.0, 0.0}, {6.0, 4.0}};
    for (int level : {0, 1, 3}) {
      // Given the mesh for a tolerance just above level's bound, and the finest level K = level + 5
      const double tol = t.RemainingBound(level) * 1.001;
      const TerrainTessellated m = t.Tessellate(region, Tolerance::Chordal(tol));
      ASSERT_EQ(m.level, level) << "the smallest level that meets the tolerance";
      ASSERT_LE(m.chordalError, tol);
      const int K = m.level + 5;
      const int s = 1 << 5;
      const HeightGrid fine = t.Heights(K, m.i0 * s, m.j0 * s, m.cellsX * s + 1, m.cellsY * s + 1);
      // When both are compared at every fine vertex (both are linear on the fine triangles, so
      // this is the exact largest height difference)
      double worst = 0.0;
      for (std::int64_t J = fine.j0; J < fine.j0 + fine.ny; ++J)
        for (std::int64_t I = fine.i0; I < fine.i0 + fine.nx; ++I)
          worst = std::max(worst, std::abs(fine.At(I, J) - CoarseMeshAt(m, I, J, K)));
      // Then it is within the reported bound, and within the finite sum over the levels used
      double partial = 0.0;
      for (int k = m.level + 1; k <= K; ++k) partial += t.DisplacementBound(k);
      EXPECT_LE(worst, m.chordalError) << "H " << h << " tol " << tol;
      EXPECT_EQ(t.MeasureDeviation(m, K), worst);
      EXPECT_LE(worst, partial * (1 + 1e-12));
      EXPECT_GT(worst, 0.1 * partial) << "the bound should not be vacuous here";
    }
  }
}

TEST(Terrain, BoundIsTheGeometricSeries) {
  const FractalTerrain t(Options(0.5));
  double sum = 0.0;
  for (int k = 200; k >= 4; --k) sum += t.DisplacementBound(k);
  EXPECT_NEAR(t.RemainingBound(3), sum, 1e-9);
  EXPECT_DOUBLE_EQ(t.HeightBound(), t.DisplacementBound(0) + t.RemainingBound(0));
}

TEST(Terrain, CoversTheRegionWithLatticeCells) {
  TerrainOptions o = Options();
  o.origin = {10.0, -3.0};
  const FractalTerrain t(o);
  const TerrainTessellated m = t.TessellateLevel({{10.5, -3.0}, {13.0, 0.1}}, 2);  // h = 0.5
  EXPECT_EQ(m.i0, 1);
  EXPECT_EQ(m.j0, 0);
  EXPECT_EQ(m.cellsX, 5);
  EXPECT_EQ(m.cellsY, 7);
  EXPECT_EQ(m.mesh.TriangleCount(), 2u * 5 * 7);
  // The grid's own neighbour walk measures what the general edge-map measure does.
  EXPECT_NEAR(m.angleError, internal::MaxNormalAngle(m.mesh), 1e-15);
  EXPECT_GT(m.angleError, 0.0);
  const BBox b = m.mesh.Bounds();
  EXPECT_EQ(b.min.x(), 10.5);
  EXPECT_EQ(b.max.y(), 0.5);
}

TEST(Terrain, BlockIsAValidClosedSolidWithTheVolumeOfItsPrisms) {
  const FractalTerrain t(Options());
  const TerrainTessellated surface = t.TessellateLevel({{0.0, 0.0}, {3.0, 2.0}}, 3);
  TerrainMeshOptions solid;
  solid.solid = true;
  solid.base = -2.0;
  const TerrainTessellated block = t.TessellateLevel({{0.0, 0.0}, {3.0, 2.0}}, 3, solid);
  const ValidationReport report = Validate(block.mesh);
  EXPECT_TRUE(report.ValidSolid());
  // The volume: over every surface triangle, its xy area times its mean height above the base.
  double volume = 0.0;
  for (const Triangle& tri : surface.mesh.triangles) {
    const Vec3 &a = surface.mesh.positions[tri[0]], &b = surface.mesh.positions[tri[1]], &c = surface.mesh.positions[tri[2]];
    const double area = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    volume += area * ((a.z() + b.z() + c.z()) / 3.0 + 2.0);
  }
  EXPECT_NEAR(SignedVolume(block.mesh), volume, 1e-12 * volume);
  // The default base is below every height the terrain can reach.
  solid.base = std::numeric_limits<double>::quiet_NaN();
  const TerrainTessellated deflt = t.TessellateLevel({{0.0, 0.0}, {3.0, 2.0}}, 3, solid);
  EXPECT_TRUE(Validate(deflt.mesh).ValidSolid());
  EXPECT_EQ(deflt.mesh.Bounds().min.z(), t.BaseDefault());
}

TEST(Terrain, FlatTerrainNeedsLevelZeroAndFarTilesStillRegenerate) {
  TerrainOptions flat = Options();
  flat.amplitude = 0.0;
  const FractalTerrain f(flat);
  EXPECT_EQ(f.LevelFor(Tolerance::Chordal(1e-9)), 0);
  EXPECT_EQ(f.Tessellate({{0.0, 0.0}, {4.0, 4.0}}, Tolerance::Chordal(1e-9)).mesh.TriangleCount(), 8u);
  // Far from the origin (indices near 2^40 at level 20) a tile is still the larger block's.
  const FractalTerrain t(Options());
  const std::int64_t far = std::int64_t{1} << 40;
  const HeightGrid big = t.Heights(20, far, -far, 16, 16), tile = t.Heights(20, far + 5, -far + 9, 3, 4);
  for (std::int64_t j = -far + 9; j < -far + 13; ++j)
    for (std::int64_t i = far + 5; i < far + 8; ++i) ASSERT_EQ(tile.At(i, j), big.At(i, j));
}

TEST(Terrain, BadInputIsRefusedWithAClearError) {
  TerrainOptions o = Options();
  o.roughness = 0.0;
  EXPECT_THROW(FractalTerrain{o}, InvalidInput);
  o = Options();
  o.amplitude = -1.0;
  EXPECT_THROW(FractalTerrain{o}, InvalidInput);
  o = Options();
  o.cellSize = std::nan("");
  EXPECT_THROW(FractalTerrain{o}, InvalidInput);
  const FractalTerrain t(Options());
  EXPECT_THROW(t.Heights(-1, 0, 0, 1, 1), InvalidInput);
  EXPECT_THROW(t.Heights(2, 0, 0, 0, 4), InvalidInput);
  EXPECT_THROW(t.Tessellate({{0.0, 0.0}, {0.0, 1.0}}, Tolerance::Chordal(0.1)), InvalidInput);
  // a tolerance that would need billions of triangles over this region
  EXPECT_THROW(t.Tessellate({{0.0, 0.0}, {1e4, 1e4}}, Tolerance::Chordal(1e-6)), InvalidInput);
  EXPECT_THROW(t.TessellateLevel({{1e300, 0.0}, {2e300, 1.0}}, 0), InvalidInput);
  EXPECT_THROW(t.Heights(0, std::int64_t{1} << 62, 0, 1, 1), InvalidInput);
  TerrainMeshOptions high;
  high.solid = true;
  high.base = 0.0;  // not below the terrain
  try {
    t.TessellateLevel({{0.0, 0.0}, {3.0, 2.0}}, 3, high);
    FAIL() << "a base above the terrain was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("below the lowest height"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gestalt
