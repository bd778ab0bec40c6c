// Repairing what rounding a valid solid broke (kernel/mesh/internal/rounding_repair.h).
//
// Rounding moves each vertex by at most half an ulp per coordinate; that breaks only features
// at the scale of an ulp, which corefinement makes where input features nearly coincide:
//  - needles: edges ~1e-17 long (sphere - 3 cylinders: the cylinders' vertical edges pass
//    within 1e-17 of the sphere's ring vertices), whose triangles fold over their neighbours;
//  - caps: a corner within ~1e-15 of the long edge opposite it, with no short edge. Seen in
//    the rotated Menger sponge cut in half (OpenSCAD's example024): its bars' sizes are 6-digit
//    decimals (33.3333, 11.1111, 3.7037), so features that coincide in decimal lie an ulp
//    apart in binary (a corner of the cut at x = -1.5e-15 instead of 0), and edges 20 units
//    long carry corners an ulp off their line. Rounded, such a corner lands on or across the
//    edge: the triangle is degenerate or folded over its neighbour.
// The repair works on the rounded mesh, every test exact on the doubles (Epick predicates):
//  1. bad triangles: those that intersect another or have collinear corners. Only triangles
//     with a moved corner (and, later, the ones a repair changed) are tested, against all:
//     two triangles that are unchanged from the valid exact solid cannot intersect;
//  2. around them, collapse edges no longer than epsilon, shortest first, under the link
//     condition (the ends share exactly the two opposite vertices), keeping one end where it
//     is: the surface moves by at most the edge's length;
//  3. where no edge is that short, flip caps: for a bad triangle (a, b, c) with longest edge
//     ab and c within epsilon of it, and (b, a, o) across ab, replace both by (a, o, c) and
//     (o, b, c) (the quadrilateral's other diagonal; skipped where c-o is an edge already).
//     Both old and new triangles lie in the tetrahedron a b c o, whose points are within the
//     height h of c over ab of the triangle a b o (c projects inside ab, the longest edge, and
//     moving c there flattens the tetrahedron onto a b o, moving no point by more than h); and
//     a b o, the old cap's base and the new triangles' parts are within h of each other. So
//     the flip moves the surface by at most h <= epsilon (Hausdorff). This is the cap case of
//     Botsch and Kobbelt, "A robust procedure to eliminate degenerate faces" (2001);
//  4. test again (1.) and repeat, at most kMaxRounds rounds.
// Within one round the operations touch disjoint triangles (each locks its neighbourhood), so
// a round moves the surface by at most epsilon and the whole repair by rounds * epsilon.
#include "kernel/mesh/internal/rounding_repair.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <utility>

#include "kernel/core/exact_predicates.h"
#include "kernel/mesh/validate.h"

namespace gestalt::internal {
namespace {

constexpr int kMaxRounds = 64;
constexpr std::uint32_t kNone = UINT32_MAX;

using Around = std::vector<std::vector<std::uint32_t>>;  // vertex -> triangles

Around TrianglesAround(const Mesh& m) {
  Around around(m.positions.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (std::uint32_t v : m.triangles[t]) around[v].push_back(t);
  return around;
}

}  // namespace

std::vector<std::uint32_t> BadTriangles(const Mesh& m, const std::vector<std::uint32_t>& candidates) {
  std::vector<std::uint32_t> bad;
  for (const auto& [a, b] : FindSelfIntersections(m, candidates, SIZE_MAX).pairs) {
    bad.push_back(a);
    bad.push_back(b);
  }
  for (std::uint32_t t : candidates) {
    const Triangle& tri = m.triangles[t];
    if (Collinear(m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]])) bad.push_back(t);
  }
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

std::vector<std::uint32_t> TrianglesWithMovedCorner(const Mesh& m, const std::vector<char>& moved) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tri = m.triangles[t];
    if (moved[tri[0]] || moved[tri[1]] || moved[tri[2]]) out.push_back(t);
  }
  return out;
}

