// Fractal terrain by midpoint displacement (lecture 8.3.1, example 8.4 and remarks 8.5).
//
// The terrain is a height field over the whole plane, defined level by level on nested square
// lattices: level k has spacing h_k = cellSize · 2^-k and lattice points (i, j) at
// origin + (i, j) h_k. Each lattice cell (a, b)-(a+1, b+1) is split into two triangles by the
// diagonal (a, b)-(a+1, b+1); halving the lattice splits every triangle into four at its edge
// midpoints (the lecture's subdivision), so level k+1's triangulation refines level k's.
//   level 0:   height(i, j) = amplitude · r(seed, i, j, 0)
//   level k:   a point already on level k-1 keeps its height; a new point is the midpoint of
//              the level-(k-1) edge it splits (horizontal, vertical or diagonal) and gets
//              height = (height(end0) + height(end1)) / 2 + amplitude · 2^(-H k) · r(seed, i, j, k)
// with r in [-1, 1) a hash of (seed, i, j, k) (internal/hash.h) and H the roughness (the
// lecture's Δy = rnd · l^α with α = H). Every height is a pure function of (seed, lattice
// coordinates, level): a tile generated alone equals the same region of any larger generation
// bitwise, and a coarse level's vertices are bitwise the fine level's at the same points.
//
// The bound (PROVEN): the level-m mesh is the level-(m-1) mesh (linear on level-m triangles,
// because the triangulations are nested) plus a piecewise linear function that is 0 at the old
// vertices and below amplitude · 2^(-H m) in absolute value at the new ones; a linear function
// on a triangle takes its extremes at the corners, so the two meshes differ in height by at
// most amplitude · 2^(-H m) everywhere. Summing, the level-k mesh is within
//   RemainingBound(k) = sum_{m > k} amplitude 2^(-H m) = amplitude 2^(-H (k+1)) / (1 - 2^-H)
// in height of every finer level and of the limit surface, and a height difference bounds the
// distance both ways. (Diamond-square averages four neighbours instead of the edge's two ends;
// its new points are then not displacements of the coarse mesh, and no such data-free bound
// holds, which is why the lecture's edge-midpoint rule is the one used here.)
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/core/vec.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

// Finest level a terrain may be generated at (lattice indices stay far from overflow).
inline constexpr int kMaxTerrainLevel = 40;

struct TerrainOptions {
  Vec2 origin = Vec2::Zero();  // model position of lattice point (0, 0)
  double cellSize = 1.0;       // edge of a level-0 cell (model units, > 0)
  double amplitude = 1.0;      // level-0 heights lie in [-amplitude, amplitude) (>= 0)
  double roughness = 0.8;      // H > 0: level k displaces by at most amplitude 2^(-H k)
  std::uint64_t seed = 0;
};

// Heights of the level-`level` lattice points i0 <= i < i0 + nx, j0 <= j < j0 + ny.
struct HeightGrid {
  int level = 0;
  std::int64_t i0 = 0, j0 = 0;
  int nx = 0, ny = 0;
  std::vector<double> heights;  // nx * ny, index (j - j0) * nx + (i - i0)
  double At(std::int64_t i, std::int64_t j) const { return heights[static_cast<std::size_t>((j - j0) * nx + (i - i0))]; }
};

// A rectangle of interest in the xy plane: lo <= (x, y) <= hi.
struct TerrainRegion {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Ones();
};

struct TerrainMeshOptions {
  bool solid = false;  // add four walls and a flat bottom: a closed block (e.g. for printing)
  // Height of the bottom; NaN means BaseDefault(): below every height the terrain can reach,
  // so tiles printed separately share one bottom. Must be below every height of the tile.
  double base = std::numeric_limits<double>::quiet_NaN();
};

struct TerrainTessellated {
  Mesh mesh;                  // faceIds: 0 terrain surface, 1 walls, 2 bottom
  double chordalError = 0.0;  // proven bound: distance to the limit terrain (and any finer level)
  double angleError = 0.0;    // measured largest angle between neighbouring surface facets
  int level = 0;              // the lattice level used
  std::int64_t i0 = 0, j0 = 0;  // lattice range covered: i0..i0+cellsX, j0..j0+cellsY
  int cellsX = 0, cellsY = 0;
};

class FractalTerrain {
 public:
  // Throws InvalidInput for a non-positive cell size or roughness, a negative amplitude, or a
  // non-finite value.
  explicit FractalTerrain(const TerrainOptions& options);
  const TerrainOptions& Options() const { return options_; }

  // The heights of a block of lattice points at `level` (0 <= level <= kMaxTerrainLevel),
  // generated on demand from the coarser levels over the block's own footprint only.
  // Throws InvalidInput for a bad level or an empty or oversized block (above 2^28 points).
  HeightGrid Heights(int level, std::int64_t i0, std::int64_t j0, int nx, int ny) const;

  // amplitude 2^(-H level): the largest displacement a point new at `level` gets.
  double DisplacementBound(int level) const;
  // sum over m > level of DisplacementBound(m), the geometric series in closed form.
  double RemainingBound(int level) const;
  // amplitude / (1 - 2^-H): no height of any level exceeds it in absolute value.
  double HeightBound() const;
  // -HeightBound() - amplitude / 10 (or -cellSize / 10 for a flat terrain).
  double BaseDefault() const;
  // The smallest level whose RemainingBound (plus rounding) is at most tol.chordal; throws
  // InvalidInput when that exceeds kMaxTerrainLevel.
  int LevelFor(const Tolerance& tol) const;

  // The terrain over (at least) `region` at LevelFor(tol): the lattice cells of that level
  // that meet the region, two triangles each (counter-clockwise seen from +z), optionally
  // closed into a block. tol.angle is not pursued (a fractal's normals do not converge);
  // angleError reports the measured value. Throws InvalidInput for an empty region or one that
  // needs more than kMaxPrimitiveTriangles triangles at that level.
  TerrainTessellated Tessellate(const TerrainRegion& region, const Tolerance& tol,
                                const TerrainMeshOptions& meshOptions = {}) const;
  // The same at a given level (its bound is RemainingBound(level) plus rounding).
  TerrainTessellated TessellateLevel(const TerrainRegion& region, int level,
                                     const TerrainMeshOptions& meshOptions = {}) const;

  // The largest height difference between `coarse` (a result of this terrain) and the level
  // `fineLevel` >= coarse.level over the same lattice range, at every fine lattice point: both
  // are linear on the fine triangles, so this is the exact largest difference (a measurement
  // from below of what chordalError bounds from above). Throws InvalidInput for a finer level
  // than the coarse one's or above 2^28 fine points.
  double MeasureDeviation(const TerrainTessellated& coarse, int fineLevel) const;

 private:
  double RoundingAllowance() const;
  TerrainOptions options_;
};

}  // namespace gestalt
