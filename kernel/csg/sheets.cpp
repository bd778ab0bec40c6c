// A 2-manifold surface from the face set of a regularized solid that may touch itself.
//
// Where a regularized solid touches itself along an edge (two cubes sharing only an edge), four
// (or 2k) of its faces meet at the edge; in a vertex, several fans of faces meet. Such a
// boundary is not a 2-manifold as a point set, but it is one as a mesh when the edge is
// duplicated (two coincident edges with separate vertices), as Manifold outputs it:
//  1. Weld: vertices at the same exact position are one (so both operands' copies of an
//     intersection point, and coincident copies of an earlier touching, meet again).
//  2. Pair the faces around each edge. Sorted by angle around the directed edge P->Q, a face
//     that runs Q->P has the solid right after it (in the positive sense around PQ) and a face
//     running P->Q right before it; each Q->P face is paired with the next face, which must run
//     P->Q. So every pair encloses a solid wedge and the sheets of one solid part stay
//     together. Angles are compared exactly: the half-space of the first face's plane, then
//     the orientation of two faces' third vertices about the edge.
//  3. Split vertices: the corners at a vertex joined through paired edges form cycles (fans);
//     each fan gets its own vertex.
//  4. Sheets touching along an edge PQ whose ends are joined again (one fan around P and one
//     around Q) would need the edge twice between the same two vertices. The edge is then split
//     at its exact midpoint M in every face at it and steps 1-3 run again: M gets one copy per
//     sheet (the pairing around PM and MQ is the one around PQ), and the copies of PM and MQ
//     share P and Q. Faces are added (two per face at PQ), no point is moved.
#include <CGAL/Kernel/global_functions.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/touching.h"

namespace gestalt::internal {
namespace {

std::string Where(const ExactPoint& p) {
  char s[96];
  std::snprintf(s, sizeof s, "(%.9g, %.9g, %.9g)", CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  return s;
}

std::uint32_t Find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// One face's use of an undirected edge {u < v}: corner k of face f starts it.
struct EdgeUse {
  std::uint32_t u, v, face, corner;
  bool forward;  // the face runs u -> v
};

// Exact angular order of the faces' third vertices around the directed axis p -> q, starting
// at the first one.
struct AroundEdge {
  const ExactPoint& p;
  const ExactPoint& q;
  const ExactPoint& r0;
  int Half(const ExactPoint& r) const {
    const CGAL::Orientation o = CGAL::orientation(p, q, r0, r);
    if (o == CGAL::POSITIVE) return 0;
    if (o == CGAL::NEGATIVE) return 1;
    return CGAL::coplanar_orientation(p, q, r0, r) == CGAL::POSITIVE ? 0 : 1;  // angle 0 or pi
  }
  // -1, 0, 1: r before, with, after s.
  int Compare(const ExactPoint& r, const ExactPoint& s) const {
    const int hr = Half(r), hs = Half(s);
    if (hr != hs) return hr < hs ? -1 : 1;
    const CGAL::Orientation o = CGAL::orientation(p, q, r, s);
    if (o == CGAL::POSITIVE) return -1;
    if (o == CGAL::NEGATIVE) return 1;
    return CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE ? 0 : (hr == 0 ? -1 : 1);
  }
};

}  // namespace

bool HasMultiFanVertex(const ExactSurface& s) {
  std::vector<std::uint32_t> incoming(s.num_vertices(), 0);
  for (ExactSurface::Halfedge_index h : s.halfedges()) ++incoming[s.target(h).idx()];
  for (ExactSurface::Vertex_index v : s.vertices()) {
    if (s.is_isolated(v)) continue;
    std::uint32_t fan = 0;
    for (ExactSurface::Halfedge_index h : CGAL::halfedges_around_target(s.halfedge(v), s)) {
      (void)h;
      ++fan;
    }
    if (fan != incoming[v.idx()]) return true;
  }
  return false;
}

std::vector<char> CoincidentVertices(const ExactSurface& s) {
  struct Key {
    double lo[3], hi[3];
    std::uint32_t v;
  };
  std::vector<Key> keys;
  keys.reserve(s.number_of_vertices());
  for (ExactSurface::Vertex_index v : s.vertices()) {
    const ExactPoint& p = s.point(v);
    Key k{};
    for (int i = 0; i < 3; ++i) std::tie(k.lo[i], k.hi[i]) = CGAL::to_interval(p[i]);
    k.v = v.idx();
    keys.push_back(k);
  }
  auto approx = [](const Key& a) { return std::tie(a.lo[0], a.lo[1], a.lo[2], a.hi[0], a.hi[1], a.hi[2]); };
  std::sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) { return approx(a) < approx(b); });
  std::vector<char> twin(s.num_vertices(), 0);
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i + 1;
    while (j < keys.size() && approx(keys[j]) == approx(keys[i])) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = a + 1; b < j; ++b)
        if (s.point(ExactSurface::Vertex_index(keys[a].v)) == s.point(ExactSurface::Vertex_index(keys[b].v)))
          twin[keys[a].v] = twin[keys[b].v] = 1;
    i = j;
  }
  return twin;
}