namespace {

// Drops the triangles marked `removed`, keeping face ids and the `changed` marks aligned.
void DropTriangles(Mesh& m, const std::vector<char>& removed, std::vector<char>& changed) {
  std::size_t k = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (removed[t]) continue;
    m.triangles[k] = m.triangles[t];
    changed[k] = changed[t];
    if (!m.faceIds.empty()) m.faceIds[k] = m.faceIds[t];
    ++k;
  }
  m.triangles.resize(k);
  changed.resize(k);
  if (!m.faceIds.empty()) m.faceIds.resize(k);
}

// Drops the vertices no triangle uses (left by collapses), keeping the order of the rest;
// returns each old vertex's new index (kNone: dropped).
std::vector<std::uint32_t> DropUnusedVertices(Mesh& m) {
  std::vector<std::uint32_t> index(m.positions.size(), kNone);
  for (const Triangle& t : m.triangles)
    for (std::uint32_t v : t) index[v] = 0;
  const bool normals = !m.normals.empty();
  std::uint32_t n = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    if (index[v] == 0) {
      index[v] = n;
      if (normals) m.normals[n] = m.normals[v];
      m.positions[n++] = m.positions[v];
    }
  m.positions.resize(n);
  if (normals) m.normals.resize(n);
  for (Triangle& t : m.triangles)
    for (std::uint32_t& v : t) v = index[v];
  return index;
}

// One round of short-edge collapses around the bad triangles (step 2); the number done.
std::size_t CollapseShortEdges(Mesh& m, const std::vector<std::uint32_t>& bad, double maxLength,
                               std::vector<char>& changed) {
  const Around around = TrianglesAround(m);
  struct Edge {
    double length;
    std::uint32_t a, b;
  };
  std::vector<Edge> edges;
  for (std::uint32_t t : bad)
    for (std::uint32_t v : m.triangles[t])
      for (std::uint32_t u : around[v])
        for (int i = 0; i < 3; ++i) {
          const std::uint32_t a = m.triangles[u][i], b = m.triangles[u][(i + 1) % 3];
          if (a > b) continue;  // each edge once per triangle pair
          const double len = (m.positions[a] - m.positions[b]).norm();
          if (len <= maxLength) edges.push_back({len, a, b});
        }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.length != y.length ? x.length < y.length : std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });

  std::vector<char> locked(m.positions.size(), 0), removed(m.triangles.size(), 0);
  std::vector<std::uint32_t> na, nb, common;
  auto neighbours = [&](std::uint32_t v, std::vector<std::uint32_t>& out) {
    out.clear();
    for (std::uint32_t t : around[v])
      for (std::uint32_t w : m.triangles[t])
        if (w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  std::size_t done = 0;
  for (const Edge& e : edges) {
    if (locked[e.a] || locked[e.b]) continue;
    // The triangles on the edge and their apexes.
    std::vector<std::uint32_t> onEdge, apexes;
    for (std::uint32_t t : around[e.a]) {
      const Triangle& tri = m.triangles[t];
      if (std::find(tri.begin(), tri.end(), e.b) == tri.end()) continue;
      onEdge.push_back(t);
      for (std::uint32_t w : tri)
        if (w != e.a && w != e.b) apexes.push_back(w);
    }
    if (onEdge.size() != 2 || apexes[0] == apexes[1]) continue;
    // Link condition: the ends' common neighbours are exactly the two apexes.
    neighbours(e.a, na);
    neighbours(e.b, nb);
    common.clear();
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    std::sort(apexes.begin(), apexes.end());
    if (common != apexes || na.size() + nb.size() <= 6) continue;  // (<= 6: a tetrahedron)
    // Collapse b onto a.
    for (std::uint32_t t : onEdge) removed[t] = 1;
    for (std::uint32_t t : around[e.b])
      if (!removed[t]) {
        for (std::uint32_t& w : m.triangles[t])
          if (w == e.b) w = e.a;
        changed[t] = 1;
      }
    for (std::uint32_t v : na) locked[v] = 1;
    for (std::uint32_t v : nb) locked[v] = 1;
    locked[e.a] = locked[e.b] = 1;
    ++done;
  }
  if (done) DropTriangles(m, removed, changed);
  return done;
}

// One round of cap flips on the bad triangles (step 3); the number done.
std::size_t FlipCaps(Mesh& m, const std::vector<std::uint32_t>& bad, double maxHeight, std::vector<char>& changed) {
  Around around = TrianglesAround(m);
  const std::vector<Vec3>& p = m.positions;
  auto erase = [&](std::uint32_t v, std::uint32_t t) {
    std::vector<std::uint32_t>& a = around[v];
    a.erase(std::remove(a.begin(), a.end(), t), a.end());
  };
  std::vector<char> locked(m.triangles.size(), 0);
  std::size_t done = 0;
  for (std::uint32_t t : bad) {
    if (locked[t]) continue;
    const Triangle tri = m.triangles[t];
    int k = 0;  // the longest edge runs from corner k to corner k + 1
    for (int i = 1; i < 3; ++i)
      if ((p[tri[(i + 1) % 3]] - p[tri[i]]).squaredNorm() > (p[tri[(k + 1) % 3]] - p[tri[k]]).squaredNorm()) k = i;
    const std::uint32_t a = tri[k], b = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
    const Vec3 ab = p[b] - p[a];
    const double base = ab.norm();
    if (!(base > 0.0) || ab.cross(p[c] - p[a]).norm() / base > maxHeight) continue;  // not a cap
    // The triangle across ab (b, a, o), the only other one on that edge.
    std::uint32_t u = kNone, o = kNone;
    int onEdge = 0;
    for (std::uint32_t s : around[a]) {
      if (s == t) continue;
      const Triangle& q = m.triangles[s];
      for (int i = 0; i < 3; ++i)
        if (q[i] == b && q[(i + 1) % 3] == a) {
          u = s;
          o = q[(i + 2) % 3];
        }
      if (std::find(q.begin(), q.end(), b) != q.end()) ++onEdge;
    }
    if (u == kNone || onEdge != 1 || locked[u] || o == c) continue;
    const bool edgeExists = std::any_of(around[c].begin(), around[c].end(), [&](std::uint32_t s) {
      const Triangle& q = m.triangles[s];
      return std::find(q.begin(), q.end(), o) != q.end();
    });
    if (edgeExists) continue;
    m.triangles[t] = {a, o, c};
    m.triangles[u] = {o, b, c};
    if (!m.faceIds.empty()) m.faceIds[t] = m.faceIds[u];  // both are nearly all of u's area
    erase(a, u);
    erase(b, t);
    around[c].push_back(u);
    around[o].push_back(t);
    locked[t] = locked[u] = 1;
    changed[t] = changed[u] = 1;
    ++done;
  }
  return done;
}

}  // namespace

