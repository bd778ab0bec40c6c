// The fast boolean engine (kernel/csg/fast/README.md has the argument; this is the code).
//
// The first operand A is perturbed symbolically (predicates.h): each vertex moves along its
// vertex normal, outward for a union and inward for an intersection or difference, then by a
// common infinitesimal translation. In that configuration no vertex lies on the other surface
// and no edge meets an edge, so the two surfaces cross transversally and every decision below
// is one exact sign of the perturbed configuration:
//  1. crossings: each edge of A against each face of B whose boxes overlap, and each edge of B
//     against each face of A (edge-face crossing = the ends on opposite sides of the face's
//     plane and the edge's line through the triangle: five orientations);
//  2. winding numbers of every vertex with respect to the other solid: one vertical ray per
//     connected component (perturbed point-in-triangle and above-plane tests), then along
//     the edges, each crossing changing it by its sign (a path-independent count: checked);
//  3. the result's edges: the kept pieces of split edges (pairing, along each edge, the points
//     where the kept part starts with those where it ends), and one segment per pair of
//     crossing faces, between the two crossing points that bound it, directed by the crossing
//     signs (which of its ends is a start follows from the signs alone);
//  4. per split face, the kept edges form closed loops (each vertex one edge in, one out),
//     triangulated robustly (polygon_triangulation.h); unsplit faces are kept or dropped whole.
// Positions of the crossing points are the only rounded quantities: topology never depends on
// them, so the result is closed and 2-manifold by its indices whatever the rounding. Where a
// check of step 2, 3 or 4 finds that the decisions do not close up (the perturbation leaves a
// tie it does not break, see predicates.cpp), FastBoolean returns nullopt and the caller uses
// the exact engine.
#include "kernel/csg/fast/fast_boolean.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <climits>
#include <memory>
#include <span>

#include <Eigen/Cholesky>

#include "kernel/core/union_find.h"
#include "kernel/csg/fast/box_tree.h"
#include "kernel/csg/fast/polygon_triangulation.h"
#include "kernel/csg/fast/predicates.h"
#include "kernel/csg/solid.h"