namespace {

// 1. Weld: per point, the index of the first point at its exact position.
std::vector<std::uint32_t> Weld(const std::vector<ExactPoint>& points) {
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return CGAL::compare_xyz(points[a], points[b]) == CGAL::SMALLER;
  });
  std::vector<std::uint32_t> weld(points.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    weld[order[i]] = (i > 0 && points[order[i]] == points[order[i - 1]]) ? weld[order[i - 1]] : order[i];
  return weld;
}

// Steps 1-3 (above). `joined` receives the contact edges whose ends are single fans (as welded
// point indices of `in`, smaller first): there the output uses a directed edge twice.
ExactArrays SplitSheets(const ExactArrays& in, std::vector<std::pair<std::uint32_t, std::uint32_t>>& joined) {
  const std::size_t nf = in.triangles.size();
  const std::vector<std::uint32_t> weld = Weld(in.points);
  auto corner = [&](std::size_t f, int k) { return weld[in.triangles[f][k]]; };

  // 2. Faces around each edge, paired across the solid wedges.
  std::vector<EdgeUse> uses;
  uses.reserve(3 * nf);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t a = corner(f, k), b = corner(f, (k + 1) % 3);
      if (a == b) throw GeometryError("CSG: internal error: a result triangle has two corners at " + Where(in.points[a]));
      uses.push_back({std::min(a, b), std::max(a, b), f, k, a < b});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return std::tie(x.u, x.v, x.face) < std::tie(y.u, y.v, y.face);
  });
  std::vector<std::uint32_t> parent(3 * nf);  // corners (3 f + k), joined across paired edges
  std::iota(parent.begin(), parent.end(), 0u);
  auto cornerAt = [&](std::uint32_t f, std::uint32_t v) {
    for (std::uint32_t k = 0; k < 3; ++k)
      if (corner(f, k) == v) return 3 * f + k;
    return 3 * f;  // unreachable: v is a corner of f
  };
  auto join = [&](std::uint32_t f, std::uint32_t g, std::uint32_t u, std::uint32_t v) {
    for (std::uint32_t w : {u, v}) {
      const std::uint32_t a = Find(parent, cornerAt(f, w)), b = Find(parent, cornerAt(g, w));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  };
  std::vector<EdgeUse> around;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].u == uses[i].u && uses[j].v == uses[i].v) ++j;
    around.assign(uses.begin() + i, uses.begin() + j);
    const ExactPoint& p = in.points[around[0].u];
    const ExactPoint& q = in.points[around[0].v];
    const std::size_t n = around.size();
    std::size_t forward = 0;
    for (const EdgeUse& e : around) forward += e.forward;
    if (n % 2 != 0 || 2 * forward != n)
      throw GeometryError("CSG: internal error: the result's faces do not bound a volume at the edge " + Where(p) + " - " +
                          Where(q) + " (" + std::to_string(n) + " faces, " + std::to_string(forward) + " one way)");
    if (n > 2) {
      auto apex = [&](const EdgeUse& e) -> const ExactPoint& { return in.points[corner(e.face, (e.corner + 2) % 3)]; };
      const AroundEdge cmp{p, q, apex(around[0])};
      std::sort(around.begin(), around.end(), [&](const EdgeUse& x, const EdgeUse& y) { return cmp.Compare(apex(x), apex(y)) < 0; });
      for (std::size_t k = 0; k + 1 < n; ++k)
        if (cmp.Compare(apex(around[k]), apex(around[k + 1])) == 0)
          throw GeometryError("CSG: internal error: two result faces coincide at the edge " + Where(p) + " - " + Where(q));
    }
    for (std::size_t k = 0; k < n; ++k) {
      const EdgeUse& g = around[k];
      if (g.forward) continue;
      const EdgeUse& f = around[(k + 1) % n];
      if (!f.forward)
        throw GeometryError("CSG: internal error: the result's faces around the edge " + Where(p) + " - " + Where(q) +
                            " are not consistently oriented");
      join(g.face, f.face, g.u, g.v);
    }
    i = j;
  }

  // 3. One vertex per fan.
  ExactArrays out;
  std::vector<std::uint32_t> vertexOf(3 * nf, UINT32_MAX);
  std::vector<std::uint32_t> welded;  // per output vertex: its welded point of `in`
  out.triangles.resize(nf);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t root = Find(parent, 3 * f + k);
      if (vertexOf[root] == UINT32_MAX) {
        vertexOf[root] = static_cast<std::uint32_t>(out.points.size());
        out.points.push_back(in.points[corner(f, k)]);
        welded.push_back(corner(f, k));
      }
      out.triangles[f][k] = vertexOf[root];
    }
  out.faceIds = in.faceIds;
  out.planes = in.planes;
  // A directed edge used twice: sheets touching along an edge whose ends are single fans.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> directed;
  directed.reserve(3 * nf);
  for (const Triangle& t : out.triangles)
    for (int k = 0; k < 3; ++k) directed.emplace_back(t[k], t[(k + 1) % 3]);
  std::sort(directed.begin(), directed.end());
  joined.clear();
  for (std::size_t k = 1; k < directed.size(); ++k)
    if (directed[k] == directed[k - 1]) {
      const std::uint32_t a = welded[directed[k].first], b = welded[directed[k].second];
      joined.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(joined.begin(), joined.end());
  joined.erase(std::unique(joined.begin(), joined.end()), joined.end());
  return out;
}

