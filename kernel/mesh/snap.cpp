// Snapping a valid solid to an output grid (kernel/mesh/snap.h).
//
// Why: a Mesh of doubles that is a valid solid can stop being one when a file stores float32
// (binary STL, glTF, Draco) or a quantization grid (Draco): distinct doubles round to one
// float, so an edge shorter than the float spacing becomes a point and its triangles
// degenerate, a vertex within a spacing of a face lands on or across it, and a part thinner
// than a spacing folds flat (measured: sphere - 3 cylinders, $fn 32, read from OpenSCAD's
// .csg, gave an STL with 16 non-manifold edges).
//
// How (all decisions exact, on the values the file will hold):
//  1. parts thinner than the grid vanish: a part is a connected shell together with the shells
//     whose bounding boxes overlap it (a cavity is inside its shell's box), its thickness
//     2 |V| / A (a slab of thickness t has area 2S and volume S t); below the grid's spacing at
//     the part's largest coordinate it cannot be written as a solid (a 1e-9 shell near 10,
//     where floats are 9.5e-7 apart) and is removed whole, before snapping;
//  2. every coordinate goes to its nearest grid value;
//  3. the triangles with a moved corner are tested (degenerate: collinear corners; against all
//     triangles: intersections, with coincident vertices counted as one). Where the snapped
//     mesh intersects, the same pairs are tested on the input: if they intersect there too the
//     input was not a valid solid and is written as it is;
//  4. RepairRounding (kernel/mesh/internal/rounding_repair.cpp) collapses edges no longer than
//     epsilon = kRepairSpacings x spacing, shortest first (so vertices snapped
//     together merge first), under the link condition, and flips caps no higher than epsilon.
//     The kept end of a collapse keeps its grid position and flips move no vertex, so the
//     result is still on the grid; the surface moves by at most rounds x epsilon beyond the
//     snapping itself. Where defects remain (a vertex snapped across a face or an edge that is
//     neither short nor a cap's: example017's slot walls), their corners move to a neighbouring
//     grid value, nearest their input position first, where none of their triangles is bad
//     (nudges); then epsilon doubles, up to kMaxRepairSpacings x spacing;
//  5. for a format that welds equal positions (STL), distinct vertices at one position (not
//     joined by an edge: that edge would be degenerate, hence repaired; welding them would give
//     a vertex with two fans) are moved apart the same way, or refused;
//  6. the result is checked again where the repair changed it (closed, manifold, outward, no
//     degenerate or duplicate triangle; the repair's last test covered the intersections).
#include "kernel/mesh/snap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/core/union_find.h"
#include "kernel/mesh/internal/rounding_repair.h"
#include "kernel/mesh/internal/topology.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

// Collapses and flips first remove features up to kRepairSpacings grid spacings; where defects
// remain, the limit doubles up to kMaxRepairSpacings (coarse quantization grids, e.g. Draco at
// 11 bits, where whole slivers lie below one step).
constexpr double kRepairSpacings = 2.0;
constexpr double kMaxRepairSpacings = 32.0;

double FloatValue(float q, float step, float origin) {
  const float scaled = q * step;  // float32 arithmetic, as Draco's dequantizer does it
  return static_cast<double>(scaled + origin);
}

// The triangles of the parts thinner than `grid` (step 1), marked per triangle; their count.
std::size_t MarkThinParts(const Mesh& m, const SnapGrid& grid, std::vector<char>& thin, std::size_t& parts) {
  const internal::Components comps = internal::TriangleComponents(m);
  std::vector<BBox> boxes(comps.count);
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::uint32_t v : m.triangles[f]) boxes[comps.ofTriangle[f]].Add(m.positions[v]);
  std::vector<double> sixVolume(comps.count, 0.0), twiceArea(comps.count, 0.0);
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const std::uint32_t c = comps.ofTriangle[f];
    const Vec3 o = boxes[c].Center();
    const Triangle& t = m.triangles[f];
    const Vec3 a = m.positions[t[0]] - o, b = m.positions[t[1]] - o, d = m.positions[t[2]] - o;
    sixVolume[c] += a.dot(b.cross(d));
    twiceArea[c] += (b - a).cross(d - a).norm();
  }
  // Parts: components whose boxes overlap (sweep along x).
  UnionFind part(comps.count);
  std::vector<std::uint32_t> order(comps.count);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return boxes[a].min.x() < boxes[b].min.x(); });
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size() && boxes[order[j]].min.x() <= boxes[order[i]].max.x(); ++j)
      if (boxes[order[i]].Overlaps(boxes[order[j]])) part.Unite(order[i], order[j]);
  std::vector<double> partSixVolume(comps.count, 0.0), partTwiceArea(comps.count, 0.0), partMaxAbs(comps.count, 0.0);
  for (std::uint32_t c = 0; c < comps.count; ++c) {
    const std::uint32_t p = part.Find(c);
    partSixVolume[p] += sixVolume[c];
    partTwiceArea[p] += twiceArea[c];
    partMaxAbs[p] = std::max({partMaxAbs[p], boxes[c].min.cwiseAbs().maxCoeff(), boxes[c].max.cwiseAbs().maxCoeff()});
  }
  std::vector<char> thinPart(comps.count, 0);
  parts = 0;
  for (std::uint32_t p = 0; p < comps.count; ++p) {
    if (part.Find(p) != p) continue;
    // thickness 2 V / A = 2 (sixVolume / 6) / (twiceArea / 2) = sixVolume / (1.5 twiceArea)
    const double thickness = std::abs(partSixVolume[p]) / (1.5 * partTwiceArea[p]);
    if (thickness < grid.Spacing(partMaxAbs[p])) {
      thinPart[p] = 1;
      ++parts;
    }
  }
  thin.assign(m.triangles.size(), 0);
  std::size_t removed = 0;
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    if (thinPart[part.Find(comps.ofTriangle[f])]) {
      thin[f] = 1;
      ++removed;
    }
  return removed;
}

