// Joining a hole into the cycle around it (polygon_cycles.h, JoinHole).
//
// Bridge (Eberly, "Triangulation by Ear Clipping", 2002, section 2.2): take the hole's vertex M
// of largest x; cast the ray from M towards +x; the nearest boundary edge it meets from the
// inside is one crossing upward (the region lies left of its edges) with M on its left, found
// with exact orientation tests. Its hit point I and its endpoint P of larger x span, with M,
// a triangle; if no cycle vertex lies in the closed triangle, P sees M; otherwise the vertex
// inside with the smallest angle to the ray does (an edge hiding it would have an endpoint in
// the triangle at a smaller angle). Holes are joined in decreasing order of their largest x,
// so the ray never meets a hole not yet joined. Where a vertex has several nodes (bridge
// ends), the node whose wedge contains M is taken, so bridges to one vertex do not cross.
// When the ray meets nothing (M just outside the cycle: epsilon-invalid input) the hole's other
// vertices are tried in decreasing x. The bridge found is checked against every edge of the
// cycle and of the hole, and against both ends' wedges (exact); when none was found, it is
// defective (epsilon-invalid input: holes overlapping by less than epsilon, touching their
// outer along an edge), or its edge exists already (repeated indices), M is bridged to the
// node among its 32 nearest with the fewest defects and a new edge, which keeps the result
// combinatorially valid and its inverted part near the input's own.
// A hole sharing a vertex index v with the cycle is joined at v without a bridge: the cycle
// u -> v -> w and the hole x -> v -> y become u -> v -> y ... x -> v -> w.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "kernel/csg/fast/polygon_cycles.h"

