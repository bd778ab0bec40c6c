// The exact limit surface of a subdivision cage as trees of cells, one tree per base face (the
// cage's faces; the level-1 quads when a Catmull–Clark cage has other polygons). A cell's four
// children are exactly its faces one level finer, so its corners are vertices of some level,
// held at their exact limit points. A regular cell holds its polynomial piece (a bicubic Bézier
// patch, a quartic triangular Bézier patch; children by de Casteljau); an irregular one is face
// g of a level of OpenSubdiv's refinement of its ring (children by refining that ring once
// more: RefineRing). Cells are made on demand and kept. Parameters in a base face are integers
// in units of 2^-kCellBits (corners (0,0), (1,0), (1,1), (0,1) resp. (0,0), (1,0), (0,1)).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "kernel/surface/bezier_surface.h"
#include "kernel/surface/internal/subdivision_bound.h"
#include "kernel/surface/internal/triangle_bezier.h"

namespace gestalt::internal {

constexpr int kCellBits = 28;
constexpr std::int32_t kCellOne = std::int32_t{1} << kCellBits;
using CellPt = std::array<std::int32_t, 2>;

inline Vec2 ToUnit(const CellPt& p) { return Vec2(p[0], p[1]) / static_cast<double>(kCellOne); }

struct Cell {
  int face = 0;   // base face
  int n = 4;      // corners: 4 (Catmull–Clark) or 3 (Loop)
  int depth = 0;
  std::array<CellPt, 4> p{};         // corner parameters in the base face, counter-clockwise
  std::array<LimitPoint, 4> c{};     // the exact limit at the corners
  // Regular: the polynomial piece (its parameters along corner 0 -> 1 and 0 -> 3 resp. 0 -> 2).
  std::optional<BezierSurface> cc;
  std::optional<TriangleBezier> tri;
  // Irregular: face g of `level` of a refinement (null: the global one).
  std::shared_ptr<const Refined> ref;
  int level = 0, g = 0;
  int child = -1;      // first of 4 consecutive children, once made
  bool stuck = false;  // irregular, and OpenSubdiv refused to refine its ring on its own
};

class LimitTree {
 public:
  // Throws InvalidInput for a cage OpenSubdiv refuses (BuildRefined's errors).
  LimitTree(const PolygonMesh& cage, const SubdivisionOptions& options, std::size_t maxCells);

  const Far::TopologyLevel& Base() const { return global_.refiner->GetLevel(base_); }
  int BaseLevel() const { return base_; }
  int BaseFaces() const { return Base().GetNumFaces(); }
  bool Loop() const { return loop_; }
  std::size_t Size() const { return cells_.size(); }
  const Cell& operator[](int i) const { return cells_[static_cast<std::size_t>(i)]; }
  LevelView View(const Cell& c) const;

  // Makes the four children of cell i; false when it cannot be refined (stuck). Throws
  // GeometryError when the tree would exceed maxCells.
  bool MakeChildren(int i);
  // Drops the polynomial of a cell whose children replace it (memory).
  void DropPolynomial(int i);
  // The limit at z, a parameter of cell i that is a vertex of some finer level (dyadic).
  LimitPoint At(int i, const CellPt& z);
  // The limit at any parameter of base face f. Exact up to rounding, except closer than
  // 2^-kMaxEvalDepth (in the face's parameters) to an irregular corner, where the corner's limit
  // is returned.
  LimitPoint Evaluate(int f, const Vec2& uv);

  static bool Contains(const Cell& c, const CellPt& z);
  // The polynomial piece of a regular cell at a parameter of its base face.
  static LimitPoint Polynomial(const Cell& c, const Vec2& uv);

  static constexpr int kMaxEvalDepth = 26;

 private:
  void Classify(Cell& c) const;

  bool loop_ = false;
  int base_ = 0;
  std::size_t maxCells_;
  Refined global_;
  std::vector<Cell> cells_;  // cells_[f] is the root of base face f
};

}  // namespace gestalt::internal
