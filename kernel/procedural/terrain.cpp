// Fractal terrain: heights level by level over a block's footprint (the argument and the bound
// are in terrain.h).
#include "kernel/procedural/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/mesh/primitives.h"
#include "kernel/procedural/internal/hash.h"
#include "kernel/procedural/internal/terrain_block.h"

namespace gestalt {
namespace {

constexpr std::int64_t kMaxGridPoints = std::int64_t{1} << 28;

std::int64_t FloorDiv2(std::int64_t v) { return v >= 0 ? v / 2 : -((-v + 1) / 2); }

bool Odd(std::int64_t v) { return (v & 1) != 0; }

// r(seed, i, j, level) in [-1, 1).
double Random(std::uint64_t seed, std::int64_t i, std::int64_t j, int level) {
  std::uint64_t h = internal::HashCombine(internal::Mix64(seed), static_cast<std::uint64_t>(i));
  h = internal::HashCombine(h, static_cast<std::uint64_t>(j));
  return internal::SignedUnit(internal::HashCombine(h, static_cast<std::uint64_t>(level)));
}

}  // namespace

FractalTerrain::FractalTerrain(const TerrainOptions& options) : options_(options) {
  const char* where = "FractalTerrain";
  if (!options.origin.allFinite()) throw InvalidInput("FractalTerrain: origin must be finite");
  internal::CheckPositive(options.cellSize, "cellSize", where);
  internal::CheckPositive(options.roughness, "roughness", where);
  if (!(options.amplitude >= 0.0) || !std::isfinite(options.amplitude)) {
    throw InvalidInput("FractalTerrain: amplitude must be finite and >= 0, not " + std::to_string(options.amplitude));
  }
}

HeightGrid FractalTerrain::Heights(int level, std::int64_t i0, std::int64_t j0, int nx, int ny) const {
  if (level < 0 || level > kMaxTerrainLevel) {
    throw InvalidInput("FractalTerrain::Heights: level must be in [0, " + std::to_string(kMaxTerrainLevel) + "], not " +
                       std::to_string(level));
  }
  if (nx <= 0 || ny <= 0 || std::int64_t{nx} * ny > kMaxGridPoints) {
    throw InvalidInput("FractalTerrain::Heights: the block must have between 1 and 2^28 points, not " +
                       std::to_string(nx) + " x " + std::to_string(ny));
  }
  const std::int64_t limit = std::int64_t{1} << 60;
  if (std::abs(i0) > limit || std::abs(j0) > limit) throw InvalidInput("FractalTerrain::Heights: lattice index out of range");
  HeightGrid g{level, i0, j0, nx, ny, std::vector<double>(static_cast<std::size_t>(nx) * ny)};
  if (level == 0) {
    for (int b = 0; b < ny; ++b)
      for (int a = 0; a < nx; ++a) g.heights[b * std::size_t(nx) + a] = options_.amplitude * Random(options_.seed, i0 + a, j0 + b, 0);
    return g;
  }
  // The parent block covers both ends of every edge a point of this block splits.
  const std::int64_t pi0 = FloorDiv2(i0), pj0 = FloorDiv2(j0);
  const std::int64_t pi1 = FloorDiv2(i0 + nx - 1) + 1, pj1 = FloorDiv2(j0 + ny - 1) + 1;
  const HeightGrid p = Heights(level - 1, pi0, pj0, static_cast<int>(pi1 - pi0 + 1), static_cast<int>(pj1 - pj0 + 1));
  const double scale = DisplacementBound(level);
  for (int b = 0; b < ny; ++b) {
    const std::int64_t j = j0 + b, pj = FloorDiv2(j);
    for (int a = 0; a < nx; ++a) {
      const std::int64_t i = i0 + a, pi = FloorDiv2(i);
      double& h = g.heights[b * std::size_t(nx) + a];
      if (!Odd(i) && !Odd(j)) {
        h = p.At(pi, pj);  // an old vertex keeps its height
        continue;
      }
      // The edge this point halves: horizontal, vertical or the cell's diagonal.
      const double e0 = p.At(pi, pj);
      const double e1 = p.At(Odd(i) ? pi + 1 : pi, Odd(j) ? pj + 1 : pj);
      h = 0.5 * (e0 + e1) + scale * Random(options_.seed, i, j, level);
    }
  }
  return g;
}

double FractalTerrain::DisplacementBound(int level) const {
  return options_.amplitude * std::exp2(-options_.roughness * level);
}

double FractalTerrain::RemainingBound(int level) const {
  return DisplacementBound(level + 1) / (1.0 - std::exp2(-options_.roughness));
}

double FractalTerrain::HeightBound() const { return options_.amplitude / (1.0 - std::exp2(-options_.roughness)); }

double FractalTerrain::BaseDefault() const {
  return options_.amplitude > 0.0 ? -HeightBound() - 0.1 * options_.amplitude : -0.1 * options_.cellSize;
}

// Each level rounds a height by at most 1.5 ulp of HeightBound (an add, a halving, a
// multiply-add); over kMaxTerrainLevel levels and both meshes compared, a few hundred ulps.
double FractalTerrain::RoundingAllowance() const {
  return 4.0 * (kMaxTerrainLevel + 2) * std::numeric_limits<double>::epsilon() * HeightBound();
}

int FractalTerrain::LevelFor(const Tolerance& tol) const {
  CheckTolerance(tol, "FractalTerrain::LevelFor");
  for (int k = 0; k <= kMaxTerrainLevel; ++k) {
    if (RemainingBound(k) + RoundingAllowance() <= tol.chordal) return k;
  }
  throw InvalidInput("FractalTerrain: chordal tolerance " + std::to_string(tol.chordal) +
                     " needs a level above kMaxTerrainLevel (" + std::to_string(kMaxTerrainLevel) + ")");
}

TerrainTessellated FractalTerrain::Tessellate(const TerrainRegion& region, const Tolerance& tol,
                                              const TerrainMeshOptions& meshOptions) const {
  return TessellateLevel(region, LevelFor(tol), meshOptions);
}

TerrainTessellated FractalTerrain::TessellateLevel(const TerrainRegion& region, int level,
                                                   const TerrainMeshOptions& meshOptions) const {
  const char* where = "FractalTerrain::Tessellate";
  if (!region.lo.allFinite() || !region.hi.allFinite() || !(region.lo.x() < region.hi.x()) ||
      !(region.lo.y() < region.hi.y())) {
    throw InvalidInput(std::string(where) + ": the region must be finite with lo < hi in x and y");
  }
  if (level < 0 || level > kMaxTerrainLevel) throw InvalidInput(std::string(where) + ": level out of range");
  const double h = std::ldexp(options_.cellSize, -level);
  const Vec2 lo = (region.lo - options_.origin) / h, hi = (region.hi - options_.origin) / h;
  const double kFar = 0x1.0p60;  // lattice indices stay representable (Heights checks the same)
  if (!(lo.cwiseAbs().maxCoeff() <= kFar && hi.cwiseAbs().maxCoeff() <= kFar)) {
    throw InvalidInput(std::string(where) + ": the region lies beyond 2^60 lattice cells of the origin at level " +
                       std::to_string(level));
  }
  const double cellsX = std::ceil(hi.x()) - std::floor(lo.x()), cellsY = std::ceil(hi.y()) - std::floor(lo.y());
  internal::CheckTriangleCount(2.0 * std::max(cellsX, 1.0) * std::max(cellsY, 1.0), where);
  TerrainTessellated out;
  out.level = level;
  out.i0 = static_cast<std::int64_t>(std::floor(lo.x()));
  out.j0 = static_cast<std::int64_t>(std::floor(lo.y()));
  out.cellsX = static_cast<int>(std::max(cellsX, 1.0));
  out.cellsY = static_cast<int>(std::max(cellsY, 1.0));
  const HeightGrid grid = Heights(level, out.i0, out.j0, out.cellsX + 1, out.cellsY + 1);
  out.mesh = internal::TerrainSurface(grid, options_.origin, h);
  out.angleError = internal::TerrainMaxNormalAngle(out.mesh, out.cellsX + 1, out.cellsY + 1);
  if (meshOptions.solid) {
    const double base = std::isnan(meshOptions.base) ? BaseDefault() : meshOptions.base;
    internal::CloseTerrainBlock(out.mesh, grid, base);
  }
  out.chordalError = RemainingBound(level) + RoundingAllowance();
  return out;
}

double FractalTerrain::MeasureDeviation(const TerrainTessellated& coarse, int fineLevel) const {
  const int d = fineLevel - coarse.level;
  if (d < 0 || d > 28) throw InvalidInput("FractalTerrain::MeasureDeviation: fineLevel must be in [level, level + 28]");
  const std::int64_t s = std::int64_t{1} << d;
  const std::int64_t fx = coarse.cellsX * s + 1, fy = coarse.cellsY * s + 1;
  if (fx * fy > kMaxGridPoints) throw InvalidInput("FractalTerrain::MeasureDeviation: more than 2^28 fine points");
  const HeightGrid fine = Heights(fineLevel, coarse.i0 * s, coarse.j0 * s, int(fx), int(fy));
  const int nx = coarse.cellsX + 1;
  const auto z = [&](std::int64_t a, std::int64_t b) {
    return coarse.mesh.positions[static_cast<std::size_t>(std::min<std::int64_t>(b, coarse.cellsY) * nx +
                                                          std::min<std::int64_t>(a, coarse.cellsX))].z();
  };
  double worst = 0.0;
  for (std::int64_t J = 0; J < fy; ++J) {
    for (std::int64_t I = 0; I < fx; ++I) {
      const std::int64_t a = I / s, b = J / s;
      const double u = double(I - a * s) / double(s), v = double(J - b * s) / double(s);
      // The coarse cell's triangle holding (u, v): below or above its diagonal.
      const double zc = u >= v ? z(a, b) + u * (z(a + 1, b) - z(a, b)) + v * (z(a + 1, b + 1) - z(a + 1, b))
                               : z(a, b) + u * (z(a + 1, b + 1) - z(a, b + 1)) + v * (z(a, b + 1) - z(a, b));
      worst = std::max(worst, std::abs(fine.heights[static_cast<std::size_t>(J * fx + I)] - zc));
    }
  }
  return worst;
}

}  // namespace gestalt