namespace gestalt::internal {
namespace {

constexpr std::uint32_t kNone = UINT32_MAX;
constexpr int kNoWinding = INT_MIN;

// Edges of a closed mesh: triEdge[f][i] is the edge from corner i to corner i + 1 of f;
// faces[e][0] runs along e from lo to hi, faces[e][1] from hi to lo.
struct Topology {
  std::vector<std::array<std::uint32_t, 3>> triEdge;
  std::vector<std::array<std::uint32_t, 2>> verts;
  std::vector<std::array<std::uint32_t, 2>> faces;
};

// False when an edge is not used exactly twice, once in each direction.
bool BuildTopology(const Mesh& m, Topology& t) {
  const std::size_t nf = m.triangles.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> uses(3 * nf);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = m.triangles[f][i], b = m.triangles[f][(i + 1) % 3];
      if (a == b) return false;
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      uses[3 * f + i] = {key, 3 * f + i};
    }
  tbb::parallel_sort(uses.begin(), uses.end());
  if (uses.size() % 2 != 0) return false;
  const std::size_t ne = uses.size() / 2;
  t.triEdge.assign(nf, {kNone, kNone, kNone});
  t.verts.resize(ne);
  t.faces.assign(ne, {kNone, kNone});
  for (std::size_t e = 0; e < ne; ++e) {
    const auto& u0 = uses[2 * e];
    const auto& u1 = uses[2 * e + 1];
    if (u0.first != u1.first || (2 * e + 2 < uses.size() && uses[2 * e + 2].first == u0.first)) return false;
    t.verts[e] = {std::uint32_t(u0.first >> 32), std::uint32_t(u0.first)};
    for (const auto& u : {u0, u1}) {
      const std::uint32_t f = u.second / 3, i = u.second % 3;
      const bool forward = m.triangles[f][i] < m.triangles[f][(i + 1) % 3];
      std::uint32_t& slot = t.faces[e][forward ? 0 : 1];
      if (slot != kNone) return false;
      slot = f;
      t.triEdge[f][i] = static_cast<std::uint32_t>(e);
    }
  }
  return true;
}

Vec3 FaceNormal(const Mesh& m, std::uint32_t f) {
  const Triangle& t = m.triangles[f];
  const Vec3& a = m.positions[t[0]];
  return (m.positions[t[1]] - a).cross(m.positions[t[2]] - a);
}

// The direction each vertex moves in the perturbation: the point d with n . d = 1 for the unit
// normal n of every plane at the vertex (least squares, exact for up to three independent
// planes), times `sense`. So every face moves along its own normal by the same infinitesimal
// distance (an offset surface wherever that exists: every vertex of boxes, of unions of
// boxes, of a flat face's interior), and coincident faces of the two operands end up parallel
// and apart, never crossing at a position set by the ratio of two directions.
std::vector<Vec3> OffsetDirections(const FastMesh& in, double sense) {
  const Mesh& m = in.mesh;
  const std::size_t nf = m.triangles.size();
  std::vector<Vec3> unit(nf);
  for (std::uint32_t f = 0; f < nf; ++f) {
    const Vec3 n = FaceNormal(m, f);
    const double len = n.norm();
    unit[f] = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  }
  // One normal per (vertex, plane): a plane's first triangle at the vertex speaks for it.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> uses;
  uses.reserve(3 * nf);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t v : m.triangles[f]) uses.push_back({(std::uint64_t(v) << 32) | in.planes[f], f});
  tbb::parallel_sort(uses.begin(), uses.end());
  std::vector<Mat3> gram(m.positions.size(), Mat3::Zero());
  std::vector<Vec3> sum(m.positions.size(), Vec3::Zero());
  for (std::size_t i = 0; i < uses.size(); ++i) {
    if (i > 0 && uses[i].first == uses[i - 1].first) continue;
    const std::uint32_t v = std::uint32_t(uses[i].first >> 32);
    const Vec3& n = unit[uses[i].second];
    gram[v] += n * n.transpose();
    sum[v] += n;
  }
  std::vector<Vec3> dirs(m.positions.size(), Vec3::Zero());
  tbb::parallel_for(std::size_t{0}, dirs.size(), [&](std::size_t v) {
    if (sum[v].isZero(0.0) && gram[v].isZero(0.0)) return;
    // A tiny ridge keeps the solve defined where the planes span fewer than three directions
    // (a vertex inside a flat face, on a cylinder's side); it changes nothing measurable.
    const Vec3 d = (gram[v] + 1e-9 * Mat3::Identity()).ldlt().solve(sum[v]);
    dirs[v] = d.allFinite() ? Vec3(sense * d) : Vec3::Zero();
  });
  return dirs;
}

struct Operand {
  const FastMesh* in = nullptr;
  const Mesh* m = nullptr;
  bool moved = false;
  Topology topo;
  std::vector<BBox> boxes;
  std::unique_ptr<BoxTree> tree;
  std::vector<Vec3> dirs;  // moved operand: direction of motion of each vertex

  PerturbedPoint P(std::uint32_t v) const { return {&m->positions[v], moved ? &dirs[v] : nullptr, moved}; }
};

bool Prepare(Operand& o, const FastMesh& in, bool moved, double sense) {
  o.in = &in;
  o.m = &in.mesh;
  o.moved = moved;
  if (!BuildTopology(in.mesh, o.topo)) return false;
  const std::size_t nf = in.mesh.triangles.size();
  o.boxes.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    BBox b;
    for (std::uint32_t v : in.mesh.triangles[f]) b.Add(in.mesh.positions[v]);
    o.boxes[f] = b;
  }
  o.tree = std::make_unique<BoxTree>(o.boxes);
  if (moved) o.dirs = OffsetDirections(in, sense);
  return true;
}

struct Crossing {
  std::uint32_t edge, face;
  int sign;   // +1: lo -> hi enters the face's solid (from the face's front to its back)
  double t;   // parameter along lo -> hi (rounded; orders the crossings of one edge)
};

// The crossing of edge e of E with face f of F: 0 (none) or its sign.
int Cross(const Operand& E, std::uint32_t e, const Operand& F, std::uint32_t f) {
  const auto [lo, hi] = E.topo.verts[e];
  const PerturbedPoint p0 = E.P(lo), p1 = E.P(hi);
  const Triangle& t = F.m->triangles[f];
  const PerturbedPoint q0 = F.P(t[0]), q1 = F.P(t[1]), q2 = F.P(t[2]);
  const int s0 = Orient3d(q0, q1, q2, p0);
  if (s0 == 0) return 0;
  const int s1 = Orient3d(q0, q1, q2, p1);
  if (s1 == 0 || s1 == s0) return 0;
  const int e0 = Orient3d(p0, p1, q0, q1);
  if (e0 == 0 || Orient3d(p0, p1, q1, q2) != e0 || Orient3d(p0, p1, q2, q0) != e0) return 0;
  return s0 > 0 ? 1 : -1;
}

