// Snapping a valid solid to the grid of an output precision (float32, a quantization grid) so
// that it is still a valid solid at that precision: closed, 2-manifold, outward, without
// degenerate or self-intersecting triangles, judged on the snapped values themselves.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "kernel/mesh/mesh.h"

namespace gestalt {

// The values a file can hold for each coordinate.
struct SnapGrid {
  enum class Kind { kFloat32, kQuantized };
  Kind kind = Kind::kFloat32;
  // kQuantized (Draco's position quantization): the value of index q on axis c is
  // origin[c] + float(q) * step, both operations in float32, as Draco's decoder computes it;
  // q runs over 0 .. maxIndex.
  std::array<float, 3> origin{};
  float step = 0.0f;
  std::uint32_t maxIndex = 0;

  // Every coordinate to the nearest float32 (binary STL, glTF, GLB, Draco without quantization).
  static SnapGrid Float32() { return {}; }
  // Draco's grid for `bits` (1..30) over a cube of side `range` from `origin`: step =
  // range / (2^bits - 1) in float32.
  static SnapGrid Quantized(const std::array<float, 3>& origin, float range, int bits);

  // The grid value nearest x on axis `axis` (x within float32 range).
  double Snap(double x, int axis) const;
  // The largest distance between neighbouring grid values among coordinates of magnitude up to
  // `maxAbs`: the float32 ulp at maxAbs, or for kQuantized the larger of it and `step` (a
  // quantized value is stored as a float32 sum).
  double Spacing(double maxAbs) const;
};

struct SnapOptions {
  // The file welds equal positions on read (STL, a triangle soup; glTF and Draco, whose
  // writers copy vertices at creases): distinct vertices may not share a position in the
  // result (a solid touching itself cannot be written then).
  bool weldsEqualPositions = false;
};

struct SnapReport {
  bool inputWasSolid = false;    // false: the input was not a valid solid and is returned as it is
  double maxVertexMove = 0.0;    // the largest distance a vertex moved to its grid point
  double spacing = 0.0;          // the grid's spacing at the mesh's largest coordinate
  double repairEpsilon = 0.0;    // the last limit used: longest edge collapsed, highest cap flipped
  double repairBound = 0.0;      // the repair moves the surface by at most this (sum of rounds x epsilon)
  int rounds = 0;                // repair rounds that changed the mesh
  std::size_t collapses = 0;     // edges collapsed
  std::size_t flips = 0;         // cap edges flipped
  std::size_t nudges = 0;        // vertices moved on to a neighbouring grid value
  std::size_t separated = 0;     // of those, vertices moved off a position another vertex holds
  std::size_t removedParts = 0;  // parts (a shell with the cavities in its box) thinner than the grid
  std::size_t removedTriangles = 0;
};

struct SnapResult {
  Mesh mesh;
  SnapReport report;
};

// Snaps every vertex of `solid` to `grid` and repairs what that breaks, checked exactly on the
// snapped values. When `solid` is not a valid solid (open, non-manifold, inward, degenerate,
// or self-intersecting where the snapped mesh is), it is returned unchanged with
// report.inputWasSolid false. Otherwise:
//  - parts whose mean thickness 2 |volume| / area is below the grid's spacing at their largest
//    coordinate vanish (a part is a connected shell together with every shell whose bounding
//    box overlaps it, so a thin hollow shell is one part): they cannot be written as solids;
//  - triangles that became degenerate or intersect others are repaired by RepairRounding
//    (kernel/mesh/internal/rounding_repair.h) within epsilon = 2 x spacing, doubled while
//    nothing applies up to 32 x spacing: collapses of short edges (vertices snapped together
//    merge where the link condition keeps the mesh manifold) and cap flips; where defects
//    remain, their corners move to a neighbouring grid value (one step per axis, nearest the
//    input position first) that leaves none of their triangles bad. No vertex leaves the grid;
//  - `weldsEqualPositions`: distinct vertices at one position (a solid touching itself, or
//    sheets snapped together) are moved apart the same way.
// The result is a valid solid whose every position is a grid value, or empty (all parts thin).
// Throws GeometryError when the repair cannot make it valid, or when `weldsEqualPositions` and
// two distinct vertices still share a position (the file would read back non-manifold there).
SnapResult SnapToGrid(const Mesh& solid, const SnapGrid& grid, const SnapOptions& options = {});

}  // namespace gestalt