RoundingRepairReport RepairRounding(Mesh& m, std::vector<std::uint32_t> bad, double epsilon, int maxStalledRounds) {
  RoundingRepairReport report;
  report.epsilon = epsilon;
  report.bad = std::move(bad);
  std::vector<std::uint32_t> candidates;
  std::vector<char> changed;
  bool collapsed = false;
  std::size_t fewest = report.bad.size();
  int stalled = 0;
  while (!report.bad.empty() && report.rounds < kMaxRounds && stalled < maxStalledRounds) {
    // Marks what this round changes, and the bad triangles: the next test covers both.
    changed.assign(m.triangles.size(), 0);
    for (std::uint32_t t : report.bad) changed[t] = 1;
    if (const std::size_t n = CollapseShortEdges(m, report.bad, epsilon, changed)) {
      report.collapses += n;
      collapsed = true;
    } else if (const std::size_t f = FlipCaps(m, report.bad, epsilon, changed)) {
      report.flips += f;
    } else {
      break;
    }
    ++report.rounds;
    candidates.clear();
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
      if (changed[t]) candidates.push_back(t);
    report.bad = BadTriangles(m, candidates);
    if (report.bad.size() < fewest) {
      fewest = report.bad.size();
      stalled = 0;
    } else {
      ++stalled;
    }
  }
  if (collapsed) report.newIndex = DropUnusedVertices(m);
  return report;
}

}  // namespace gestalt::internal