// Where edge e of E crosses face f of F, as a parameter along lo -> hi (rounded): where the
// line meets the plane, from the ends' exact sides; for an edge in the plane (both ends on it
// exactly), where the perturbation's first-order terms cancel.
double CrossingParameter(const Operand& E, std::uint32_t e, const Operand& F, std::uint32_t f) {
  const auto [lo, hi] = E.topo.verts[e];
  const Triangle& t = F.m->triangles[f];
  const PerturbedPoint q0 = F.P(t[0]), q1 = F.P(t[1]), q2 = F.P(t[2]);
  auto still = [](const PerturbedPoint& p) { return PerturbedPoint{p.p, nullptr, false}; };
  const PerturbedPoint p0 = E.P(lo), p1 = E.P(hi);
  const bool on0 = Orient3d(still(q0), still(q1), still(q2), still(p0)) == 0;
  const bool on1 = Orient3d(still(q0), still(q1), still(q2), still(p1)) == 0;
  double d0, d1;
  if (on0 && on1) {
    d0 = Orient3dFirstOrder(q0, q1, q2, p0);
    d1 = Orient3dFirstOrder(q0, q1, q2, p1);
  } else {
    if (on0) return 0.0;
    if (on1) return 1.0;
    const Vec3& base = F.m->positions[t[0]];
    const Vec3 n = FaceNormal(*F.m, f);
    d0 = n.dot(E.m->positions[lo] - base);
    d1 = n.dot(E.m->positions[hi] - base);
  }
  const double r = d0 / (d0 - d1);
  if (!(r >= 0.0)) return r < 0.0 ? 0.0 : 0.5;
  return std::min(r, 1.0);
}

// The crossing point of edge c.edge of E with face c.face of F, rounded; a coordinate in which
// the face is constant (an axis-aligned face, the common case of CAD parts) is that constant
// exactly, so the point stays exactly in the face's plane and no ulp-thin sliver appears
// between it and the face's other points.
Vec3 CrossingPoint(const Operand& E, const Operand& F, const Crossing& c) {
  const auto [lo, hi] = E.topo.verts[c.edge];
  const Vec3& a = E.m->positions[lo];
  const Vec3& b = E.m->positions[hi];
  Vec3 p = c.t <= 0.5 ? Vec3(a + c.t * (b - a)) : Vec3(b + (1.0 - c.t) * (a - b));
  const Triangle& f = F.m->triangles[c.face];
  const Vec3 &q0 = F.m->positions[f[0]], &q1 = F.m->positions[f[1]], &q2 = F.m->positions[f[2]];
  for (int k = 0; k < 3; ++k)
    if (q0[k] == q1[k] && q1[k] == q2[k]) p[k] = q0[k];
  return p;
}

// The winding number of vertex v of `self` with respect to `other`: signed count of other's
// faces above v' along the vertical (each +1 where the ray leaves, -1 where it enters).
int RayWinding(const Operand& self, std::uint32_t v, const Operand& other) {
  const Vec3& p = self.m->positions[v];
  if (!other.tree->Bounds().Contains(p)) return 0;
  const PerturbedPoint pp = self.P(v);
  int w = 0;
  other.tree->AboveColumn(p.x(), p.y(), p.z(), [&](std::uint32_t f) {
    const Triangle& t = other.m->triangles[f];
    const PerturbedPoint q0 = other.P(t[0]), q1 = other.P(t[1]), q2 = other.P(t[2]);
    const int o = Orient2dXY(q0, q1, q2);
    if (o == 0) return;
    if (Orient2dXY(q0, q1, pp) != o || Orient2dXY(q1, q2, pp) != o || Orient2dXY(q2, q0, pp) != o) return;
    if (Orient3d(q0, q1, q2, pp) != -o) return;
    w += o;
  });
  return w;
}