// `m` without the marked triangles and the vertices only they used.
Mesh WithoutTriangles(const Mesh& m, const std::vector<char>& drop) {
  Mesh out;
  std::vector<std::uint32_t> index(m.positions.size(), UINT32_MAX);
  const bool normals = !m.normals.empty(), ids = !m.faceIds.empty();
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (drop[f]) continue;
    Triangle t = m.triangles[f];
    for (std::uint32_t& v : t) {
      if (index[v] == UINT32_MAX) {
        index[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(m.positions[v]);
        if (normals) out.normals.push_back(m.normals[v]);
      }
      v = index[v];
    }
    out.triangles.push_back(t);
    if (ids) out.faceIds.push_back(m.faceIds[f]);
  }
  return out;
}

std::string Number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string Where(const Mesh& m, const ValidationReport& r) {
  for (const Defect& d : r.defects) return d.Describe(m);
  return "no defect listed";
}

// The first two distinct vertices at one position, or {UINT32_MAX, UINT32_MAX}.
std::pair<std::uint32_t, std::uint32_t> CoincidentVertices(const Mesh& m) {
  std::vector<std::uint32_t> order(m.positions.size());
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) {
    const Vec3& p = m.positions[i];
    return std::tuple(p.x() + 0.0, p.y() + 0.0, p.z() + 0.0);  // +0.0: -0 and +0 are one position
  };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1])) return {order[k - 1], order[k]};
  return {UINT32_MAX, UINT32_MAX};
}

using Around = std::vector<std::vector<std::uint32_t>>;  // vertex -> its triangles, sorted

