#include "kernel/ops/minkowski.h"

#include <cmath>
#include <algorithm>
#include <map>

#include "kernel/core/error.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {
namespace {

// One piece of an operand: convex (its vertices) or not.
struct Piece {
  bool convex = true;
  std::vector<Vec3> points;  // convex: the hull's vertices
  Solid solid;               // non-convex: the solid,
  std::vector<std::vector<Vec3>> faces;  // its boundary as planar convex polygons,
  std::vector<Vec3> shellPoints;         // one vertex of each connected shell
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

// The boundary as convex planar polygons: triangles grown greedily across shared edges into
// coplanar neighbours (within 1e-12 of the size) while the polygon stays convex
// (Hertel-Mehlhorn without the optimality), so a large flat face gives a few hulls, not one
// per sliver triangle.
std::vector<std::vector<Vec3>> ConvexFaces(const Mesh& m) {
  const std::size_t n = m.triangles.size();
  double size = 0.0;
  for (const Vec3& p : m.positions) size = std::max(size, p.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(size, 1.0);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> byEdge;  // directed edge -> triangle
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) byEdge[{m.triangles[i][k], m.triangles[i][(k + 1) % 3]}] = i;
  std::vector<bool> used(n, false);
  std::vector<std::vector<Vec3>> out;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (used[seed]) continue;
    used[seed] = true;
    const Triangle& t = m.triangles[seed];
    const Vec3 normal = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).normalized();
    const double offset = normal.dot(m.positions[t[0]]);
    std::vector<std::uint32_t> loop{t[0], t[1], t[2]};  // counter-clockwise about `normal`
    auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      return (m.positions[b] - m.positions[a]).cross(m.positions[c] - m.positions[b]).dot(normal);
    };
    for (bool grown = true; grown;) {
      grown = false;
      for (std::size_t k = 0; k < loop.size() && !grown; ++k) {
        const std::uint32_t a = loop[k], b = loop[(k + 1) % loop.size()];
        auto it = byEdge.find({b, a});
        if (it == byEdge.end() || used[it->second]) continue;
        const Triangle& u = m.triangles[it->second];
        std::uint32_t c = u[0] == a || u[0] == b ? (u[1] == a || u[1] == b ? u[2] : u[1]) : u[0];
        if (std::fabs(normal.dot(m.positions[c]) - offset) > eps) continue;
        const std::uint32_t before = loop[(k + loop.size() - 1) % loop.size()], after = loop[(k + 2) % loop.size()];
        if (turn(before, a, c) < -eps * size || turn(a, c, b) < -eps * size || turn(c, b, after) < -eps * size) continue;
        loop.insert(loop.begin() + std::ptrdiff_t(k + 1), c);
        used[it->second] = true;
        grown = true;
      }
    }
    std::vector<Vec3> face;
    for (std::uint32_t v : loop) face.push_back(m.positions[v]);
    out.push_back(std::move(face));
  }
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
    p.faces = ConvexFaces(m);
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
    for (const auto& f : p.faces) add(HullOfSums(f.data(), f.size(), q.points.data(), q.points.size()));
    add(Moved(p.solid, q.points[0]));
  } else if (p.convex && !q.convex) {
    SumOfPieces(q, p, out);
  } else {
    for (const auto& f : p.faces)
      for (const auto& g : q.faces) add(HullOfSums(f.data(), f.size(), g.data(), g.size()));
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
