// Booleans with an operand that touches itself exactly where the other operand's surface passes.
//
// A Solid touching itself along an edge or in a vertex stores the contact as coincident but
// distinct vertices (sheets.cpp). CGAL's corefinement cannot take such an operand where the
// other surface passes through the contact: it makes two intersection points at one position
// and its triangulation of the other surface's faces fails. Where the contact is between
// separate shells (two cubes sharing an edge are two shells), the operand is the union of
// interior-disjoint shells S1 ... Sn, each free of contact, and
//   A u B  = (...((B u S1) u S2) ...) u Sn          (for the touching operand A)
//   A - B  = (S1 - B) + ... + (Sn - B)              (interior-disjoint parts)
//   B - A  = (...((B - S1) - S2) ...) - Sn
//   A n B  = (S1 n B) + ... + (Sn n B)
// The parts of a difference or intersection are corefined without merging, so their copies of
// the contact are split at the same points (both copies meet the other surface identically),
// and joined by BuildSheets, which welds the contact and pairs its faces again. Shells with a
// cavity (a negative shell) are not separated; those, a single shell touching itself, and
// conflicts that recur deeper than kMaxDepth are refused with RefusePinch.
#include <cstdio>
#include <string>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/touching.h"

namespace gestalt::internal {
namespace {

constexpr int kMaxDepth = 4;
thread_local int depth = 0;

const char* Name(BooleanOp op) {
  switch (op) {
    case BooleanOp::kUnion: return "Union";
    case BooleanOp::kIntersection: return "Intersection";
    case BooleanOp::kDifference: return "Difference";
  }
  return "";
}

// The connected shells of `s` as solids, or none when a shell is a cavity.
std::vector<Solid> Shells(const ExactSurface& s) {
  ExactArrays all = ToArrays(s);
  std::vector<std::uint32_t> parent(all.points.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Triangle& t : all.triangles)
    for (int k = 1; k < 3; ++k) {
      const std::uint32_t a = find(t[0]), b = find(t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::uint32_t> shellOf(all.points.size(), UINT32_MAX);
  std::vector<ExactArrays> parts;
  std::vector<std::vector<std::uint32_t>> index;
  for (std::size_t f = 0; f < all.triangles.size(); ++f) {
    const std::uint32_t root = find(all.triangles[f][0]);
    if (shellOf[root] == UINT32_MAX) {
      shellOf[root] = static_cast<std::uint32_t>(parts.size());
      parts.emplace_back();
      index.emplace_back(all.points.size(), UINT32_MAX);
    }
    ExactArrays& p = parts[shellOf[root]];
    std::vector<std::uint32_t>& idx = index[shellOf[root]];
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& i = idx[all.triangles[f][k]];
      if (i == UINT32_MAX) {
        i = static_cast<std::uint32_t>(p.points.size());
        p.points.push_back(all.points[all.triangles[f][k]]);
      }
      t[k] = i;
    }
    p.triangles.push_back(t);
    p.faceIds.push_back(all.faceIds[f]);
    p.planes.push_back(all.planes[f]);
  }
  std::vector<Solid> shells;
  for (const ExactArrays& p : parts) {
    double volume = 0;  // its sign tells a cavity; doubles suffice for the sign of a valid shell
    for (const Triangle& t : p.triangles) {
      const auto v = [&](int k) {
        const ExactPoint& q = p.points[t[k]];
        return Vec3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
      };
      volume += v(0).dot(v(1).cross(v(2)));
    }
    if (volume <= 0) return {};
    shells.push_back(Solid::FromExact(MakeExactSolid(FromArrays(p))));
  }
  return shells;
}

// The union of interior-disjoint parts given unmerged: welded and paired again, then merged.
Solid Join(const std::vector<ExactSurface>& parts) {
  ExactArrays all;
  for (const ExactSurface& p : parts) all.Append(ToArrays(p));
  if (all.triangles.empty()) return {};
  ExactSurface s = BuildSheets(all);
  Flatten(s);
  MergeCoplanarFaces(s);
  return Solid::FromExact(MakeExactSolid(std::move(s)));
}

struct DepthGuard {
  DepthGuard() { ++depth; }
  ~DepthGuard() { --depth; }
};

}  // namespace

std::optional<PinchConflict> FindPinchConflict(const ExactSurface& a, const ExactSurface& b) {
  for (int k = 0; k < 2; ++k) {
    const ExactSurface& s = k == 0 ? a : b;
    if (const std::optional<ExactPoint> p = TouchedPinch(s, CoincidentVertices(s), k == 0 ? b : a))
      return PinchConflict{.operand = k, .where = *p};
  }
  return std::nullopt;
}

void RefusePinch(BooleanOp op, const PinchConflict& c) {
  char where[96];
  std::snprintf(where, sizeof where, "(%.9g, %.9g, %.9g)", CGAL::to_double(c.where.x()), CGAL::to_double(c.where.y()),
                CGAL::to_double(c.where.z()));
  throw GeometryError(std::string(Name(op)) + ": the " + (c.operand == 0 ? "first" : "second") + " operand touches itself at " +
                      where + " (sheets meeting along an edge or in a vertex) and the other operand's surface passes " +
                      "there; this configuration is not supported: move an operand apart or let them overlap");
}

Solid BooleanByComponents(BooleanOp op, const Solid& a, const Solid& b, const PinchConflict& c) {
  if (depth >= kMaxDepth) RefusePinch(op, c);
  const Solid& touching = c.operand == 0 ? a : b;
  const Solid& other = c.operand == 0 ? b : a;
  const std::vector<Solid> shells = Shells(touching.Exact()->surface);
  if (shells.size() < 2) RefusePinch(op, c);
  DepthGuard guard;
  if (op == BooleanOp::kUnion || (op == BooleanOp::kDifference && c.operand == 1)) {
    Solid acc = other;
    for (const Solid& s : shells) acc = op == BooleanOp::kUnion ? Union(acc, s) : Difference(acc, s);
    return acc;
  }
  std::vector<ExactSurface> parts;
  for (const Solid& s : shells) {
    if (other.Empty() || !s.Bounds().Overlaps(other.Bounds())) {
      if (op == BooleanOp::kDifference) parts.push_back(s.Exact()->surface);
      continue;
    }
    parts.push_back(c.operand == 0 ? CorefineUnmerged(op, s, other) : CorefineUnmerged(op, other, s));
  }
  return Join(parts);
}

}  // namespace gestalt::internal