// Winding numbers of all vertices of `self` (kNoWinding for unused ones); false when two paths
// disagree.
bool Windings(const Operand& self, const std::vector<Crossing>& xs, const Operand& other, std::vector<int>& w) {
  const std::size_t nv = self.m->positions.size(), ne = self.topo.verts.size();
  std::vector<int> sum(ne, 0);
  for (const Crossing& c : xs) sum[c.edge] += c.sign;
  std::vector<std::uint32_t> start(nv + 1, 0), adj(2 * ne);
  for (const auto& [lo, hi] : self.topo.verts) {
    ++start[lo + 1];
    ++start[hi + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::uint32_t e = 0; e < ne; ++e) {
    adj[fill[self.topo.verts[e][0]]++] = e;
    adj[fill[self.topo.verts[e][1]]++] = e;
  }
  w.assign(nv, kNoWinding);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t s = 0; s < nv; ++s) {
    if (w[s] != kNoWinding || start[s] == start[s + 1]) continue;
    w[s] = RayWinding(self, s, other);
    queue.assign(1, s);
    while (!queue.empty()) {
      const std::uint32_t u = queue.back();
      queue.pop_back();
      for (std::uint32_t k = start[u]; k < start[u + 1]; ++k) {
        const std::uint32_t e = adj[k];
        const auto [lo, hi] = self.topo.verts[e];
        const std::uint32_t x = lo == u ? hi : lo;
        const int wx = w[u] + (lo == u ? sum[e] : -sum[e]);
        if (w[x] == kNoWinding) {
          w[x] = wx;
          queue.push_back(x);
        } else if (w[x] != wx) {
          return false;
        }
      }
    }
  }
  return true;
}

bool Kept(int w, bool outside) { return outside ? w <= 0 : w >= 1; }

// The kept pieces of every edge, as directed (lo -> hi) pairs of result vertices.
struct EdgePieces {
  std::vector<std::uint32_t> start;  // pieces of edge e: list[start[e] .. start[e + 1])
  std::vector<std::array<std::uint32_t, 2>> list;
};

// `xs` sorted by edge then parameter; crossing i is result vertex xBase + i.
bool BuildPieces(const Operand& o, const std::vector<Crossing>& xs, std::uint32_t xBase, const std::vector<int>& w,
                 const std::vector<std::uint32_t>& id, bool outside, EdgePieces& out) {
  const std::size_t ne = o.topo.verts.size();
  out.start.assign(ne + 1, 0);
  out.list.clear();
  std::vector<std::uint32_t> sources, sinks;
  std::size_t k = 0;
  for (std::uint32_t e = 0; e < ne; ++e) {
    out.start[e] = static_cast<std::uint32_t>(out.list.size());
    const auto [lo, hi] = o.topo.verts[e];
    const bool keptLo = Kept(w[lo], outside), keptHi = Kept(w[hi], outside);
    sources.clear();
    sinks.clear();
    if (keptLo) sources.push_back(id[lo]);
    for (; k < xs.size() && xs[k].edge == e; ++k) {
      const bool enters = xs[k].sign > 0;
      (enters != outside ? sources : sinks).push_back(xBase + static_cast<std::uint32_t>(k));
    }
    if (keptHi) sinks.push_back(id[hi]);
    if (sources.size() != sinks.size()) return false;
    for (std::size_t i = 0; i < sources.size(); ++i) out.list.push_back({sources[i], sinks[i]});
  }
  out.start[ne] = static_cast<std::uint32_t>(out.list.size());
  return true;
}

// One intersection segment: face fa of A meets face fb of B between two crossing points,
// `from` -> `to` running along nB x nA (the direction that keeps A's part outside B on its left).
struct Segment {
  std::uint32_t fa, fb, from, to;
};

struct SegmentEnd {
  std::uint32_t fa, fb, vertex;
  bool start;
  bool operator<(const SegmentEnd& o) const {
    if (fa != o.fa) return fa < o.fa;
    if (fb != o.fb) return fb < o.fb;
    return start < o.start;
  }
};