Around TrianglesAround(const Mesh& m) {
  Around around(m.positions.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (std::uint32_t v : m.triangles[t]) around[v].push_back(t);
  return around;
}

// The grid values next to p (one step down, none or up on each axis, not p itself), nearest
// to `target` first.
std::vector<Vec3> GridNeighbours(const Vec3& p, const Vec3& target, const SnapGrid& grid) {
  auto step = [&](double x, int axis, int dir) {
    if (dir == 0) return x;
    if (grid.kind == SnapGrid::Kind::kFloat32) {
      const float f = static_cast<float>(x);
      return static_cast<double>(std::nextafter(f, dir > 0 ? std::numeric_limits<float>::infinity()
                                                           : -std::numeric_limits<float>::infinity()));
    }
    // The next index whose value differs (several indices share a float where floats are
    // coarser than the step).
    return grid.Snap(x + dir * std::ceil(grid.Spacing(std::abs(x)) / grid.step) * static_cast<double>(grid.step), axis);
  };
  std::vector<Vec3> out;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const Vec3 q(step(p.x(), 0, dx), step(p.y(), 1, dy), step(p.z(), 2, dz));
        if (q != p) out.push_back(q);
      }
  std::sort(out.begin(), out.end(), [&](const Vec3& a, const Vec3& b) { return (a - target).squaredNorm() < (b - target).squaredNorm(); });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Moves vertex v to the first neighbouring grid value (nearest its input position) where none
// of its triangles is bad and `acceptable` holds; false if there is none (v stays).
template <class Acceptable>
bool NudgeVertex(Mesh& m, std::uint32_t v, const std::vector<std::uint32_t>& triangles, const Vec3& input,
                 const SnapGrid& grid, SnapReport& report, Acceptable acceptable) {
  const Vec3 p = m.positions[v];
  for (const Vec3& q : GridNeighbours(p, input, grid)) {
    if (!acceptable(q)) continue;
    m.positions[v] = q;
    if (internal::BadTriangles(m, triangles).empty()) {
      report.maxVertexMove = std::max(report.maxVertexMove, (q - input).norm());
      ++report.nudges;
      return true;
    }
  }
  m.positions[v] = p;
  return false;
}

// Step 4, last resort: moves corners of the bad triangles to a neighbouring grid value where
// that leaves none of their triangles bad (a vertex snapped across a face or an edge that is
// neither short nor a cap's). Returns the triangles still bad.
std::vector<std::uint32_t> Nudge(Mesh& m, const std::vector<Vec3>& input, const SnapGrid& grid,
                                 const std::vector<std::uint32_t>& bad, SnapReport& report) {
  const Around around = TrianglesAround(m);
  std::vector<std::uint32_t> corners;
  for (std::uint32_t t : bad)
    for (std::uint32_t v : m.triangles[t]) corners.push_back(v);
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  std::vector<std::uint32_t> affected = bad;
  for (std::uint32_t v : corners) {
    affected.insert(affected.end(), around[v].begin(), around[v].end());
    if (internal::BadTriangles(m, around[v]).empty()) continue;  // a neighbour's nudge repaired it
    NudgeVertex(m, v, around[v], input[v], grid, report, [](const Vec3&) { return true; });
  }
  std::sort(affected.begin(), affected.end());
  affected.erase(std::unique(affected.begin(), affected.end()), affected.end());
  return internal::BadTriangles(m, affected);
}

// For a format that welds equal positions: moves all but one of the vertices at each shared
// position to a free neighbouring grid value where none of its triangles becomes bad (where
// snapping brought two sheets' vertices together, or a solid touches itself in a vertex).
void SeparateCoincident(Mesh& m, const std::vector<Vec3>& input, const SnapGrid& grid, SnapReport& report) {
  auto key = [](const Vec3& p) { return std::tuple(p.x() + 0.0, p.y() + 0.0, p.z() + 0.0); };
  std::vector<std::uint32_t> order(m.positions.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(m.positions[a]) < key(m.positions[b]); });
  std::vector<std::uint32_t> copies;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(m.positions[order[k]]) == key(m.positions[order[k - 1]])) copies.push_back(order[k]);
  if (copies.empty()) return;
  std::set<std::tuple<double, double, double>> used;
  for (const Vec3& p : m.positions) used.insert(key(p));
  const Around around = TrianglesAround(m);
  for (std::uint32_t v : copies) {
    if (NudgeVertex(m, v, around[v], input[v], grid, report, [&](const Vec3& q) { return !used.count(key(q)); })) {
      used.insert(key(m.positions[v]));
      ++report.separated;
    }
  }
}

}  // namespace

SnapGrid SnapGrid::Quantized(const std::array<float, 3>& origin, float range, int bits) {
  if (bits < 1 || bits > 30) throw InvalidInput("SnapGrid::Quantized: bits is " + std::to_string(bits) + ", expected 1 to 30");
  if (!(range > 0.0f) || !std::isfinite(range)) throw InvalidInput("SnapGrid::Quantized: the range must be positive and finite");
  SnapGrid g;
  g.kind = Kind::kQuantized;
  g.origin = origin;
  g.maxIndex = (1u << bits) - 1u;
  g.step = range / static_cast<float>(g.maxIndex);
  return g;
}

double SnapGrid::Snap(double x, int axis) const {
  if (kind == Kind::kFloat32) return static_cast<double>(static_cast<float>(x));
  const double q0 = std::round((x - origin[axis]) / step);
  const double lo = std::clamp(q0 - 1.0, 0.0, static_cast<double>(maxIndex));
  const double hi = std::clamp(q0 + 1.0, 0.0, static_cast<double>(maxIndex));
  double best = FloatValue(static_cast<float>(lo), step, origin[axis]);
  for (double q = lo + 1.0; q <= hi; q += 1.0) {
    const double v = FloatValue(static_cast<float>(q), step, origin[axis]);
    if (std::abs(v - x) < std::abs(best - x)) best = v;
  }
  return best;
}

double SnapGrid::Spacing(double maxAbs) const {
  const float f = std::max(static_cast<float>(std::abs(maxAbs)), std::numeric_limits<float>::min());
  const double ulp = static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity())) - static_cast<double>(f);
  // A quantized value is a float too: where floats are coarser than the step, they decide.
  return kind == Kind::kQuantized ? std::max(static_cast<double>(step), ulp) : ulp;
}