namespace gestalt::internal {
namespace {

// The node of `cycle` with index `index` whose wedge contains `toward`, else the first with
// that index, else -1.
int NodeWithIndexFacing(const CycleArena& nodes, int cycle, std::uint32_t index,
                        const Vec2& toward) {
  int first = -1;
  int n = cycle;
  do {
    if (nodes[n].index == index) {
      if (LocallyInside(nodes, n, toward)) return n;
      if (first < 0) first = n;
    }
    n = nodes[n].next;
  } while (n != cycle);
  return first;
}

bool SpliceAtSharedIndex(CycleArena& nodes, int outer, int hole) {
  int h = hole;
  do {
    const int v = NodeWithIndexFacing(nodes, outer, nodes[h].index, nodes[nodes[h].next].p);
    if (v >= 0) {
      const int y = nodes[h].next;
      const int w = nodes[v].next;
      nodes[v].next = y;
      nodes[y].prev = v;
      nodes[h].next = w;
      nodes[w].prev = h;
      return true;
    }
    h = nodes[h].next;
  } while (h != hole);
  return false;
}

int RightmostNode(const CycleArena& nodes, int cycle) {
  int best = cycle;
  for (int n = nodes[cycle].next; n != cycle; n = nodes[n].next) {
    if (nodes[n].p.x() > nodes[best].p.x()) best = n;
  }
  return best;
}

// The node that sees hole node m (section comment), or -1 when the ray meets no edge.
int VisibleNode(const CycleArena& nodes, int outer, int m) {
  const Vec2 pm = nodes[m].p;
  double hitX = std::numeric_limits<double>::infinity();
  int hitNode = -1;
  int e = outer;
  do {
    const int a = e;
    const int b = nodes[e].next;
    const Vec2& pa = nodes[a].p;
    const Vec2& pb = nodes[b].p;
    e = b;
    if (!(pa.y() <= pm.y() && pm.y() <= pb.y() && pa.y() < pb.y())) continue;
    if (Orient2dSign(pa, pb, pm) < 0) continue;  // M right of the edge: not seen from inside
    double x;
    int endpoint = -1;
    if (pa.y() == pm.y()) {
      x = pa.x();
      endpoint = a;
    } else if (pb.y() == pm.y()) {
      x = pb.x();
      endpoint = b;
    } else {
      x = pa.x() + (pm.y() - pa.y()) * (pb.x() - pa.x()) / (pb.y() - pa.y());
    }
    if (x < hitX) {
      hitX = x;
      hitNode = endpoint >= 0 ? endpoint : (pa.x() >= pb.x() ? a : b);
    }
  } while (e != outer);
  if (hitNode < 0) return -1;
  const Vec2 hit(std::max(hitX, pm.x()), pm.y());
  // The triangle M, I, P counter-clockwise; the vertex inside it at the smallest angle to the
  // ray (then nearest) sees M.
  const Vec2 pp = nodes[hitNode].p;
  const bool above = pp.y() > pm.y();
  const Vec2 t1 = above ? hit : pp;
  const Vec2 t2 = above ? pp : hit;
  Vec2 best = pp;
  for (int n = nodes[outer].next;; n = nodes[n].next) {
    const Vec2& q = nodes[n].p;
    if (q != best && q.x() >= pm.x() && Orient2dSign(pm, t1, q) >= 0 &&
        Orient2dSign(t1, t2, q) >= 0 && Orient2dSign(t2, pm, q) >= 0) {
      const double qTan = std::abs(q.y() - pm.y()) * (best.x() - pm.x());
      const double bestTan = std::abs(best.y() - pm.y()) * (q.x() - pm.x());
      if (qTan < bestTan ||
          (qTan == bestTan && (q - pm).squaredNorm() < (best - pm).squaredNorm())) {
        best = q;
      }
    }
    if (n == outer) break;
  }
  // Among the nodes at that position, the one whose wedge contains M.
  int first = -1;
  int n = outer;
  do {
    if (nodes[n].p == best) {
      if (LocallyInside(nodes, n, pm)) return n;
      if (first < 0) first = n;
    }
    n = nodes[n].next;
  } while (n != outer);
  return first;
}

// Edges of the cycle through `start` that the segment m-p crosses or touches away from its
// ends, or that run along it from one of its ends (exact decisions).
int Crossings(const CycleArena& nodes, int start, const Vec2& m, const Vec2& p) {
  int count = 0;
  int e = start;
  do {
    const Vec2& a = nodes[e].p;
    const Vec2& b = nodes[nodes[e].next].p;
    e = nodes[e].next;
    const int oa = Orient2dSign(m, p, a), ob = Orient2dSign(m, p, b);
    if (oa * ob > 0) continue;
    if (oa == 0 && ob == 0) {  // collinear: overlapping if the spans share more than a point
      const Vec2 d = p - m;
      const double ta = (a - m).dot(d), tb = (b - m).dot(d), len = d.squaredNorm();
      if (std::max(ta, tb) > 0.0 && std::min(ta, tb) < len && ta != tb) ++count;
      continue;
    }
    if (a == m || a == p || b == m || b == p) continue;
    const int om = Orient2dSign(a, b, m), op = Orient2dSign(a, b, p);
    if (om * op > 0) continue;
    ++count;
  } while (e != start);
  return count;
}

// Whether q lies strictly inside the region's wedge at node a.
bool StrictlyInside(const CycleArena& nodes, int a, const Vec2& q) {
  const Vec2& pa = nodes[a].p;
  const Vec2& prev = nodes[nodes[a].prev].p;
  const Vec2& next = nodes[nodes[a].next].p;
  const int leftOfIn = Orient2dSign(prev, pa, q);
  const int leftOfOut = Orient2dSign(pa, next, q);
  if (Orient2dSign(prev, pa, next) > 0) return leftOfIn > 0 && leftOfOut > 0;
  return leftOfIn > 0 || leftOfOut > 0;
}

// What is wrong with the bridge m-p (0: nothing): edges of the cycle, of the hole or of the
// holes still to be joined that it crosses, and each end whose wedge it does not enter
// strictly.
int BridgeDefects(const CycleArena& nodes, int outer, int hole, std::span<const int> pending, int m,
                  int p) {
  int defects = Crossings(nodes, outer, nodes[m].p, nodes[p].p) +
                Crossings(nodes, hole, nodes[m].p, nodes[p].p) +
                (StrictlyInside(nodes, p, nodes[m].p) ? 0 : 1) +
                (StrictlyInside(nodes, m, nodes[p].p) ? 0 : 1);
  for (const int other : pending) defects += Crossings(nodes, other, nodes[m].p, nodes[p].p);
  return defects;
}

// The node for a bridge from m when the first choice is defective (epsilon-invalid input:
// a hole overlapping another, or touching its outer): among the 32 nearest nodes whose bridge
// edge would be new, the one with the fewest defects, then the nearest. -1 when there is none.
int LeastDefectiveNode(const CycleArena& nodes, int outer, int hole, std::span<const int> pending,
                       int m, const EdgeSet* edges) {
  std::vector<std::pair<double, int>> near;
  int n = outer;
  do {
    if (edges == nullptr || !edges->HasEither(nodes[n].index, nodes[m].index)) {
      near.push_back({(nodes[n].p - nodes[m].p).squaredNorm(), n});
    }
    n = nodes[n].next;
  } while (n != outer);
  const std::size_t keep = std::min<std::size_t>(32, near.size());
  std::partial_sort(near.begin(), near.begin() + keep, near.end());
  int best = -1;
  int bestDefects = 0;
  for (std::size_t i = 0; i < keep; ++i) {
    const int defects = BridgeDefects(nodes, outer, hole, pending, m, near[i].second);
    if (best < 0 || defects < bestDefects) {
      best = near[i].second;
      bestDefects = defects;
    }
  }
  return best;
}

}  // namespace

bool JoinHole(CycleArena& nodes, int outer, int hole, std::span<const int> pending,
              bool sharedIndices, EdgeSet* edges) {
  if (sharedIndices && SpliceAtSharedIndex(nodes, outer, hole)) return true;
  // The hole's rightmost vertex, or when its ray meets nothing (it lies just outside the
  // cycle: epsilon-invalid input) the next ones in decreasing x.
  int m = RightmostNode(nodes, hole);
  int p = VisibleNode(nodes, outer, m);
  if (p < 0) {
    std::vector<int> byX;
    int h = hole;
    do {
      byX.push_back(h);
      h = nodes[h].next;
    } while (h != hole);
    std::sort(byX.begin(), byX.end(),
              [&](int a, int b) { return nodes[a].p.x() > nodes[b].p.x(); });
    for (const int candidate : byX) {
      p = VisibleNode(nodes, outer, candidate);
      if (p >= 0) {
        m = candidate;
        break;
      }
    }
  }
  if (p < 0 || (edges != nullptr && edges->HasEither(nodes[p].index, nodes[m].index)) ||
      BridgeDefects(nodes, outer, hole, pending, m, p) > 0) {
    p = LeastDefectiveNode(nodes, outer, hole, pending, m, edges);
    if (p < 0) return false;
  }
  // outer ... p -> m -> (hole) -> ... -> m2 -> p2 -> (p's old next) ...
  const int m2 = static_cast<int>(nodes.size());
  const int p2 = m2 + 1;
  nodes.push_back(nodes[m]);
  nodes.push_back(nodes[p]);
  const int pNext = nodes[p].next;
  const int mPrev = nodes[m].prev;
  nodes[p].next = m;
  nodes[m].prev = p;
  nodes[mPrev].next = m2;
  nodes[m2].prev = mPrev;
  nodes[m2].next = p2;
  nodes[p2].prev = m2;
  nodes[p2].next = pNext;
  nodes[pNext].prev = p2;
  if (edges != nullptr) {
    edges->Add(nodes[p].index, nodes[m].index);
    edges->Add(nodes[m].index, nodes[p].index);
  }
  return true;
}

}  // namespace gestalt::internal