bool BuildSegments(const Operand& A, const std::vector<Crossing>& xa, std::uint32_t xaBase, const Operand& B,
                   const std::vector<Crossing>& xb, std::uint32_t xbBase, std::vector<Segment>& segments) {
  std::vector<SegmentEnd> ends;
  ends.reserve(2 * (xa.size() + xb.size()));
  // An edge of A crossing face fb: in each face of A along the edge's direction there, it starts
  // the segment where it enters B.
  for (std::size_t i = 0; i < xa.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      const int along = k == 0 ? xa[i].sign : -xa[i].sign;
      ends.push_back({A.topo.faces[xa[i].edge][k], xa[i].face, xaBase + std::uint32_t(i), along > 0});
    }
  // An edge of B crossing face fa: it starts the segment of each of its faces where (in that
  // face's direction) it leaves A.
  for (std::size_t i = 0; i < xb.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      const int along = k == 0 ? xb[i].sign : -xb[i].sign;
      ends.push_back({xb[i].face, B.topo.faces[xb[i].edge][k], xbBase + std::uint32_t(i), along < 0});
    }
  tbb::parallel_sort(ends.begin(), ends.end());
  if (ends.size() % 2 != 0) return false;
  segments.resize(ends.size() / 2);
  for (std::size_t i = 0; i < ends.size(); i += 2) {
    const SegmentEnd& e0 = ends[i];
    const SegmentEnd& e1 = ends[i + 1];
    if (e0.fa != e1.fa || e0.fb != e1.fb || e0.start || !e1.start) return false;
    segments[i / 2] = {e0.fa, e0.fb, e1.vertex, e0.vertex};
  }
  return true;
}

// Follows directed edges into closed loops; false unless every vertex has one edge out and one in.
bool FormLoops(std::vector<std::array<std::uint32_t, 2>>& edges, std::vector<std::vector<std::uint32_t>>& loops) {
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i][0] == edges[i - 1][0]) return false;
  auto next = [&edges](std::uint32_t v) -> std::size_t {
    auto it = std::lower_bound(edges.begin(), edges.end(), std::array<std::uint32_t, 2>{v, 0});
    return it != edges.end() && (*it)[0] == v ? std::size_t(it - edges.begin()) : SIZE_MAX;
  };
  std::vector<char> used(edges.size(), 0);
  loops.clear();
  for (std::size_t s = 0; s < edges.size(); ++s) {
    if (used[s]) continue;
    std::vector<std::uint32_t> loop;
    std::size_t i = s;
    while (!used[i]) {
      used[i] = 1;
      loop.push_back(edges[i][0]);
      i = next(edges[i][1]);
      if (i == SIZE_MAX) return false;
    }
    if (i != s) return false;
    loops.push_back(std::move(loop));
  }
  return true;
}

// The kept region of split face f of `o`: its edges' kept pieces and its segments, as loops.
bool FaceLoops(const Operand& o, std::uint32_t f, const EdgePieces& pieces, std::span<const std::array<std::uint32_t, 2>> segs,
               std::vector<std::vector<std::uint32_t>>& loops) {
  std::vector<std::array<std::uint32_t, 2>> edges(segs.begin(), segs.end());
  for (int i = 0; i < 3; ++i) {
    const std::uint32_t e = o.topo.triEdge[f][i];
    const bool forward = o.topo.faces[e][0] == f;
    for (std::uint32_t k = pieces.start[e]; k < pieces.start[e + 1]; ++k) {
      const auto& p = pieces.list[k];
      edges.push_back(forward ? p : std::array<std::uint32_t, 2>{p[1], p[0]});
    }
  }
  return FormLoops(edges, loops);
}

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

// Among the triangles on edge {u, v} (`uses`), flips the first pair that one split face made,
// one running u -> v and the other v -> u, to the quadrilateral's other diagonal, unless that
// is an edge already or either triangle changed this round.
template <class Exists>
void FlipOneDiagonal(Mesh& m, const std::vector<std::uint32_t>& origin, std::uint32_t u, std::uint32_t v,
                     std::span<const std::pair<std::uint64_t, std::uint32_t>> uses, const Exists& exists, std::vector<char>& touched) {
  for (const auto& x : uses)
    for (const auto& y : uses) {
      const std::uint32_t t1 = x.second, t2 = y.second;
      if (t1 == t2 || origin[t1] == kNone || origin[t1] != origin[t2] || touched[t1] || touched[t2]) continue;
      // Rotate both so the shared edge comes first: t1 u -> v, t2 v -> u.
      Triangle a = m.triangles[t1], b = m.triangles[t2];
      for (int k = 0; k < 3 && !(a[0] == u && a[1] == v); ++k) std::rotate(a.begin(), a.begin() + 1, a.end());
      for (int k = 0; k < 3 && !(b[0] == v && b[1] == u); ++k) std::rotate(b.begin(), b.begin() + 1, b.end());
      if (a[0] != u || a[1] != v || b[0] != v || b[1] != u) continue;
      const std::uint32_t apexA = a[2], apexB = b[2];
      if (apexA == apexB || exists(EdgeKey(apexA, apexB))) continue;
      m.triangles[t1] = {u, apexB, apexA};
      m.triangles[t2] = {apexB, v, apexA};
      touched[t1] = touched[t2] = 1;
      return;
    }
}