SnapResult SnapToGrid(const Mesh& solid, const SnapGrid& grid, const SnapOptions& options) {
  solid.CheckIndices("SnapToGrid");
  SnapResult result;
  SnapReport& report = result.report;
  if (!Validate(solid, {.selfIntersections = false, .maxDefectsPerKind = 0}).ValidSolid()) {
    result.mesh = solid;
    return result;
  }
  double maxAbs = 0.0;
  for (const Vec3& p : solid.positions) maxAbs = std::max(maxAbs, p.cwiseAbs().maxCoeff());
  report.spacing = grid.Spacing(maxAbs);

  // 1. Thin parts.
  std::vector<char> thin;
  report.removedTriangles = MarkThinParts(solid, grid, thin, report.removedParts);
  Mesh m = report.removedTriangles ? WithoutTriangles(solid, thin) : solid;

  // 2. Snap.
  const std::vector<Vec3> before = m.positions;
  std::vector<char> moved(m.positions.size(), 0);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    Vec3& p = m.positions[v];
    const Vec3 q(grid.Snap(p.x(), 0), grid.Snap(p.y(), 1), grid.Snap(p.z(), 2));
    if (q != p) {
      moved[v] = 1;
      report.maxVertexMove = std::max(report.maxVertexMove, (q - p).norm());
      p = q;
    }
  }

  // 3. What snapping broke; whether the input was valid there.
  std::vector<std::uint32_t> bad = internal::BadTriangles(m, internal::TrianglesWithMovedCorner(m, moved));
  if (!bad.empty()) {
    Mesh input = m;
    input.positions = before;
    if (internal::FindSelfIntersections(input, bad, 1).count > 0) {
      result.mesh = solid;
      report = SnapReport{};
      return result;
    }
  }
  report.inputWasSolid = true;

  // 4. Repair: collapses and flips, then nudges; epsilon doubled while defects remain.
  std::vector<Vec3> input = before;  // per vertex of m, its position before snapping
  double epsilon = kRepairSpacings * report.spacing;
  while (!bad.empty()) {
    const internal::RoundingRepairReport repair = internal::RepairRounding(m, std::move(bad), epsilon);
    report.rounds += repair.rounds;
    report.collapses += repair.collapses;
    report.flips += repair.flips;
    report.repairEpsilon = epsilon;
    report.repairBound += repair.rounds * epsilon;
    if (!repair.newIndex.empty()) {
      std::vector<Vec3> kept(m.positions.size());
      for (std::size_t v = 0; v < repair.newIndex.size(); ++v)
        if (repair.newIndex[v] != UINT32_MAX) kept[repair.newIndex[v]] = input[v];
      input = std::move(kept);
    }
    bad = repair.bad;
    if (bad.empty()) break;
    bad = Nudge(m, input, grid, bad, report);
    if (bad.empty()) break;
    if (epsilon >= kMaxRepairSpacings * report.spacing) {
      const ValidationReport r = Validate(m, {.selfIntersections = true, .maxDefectsPerKind = 1});
      throw GeometryError("snapping the solid to the output grid (spacing " + Number(report.spacing) +
                          ") breaks it, and neither collapsing edges nor flipping caps within " + Number(epsilon) +
                          " nor moving vertices to a neighbouring grid value repaired it (" +
                          std::to_string(report.rounds) + " rounds): " + Where(m, r));
    }
    epsilon *= 2.0;
  }
  // 5. Coincident copies, where the file welds.
  if (options.weldsEqualPositions) SeparateCoincident(m, input, grid, report);

  // 6. Check (snapping alone changes no index: the input's topology and step 3's degeneracy
  // test stand unless the repair or the removal of thin parts changed the mesh).
  const bool changed = report.rounds > 0 || report.nudges > 0 || report.removedParts > 0;
  if (changed && !m.Empty()) {
    const ValidationReport r = Validate(m, {.selfIntersections = false, .maxDefectsPerKind = 1});
    if (!r.ValidSolid()) throw GeometryError("snapping the solid to the output grid left it invalid: " + Where(m, r));
  }
  if (options.weldsEqualPositions) {
    const auto [a, b] = CoincidentVertices(m);
    if (a != UINT32_MAX) {
      const Vec3& p = m.positions[a];
      throw GeometryError("the solid touches itself at (" + Number(p.x()) + ", " + Number(p.y()) + ", " + Number(p.z()) +
                          ") (vertices " + std::to_string(a) + " and " + std::to_string(b) +
                          " at one position, and no neighbouring grid value separates them validly): a format that "
                          "welds equal positions (STL) would read a non-manifold vertex there; write a format with "
                          "shared vertices (3MF, PLY, OBJ, glTF)");
    }
  }
  result.mesh = std::move(m);
  return result;
}

}  // namespace gestalt