// `in` with each edge of `edges` (welded point indices) split at its midpoint (exact) in every
// triangle that has it; the halves keep the triangle's face id and plane class.
ExactArrays SplitAtMidpoints(const ExactArrays& in, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  ExactArrays out = in;
  out.planes.resize(out.triangles.size(), kUnknownPlane);
  std::vector<std::uint32_t> weld = Weld(in.points);
  for (const auto& [u, v] : edges) {
    const auto m = static_cast<std::uint32_t>(out.points.size());
    out.points.push_back(CGAL::midpoint(in.points[u], in.points[v]));
    weld.push_back(m);
    for (std::size_t f = 0; f < out.triangles.size(); ++f)
      for (int k = 0; k < 3; ++k) {
        Triangle& t = out.triangles[f];
        const std::uint32_t a = weld[t[k]], b = weld[t[(k + 1) % 3]];
        if (std::min(a, b) != u || std::max(a, b) != v) continue;
        const Triangle half = {m, t[(k + 1) % 3], t[(k + 2) % 3]};
        t[(k + 1) % 3] = m;
        out.triangles.push_back(half);
        out.faceIds.push_back(out.faceIds[f]);
        out.planes.push_back(out.planes[f]);
        break;
      }
  }
  return out;
}

}  // namespace

ExactSurface BuildSheets(const ExactArrays& in) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> joined;
  ExactArrays out = SplitSheets(in, joined);
  if (joined.empty()) return FromArrays(out);
  // Sheets touching along an edge whose ends are joined: its midpoint gets one copy per sheet.
  const ExactArrays split = SplitAtMidpoints(in, joined);
  out = SplitSheets(split, joined);
  if (!joined.empty())
    throw GeometryError("CSG: internal error: the sheets touching along the edge " + Where(split.points[joined[0].first]) +
                        " - " + Where(split.points[joined[0].second]) + " stay joined after splitting it");
  return FromArrays(out);
}

}  // namespace gestalt::internal