// Faces triangulated apart may both choose a diagonal between the same two vertices (two
// vertices on one edge of the input triangle they share, e.g. where the kept region there is
// degenerate): the edge then has four triangles. Such a diagonal is flipped in one of the
// faces (to the other diagonal of its quadrilateral, if that is no edge yet): the triangles
// stay the triangulation of the same loops. `origin[t]`: the split face that made t (kNone for
// a whole input triangle). False when a duplicate remains.
bool DedupeEdges(Mesh& m, const std::vector<std::uint32_t>& origin) {
  for (int round = 0; round < 16; ++round) {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> uses;
    uses.reserve(3 * m.triangles.size());
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
      for (int i = 0; i < 3; ++i) uses.push_back({EdgeKey(m.triangles[t][i], m.triangles[t][(i + 1) % 3]), t});
    tbb::parallel_sort(uses.begin(), uses.end());
    auto exists = [&uses](std::uint64_t key) {
      auto it = std::lower_bound(uses.begin(), uses.end(), std::pair<std::uint64_t, std::uint32_t>{key, 0});
      return it != uses.end() && it->first == key;
    };
    bool any = false;
    std::vector<char> touched(m.triangles.size(), 0);
    for (std::size_t i = 0; i < uses.size();) {
      std::size_t j = i;
      while (j < uses.size() && uses[j].first == uses[i].first) ++j;
      if (j - i > 2) {
        any = true;
        const std::uint32_t u = std::uint32_t(uses[i].first >> 32), v = std::uint32_t(uses[i].first);
        FlipOneDiagonal(m, origin, u, v, std::span(uses).subspan(i, j - i), exists, touched);
      }
      i = j;
    }
    if (!any) return true;
    if (std::find(touched.begin(), touched.end(), 1) == touched.end()) return false;
  }
  return false;
}

}  // namespace

double LargestCoordinate(const Mesh& mesh) {
  double scale = 0.0;
  for (const Vec3& p : mesh.positions) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  return scale;
}

std::vector<std::uint32_t> ClassifyPlanes(const Mesh& mesh) {
  const std::size_t nf = mesh.triangles.size();
  std::vector<std::uint32_t> planes(nf);
  Topology topo;
  UnionFind uf(nf);
  if (BuildTopology(mesh, topo)) {
    for (std::size_t e = 0; e < topo.verts.size(); ++e) {
      const std::uint32_t f0 = topo.faces[e][0], f1 = topo.faces[e][1];
      const Triangle& t0 = mesh.triangles[f0];
      const Triangle& t1 = mesh.triangles[f1];
      std::uint32_t opposite = kNone;
      for (std::uint32_t v : t1)
        if (v != topo.verts[e][0] && v != topo.verts[e][1]) opposite = v;
      auto pt = [&mesh](std::uint32_t v) { return PerturbedPoint{&mesh.positions[v], nullptr, false}; };
      if (Orient3d(pt(t0[0]), pt(t0[1]), pt(t0[2]), pt(opposite)) != 0) continue;
      if (FaceNormal(mesh, f0).dot(FaceNormal(mesh, f1)) <= 0.0) continue;
      uf.Unite(f0, f1);
    }
  }
  for (std::uint32_t f = 0; f < nf; ++f) planes[f] = uf.Find(f);
  return planes;
}

