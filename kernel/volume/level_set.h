// LevelSet: a narrow-band signed distance field on a sparse voxel grid (OpenVDB behind an
// opaque pointer; kernel/volume/level_set.cpp is the only file that includes OpenVDB).
//
// Negative inside, positive outside, |value| the distance to the surface within the band
// (halfWidth voxels each side), clamped to +-band beyond it. What meshes cannot do simply is
// cheap here: booleans are min/max of the fields, and Offset(d) moves the surface by d along
// its normals (d > 0 dilates: a sphere of radius r becomes one of radius r + d; convex edges
// round off with radius d). ToMesh extracts the zero surface again (OpenVDB volumeToMesh).
// Values: immutable, copies share the grid.
#pragma once

#include <cstddef>
#include <memory>

#include "kernel/core/bbox.h"
#include "kernel/core/tolerance.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

class Solid;

namespace internal {
struct VdbLevelSet;
}

// Largest voxel count (estimated before any allocation: the narrow band of the surface, or of
// its offset) a level set may have; 2^25 voxels is about 250 MB in OpenVDB. Beyond it the call
// throws GeometryError naming this limit.
inline constexpr std::size_t kMaxLevelSetVoxels = std::size_t{1} << 25;
// Largest |offset| / voxelSize LevelSet::Offset accepts: it moves the surface half a voxel per
// step (each step a pass over the band), so this bounds its time (measured ~70 ms per step for
// a 30k-voxel band; docs/BENCHMARKS.md). Beyond it: GeometryError naming this limit.
inline constexpr double kMaxOffsetVoxels = 256.0;

struct LevelSetOptions {
  // Voxel edge length, > 0 (InvalidInput otherwise). FromTolerance picks tolerance.chordal:
  // the zero surface of a smooth shape is then met to a small fraction of it (measured in
  // docs/BENCHMARKS.md, "Level sets"); sharp edges and corners are cut by up to about a voxel.
  double voxelSize = 0.0;
  // Narrow band half width in voxels (>= 2; OpenVDB's default is 3).
  double halfWidth = 3.0;
  static LevelSetOptions FromTolerance(const Tolerance& tolerance);
};

struct LevelSetMesh {
  Mesh mesh;             // the zero surface: triangles, outward (empty for an empty level set)
  double voxelSize = 0;  // of the level set it came from
  // Measured: the largest |value| of the field (trilinear) at the triangles' centroids and
  // edge midpoints, in model units: how far the triangles stray from the zero surface of the
  // field. (The field's own error against the exact shape is of order voxelSize^2 / radius of
  // curvature on smooth parts; tests and docs/BENCHMARKS.md measure it against exact shapes.)
  double levelSetDeviation = 0;
};

class LevelSet {
 public:
  // The empty level set with voxel size 1.
  LevelSet();

  // The signed distance field of a closed solid mesh (checked: GeometryError naming the first
  // defect, e.g. "open mesh: 3 open edges"). InvalidInput for voxelSize <= 0 or non-finite,
  // halfWidth < 2; GeometryError naming kMaxLevelSetVoxels when the band
  // would exceed it. An empty mesh gives the empty level set.
  static LevelSet FromMesh(const Mesh& mesh, const LevelSetOptions& options);
  static LevelSet FromSolid(const Solid& solid, const LevelSetOptions& options);

  double VoxelSize() const;
  double HalfWidth() const;  // of the band, in model units
  bool Empty() const;        // no voxel inside
  std::size_t ActiveVoxelCount() const;
  BBox Bounds() const;       // of the active voxels (empty box for the empty level set)
  // The field at p (trilinear), clamped to +-HalfWidth() outside the band.
  double SignedDistance(const Vec3& p) const;

  // The surface moved by `distance` along its normals (> 0 dilates, < 0 erodes), the band
  // rebuilt; in steps of half a voxel, so the cost grows with |distance| / voxelSize.
  // InvalidInput for a non-finite distance; GeometryError naming kMaxOffsetVoxels when
  // |distance| is more voxels than that, or kMaxLevelSetVoxels when the dilated band would
  // exceed it.
  LevelSet Offset(double distance) const;

  // The zero surface as triangles. adaptivity in [0, 1]: 0 keeps one quad per voxel crossing,
  // larger values merge flat regions (fewer triangles, larger deviation).
  LevelSetMesh ToMesh(double adaptivity = 0.0) const;

  const std::shared_ptr<const internal::VdbLevelSet>& Grid() const { return grid_; }
  static LevelSet FromGrid(std::shared_ptr<const internal::VdbLevelSet> grid);

 private:
  std::shared_ptr<const internal::VdbLevelSet> grid_;
};

// Booleans of level sets with the same voxel size (InvalidInput otherwise): min / max of the
// fields. The operands are not changed. An empty operand decides alone, whatever its voxel
// size: Union(LevelSet(), b) is b, so unions can start from the empty level set.
LevelSet Union(const LevelSet& a, const LevelSet& b);
LevelSet Intersection(const LevelSet& a, const LevelSet& b);
LevelSet Difference(const LevelSet& a, const LevelSet& b);

}  // namespace gestalt
