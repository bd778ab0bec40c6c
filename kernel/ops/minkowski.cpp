#include "kernel/ops/minkowski.h"

#include <cmath>
#include <map>

#include "kernel/core/error.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {
namespace {

// One piece of an operand: convex (its vertices) or not (the solid, its triangles, and one
// vertex of each connected shell).
struct Piece {
  bool convex = true;
  std::vector<Vec3> points;  // convex: the hull's vertices
  Solid solid;               // non-convex
  std::vector<std::array<Vec3, 3>> triangles;
  std::vector<Vec3> shellPoints;
};

std::vector<Vec3> ShellPoints(const Mesh& m) {
  // One vertex per connected component of the triangles (union-find over vertices).
  std::vector<std::uint32_t> parent(m.positions.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&parent](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Triangle& t : m.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::map<std::uint32_t, Vec3> roots;
  for (const Triangle& t : m.triangles) roots.emplace(find(t[0]), m.positions[t[0]]);
  std::vector<Vec3> out;
  for (const auto& [root, p] : roots) out.push_back(p);
  return out;
}

void Decompose(const CsgTree& tree, const MinkowskiOptions& o, std::vector<Piece>& out) {
  if (tree.Op() == CsgOp::kUnion) {
    for (const CsgTree& t : tree.Operands()) Decompose(t, o, out);
    return;
  }
  const Solid s = tree.Evaluate(o.evaluate);
  if (s.Empty()) return;
  const Solid hull = ConvexHull(s);
  Piece p;
  if (std::fabs(hull.Volume() - s.Volume()) <= o.convexity * std::fabs(hull.Volume())) {
    p.points = hull.ToMesh().positions;
  } else {
    p.convex = false;
    p.solid = s;
    const Mesh& m = s.ToMesh();
    for (const Triangle& t : m.triangles) p.triangles.push_back({m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]});
    p.shellPoints = ShellPoints(m);
  }
  out.push_back(std::move(p));
}

Solid HullOfSums(const Vec3* a, std::size_t na, const Vec3* b, std::size_t nb) {
  std::vector<Vec3> sums;
  sums.reserve(na * nb);
  for (std::size_t i = 0; i < na; ++i)
    for (std::size_t j = 0; j < nb; ++j) sums.push_back(a[i] + b[j]);
  return ConvexHull(sums);
}

Solid Moved(const Solid& s, const Vec3& v) { return s.Transformed(Transform::Translate(v)); }

// The sum of two pieces as a list of solids whose union it is.
void SumOfPieces(const Piece& p, const Piece& q, std::vector<Solid>& out) {
  auto add = [&out](Solid s) {
    if (!s.Empty()) out.push_back(std::move(s));
  };
  if (p.convex && q.convex) {
    add(HullOfSums(p.points.data(), p.points.size(), q.points.data(), q.points.size()));
  } else if (!p.convex && q.convex) {
    for (const auto& t : p.triangles) add(HullOfSums(t.data(), 3, q.points.data(), q.points.size()));
    add(Moved(p.solid, q.points[0]));
  } else if (p.convex && !q.convex) {
    SumOfPieces(q, p, out);
  } else {
    for (const auto& t : p.triangles)
      for (const auto& s : q.triangles) add(HullOfSums(t.data(), 3, s.data(), 3));
    for (const Vec3& v : q.shellPoints) add(Moved(p.solid, v));
    for (const Vec3& u : p.shellPoints) add(Moved(q.solid, u));
  }
}

}  // namespace

Solid Minkowski(const std::vector<CsgTree>& operands, const MinkowskiOptions& options) {
  std::vector<std::vector<Piece>> pieces;
  const CsgTree* only = nullptr;
  for (const CsgTree& t : operands) {
    std::vector<Piece> p;
    Decompose(t, options, p);
    if (p.empty()) continue;
    pieces.push_back(std::move(p));
    only = &t;
  }
  if (pieces.empty()) return {};
  if (pieces.size() == 1) return only->Evaluate(options.evaluate);
  std::vector<Piece> acc = std::move(pieces[0]);
  Solid result;
  for (std::size_t k = 1; k < pieces.size(); ++k) {
    std::vector<Solid> parts;
    for (const Piece& p : acc)
      for (const Piece& q : pieces[k]) SumOfPieces(p, q, parts);
    result = UnionAll(std::move(parts), options.evaluate);
    if (k + 1 < pieces.size()) {
      acc.clear();
      Decompose(CsgTree::Leaf(result), options, acc);
    }
  }
  return result;
}

}  // namespace gestalt