std::optional<FastMesh> FastBoolean(BooleanOp op, const FastMesh& a, const FastMesh& b, FastBooleanStats* stats) {
  FastBooleanStats local;
  if (!stats) stats = &local;
  auto fail = [stats](const char* why) -> std::optional<FastMesh> {
    stats->failure = why;
    return std::nullopt;
  };
  const bool outsideA = op != BooleanOp::kIntersection;
  const bool outsideB = op == BooleanOp::kUnion;
  Operand A, B;
  if (!Prepare(A, a, true, op == BooleanOp::kUnion ? 1.0 : -1.0) || !Prepare(B, b, false, 1.0))
    return fail("an operand is not 2-manifold by its indices");

  // 1. Crossings.
  tbb::enumerable_thread_specific<std::vector<Crossing>> localA, localB;
  const BBox& boundsB = B.tree->Bounds();
  const std::uint32_t nfa = static_cast<std::uint32_t>(a.mesh.triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, nfa, 128), [&](const tbb::blocked_range<std::uint32_t>& r) {
    std::vector<Crossing>& xa = localA.local();
    std::vector<Crossing>& xb = localB.local();
    for (std::uint32_t fa = r.begin(); fa != r.end(); ++fa) {
      if (!A.boxes[fa].Overlaps(boundsB)) continue;
      B.tree->Overlapping(A.boxes[fa], [&](std::uint32_t fb) {
        for (int i = 0; i < 3; ++i) {
          const std::uint32_t e = A.topo.triEdge[fa][i];
          if (A.topo.faces[e][0] != fa) continue;
          if (const int s = Cross(A, e, B, fb)) xa.push_back({e, fb, s, CrossingParameter(A, e, B, fb)});
        }
        for (int i = 0; i < 3; ++i) {
          const std::uint32_t e = B.topo.triEdge[fb][i];
          if (B.topo.faces[e][0] != fb) continue;
          if (const int s = Cross(B, e, A, fa)) xb.push_back({e, fa, s, CrossingParameter(B, e, A, fa)});
        }
      });
    }
  });
  auto gather = [](tbb::enumerable_thread_specific<std::vector<Crossing>>& local) {
    std::vector<Crossing> all;
    for (const auto& v : local) all.insert(all.end(), v.begin(), v.end());
    tbb::parallel_sort(all.begin(), all.end(), [](const Crossing& x, const Crossing& y) {
      if (x.edge != y.edge) return x.edge < y.edge;
      if (x.t != y.t) return x.t < y.t;
      return x.face < y.face;
    });
    return all;
  };
  const std::vector<Crossing> xa = gather(localA), xb = gather(localB);

  // 2. Winding numbers.
  std::vector<int> wa, wb;
  bool okA = true, okB = true;
  tbb::parallel_invoke([&] { okA = Windings(A, xa, B, wa); }, [&] { okB = Windings(B, xb, A, wb); });
  if (!okA || !okB) return fail("winding numbers depend on the path");

  // Result vertices: kept vertices of A, of B, then the crossing points.
  FastMesh out;
  Mesh& m = out.mesh;
  std::vector<std::uint32_t> idA(a.mesh.positions.size(), kNone), idB(b.mesh.positions.size(), kNone);
  auto keepVertices = [&](const FastMesh& in, const std::vector<int>& w, bool outside, std::vector<std::uint32_t>& id) {
    for (std::size_t v = 0; v < id.size(); ++v)
      if (w[v] != kNoWinding && Kept(w[v], outside)) {
        id[v] = static_cast<std::uint32_t>(m.positions.size());
        m.positions.push_back(in.mesh.positions[v]);
        out.constructed.push_back(in.constructed.empty() ? 0 : in.constructed[v]);
      }
  };
  keepVertices(a, wa, outsideA, idA);
  keepVertices(b, wb, outsideB, idB);
  const std::uint32_t xaBase = static_cast<std::uint32_t>(m.positions.size());
  for (const Crossing& c : xa) m.positions.push_back(CrossingPoint(A, B, c));
  const std::uint32_t xbBase = static_cast<std::uint32_t>(m.positions.size());
  for (const Crossing& c : xb) m.positions.push_back(CrossingPoint(B, A, c));
  out.constructed.resize(m.positions.size(), 1);

  // 3. Edges of the result.
  EdgePieces piecesA, piecesB;
  if (!BuildPieces(A, xa, xaBase, wa, idA, outsideA, piecesA) || !BuildPieces(B, xb, xbBase, wb, idB, outsideB, piecesB))
    return fail("the crossings along an edge do not pair up");
  std::vector<Segment> segments;
  if (!BuildSegments(A, xa, xaBase, B, xb, xbBase, segments)) return fail("a pair of faces does not meet in one segment");

  // Segments per face, directed for that face's kept part.
  auto perFace = [](std::size_t nf, const std::vector<Segment>& segs, bool ofA, bool forward,
                    std::vector<std::uint32_t>& start, std::vector<std::array<std::uint32_t, 2>>& list) {
    start.assign(nf + 1, 0);
    for (const Segment& s : segs) ++start[(ofA ? s.fa : s.fb) + 1];
    for (std::size_t f = 0; f < nf; ++f) start[f + 1] += start[f];
    list.resize(segs.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const Segment& s : segs)
      list[fill[ofA ? s.fa : s.fb]++] = forward ? std::array<std::uint32_t, 2>{s.from, s.to} : std::array<std::uint32_t, 2>{s.to, s.from};
  };
  std::vector<std::uint32_t> segStartA, segStartB;
  std::vector<std::array<std::uint32_t, 2>> segListA, segListB;
  perFace(a.mesh.triangles.size(), segments, true, outsideA, segStartA, segListA);
  perFace(b.mesh.triangles.size(), segments, false, !outsideB, segStartB, segListB);

  // 4. Faces.
  const bool reverseB = op == BooleanOp::kDifference;
  const double epsilon = kFastBooleanRelativeEpsilon * LargestCoordinate(m);
  std::uint32_t planeOffset = 0;
  for (std::uint32_t p : a.planes) planeOffset = std::max(planeOffset, p + 1);

  bool ok = true;
  std::vector<std::uint32_t> origin;  // per result triangle: its split face (numbered across both operands), or kNone
  std::uint32_t splitCount = 0;
  auto emitOperand = [&](const Operand& o, const std::vector<int>& w, const std::vector<std::uint32_t>& id, bool outside,
                         const EdgePieces& pieces, const std::vector<std::uint32_t>& segStart,
                         const std::vector<std::array<std::uint32_t, 2>>& segList, bool reverse, std::uint32_t planeShift) {
    const Mesh& src = *o.m;
    const std::uint32_t nf = static_cast<std::uint32_t>(src.triangles.size());
    std::vector<std::uint32_t> split;
    for (std::uint32_t f = 0; f < nf; ++f)
      if (segStart[f] != segStart[f + 1]) split.push_back(f);
    std::vector<std::vector<Triangle>> results(split.size());
    std::atomic<bool> good{true};
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, split.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
      std::vector<std::vector<std::uint32_t>> loops;
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        const std::uint32_t f = split[i];
        std::span<const std::array<std::uint32_t, 2>> segs(segList.data() + segStart[f], segStart[f + 1] - segStart[f]);
        if (!FaceLoops(o, f, pieces, segs, loops)) {
          good = false;
          return;
        }
        results[i] = TriangulateLoops(m.positions, loops, FaceNormal(src, f), epsilon);
      }
    });
    if (!good) {
      ok = false;
      return;
    }
    std::size_t next = 0;
    for (std::uint32_t f = 0; f < nf; ++f) {
      const std::uint32_t faceId = src.faceIds.empty() ? 0u : src.faceIds[f];
      const std::uint32_t plane = o.in->planes[f] + planeShift;
      auto emit = [&](Triangle t, std::uint32_t from) {
        if (reverse) std::swap(t[1], t[2]);
        m.triangles.push_back(t);
        m.faceIds.push_back(faceId);
        out.planes.push_back(plane);
        origin.push_back(from);
      };
      if (next < split.size() && split[next] == f) {
        for (const Triangle& t : results[next]) emit(t, splitCount);
        ++splitCount;
        ++next;
        continue;
      }
      const Triangle& t = src.triangles[f];
      const bool k0 = Kept(w[t[0]], outside);
      if (Kept(w[t[1]], outside) != k0 || Kept(w[t[2]], outside) != k0) {
        ok = false;
        return;
      }
      if (k0) emit({id[t[0]], id[t[1]], id[t[2]]}, kNone);
    }
  };
  emitOperand(A, wa, idA, outsideA, piecesA, segStartA, segListA, false, 0);
  if (!ok) return fail("a split face's edges do not form loops, or an unsplit face has mixed windings");
  emitOperand(B, wb, idB, outsideB, piecesB, segStartB, segListB, reverseB, planeOffset);
  if (!ok) return fail("a split face's edges do not form loops, or an unsplit face has mixed windings");
  if (!DedupeEdges(m, origin)) return fail("an edge is left with four triangles");
  {
    stats->crossings = xa.size() + xb.size();
    std::size_t split = 0;
    for (std::size_t f = 0; f < a.mesh.triangles.size(); ++f) split += segStartA[f] != segStartA[f + 1];
    for (std::size_t f = 0; f < b.mesh.triangles.size(); ++f) split += segStartB[f] != segStartB[f + 1];
    stats->splitFaces = split;
  }
  return out;
}

}  // namespace gestalt::internal
