// Polygon triangulation for the fast boolean engine (polygon_triangulation.h).
//
// 1. Projection: drop the axis where |normal| is largest; the other two, taken in cyclic order
//    (y, z), (z, x) or (x, y) and swapped when that component is negative, see the loops as
//    the normal's side does, so counter-clockwise stays counter-clockwise. Dropping a
//    coordinate is exact, so the exact orientation tests (orient2d.h) decide on the caller's
//    doubles.
// 2. Normalization (indices only, loop_normalize.h): repeats a, a merge; loop edges a -> b and
//    b -> a cancel (spikes, slits, a hole sharing an edge with its outer becomes a notch); a
//    loop passing a vertex twice is cut there into two (a figure eight into its lobes).
// 3. Classification by signed area A and perimeter L: A > eps L / 2 is an outer loop,
//    A < -eps L / 2 a hole, anything thinner a flat loop (a sliver of width below epsilon,
//    two coincident back-to-back paths). Each hole goes to the innermost outer containing it:
//    the one of least area among those whose exact winding number around the first hole
//    vertex farther than epsilon from their boundary is nonzero (Contains). Holes in no outer
//    and flat loops are triangulated alone.
// 4. Holes are joined into their outer (hole_bridge.cpp) and every cycle is ear clipped
//    (ear_clip.cpp). Cycles of negative area (holes alone, flat loops) are clipped mirrored,
//    so their triangles come out as inverted as the loop is and no more.
// Single loops of 3 and 4 distinct vertices (most calls) skip all of this; the other calls
// reuse per-thread buffers.
#include "kernel/csg/fast/polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/csg/fast/ear_clip.h"
#include "kernel/csg/fast/loop_normalize.h"
#include "kernel/csg/fast/polygon_cycles.h"

namespace gestalt::internal {
namespace {

struct Projection {
  int u = 0;
  int v = 1;
  Vec2 operator()(const Vec3& p) const { return {p[u], p[v]}; }
};

Projection ProjectionAlong(const Vec3& normal) {
  const Vec3 a = normal.cwiseAbs();
  int k = 2;
  if (a.x() > a.y() && a.x() > a.z()) {
    k = 0;
  } else if (a.y() > a.z()) {
    k = 1;
  }
  Projection proj{(k + 1) % 3, (k + 2) % 3};
  if (normal[k] < 0.0) std::swap(proj.u, proj.v);
  return proj;
}

void CheckInput(std::span<const Vec3> positions, std::span<const std::vector<std::uint32_t>> loops,
                const Vec3& normal, double epsilon) {
  const std::string where = "TriangulateLoops: ";
  if (!std::isfinite(epsilon) || epsilon < 0.0) {
    throw InvalidInput(where + "epsilon must be finite and >= 0, got " + std::to_string(epsilon));
  }
  if (!normal.allFinite()) throw InvalidInput(where + "the normal is not finite");
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (loops[l].size() < 2) {
      throw InvalidInput(where + "loop " + std::to_string(l) + " has " +
                         std::to_string(loops[l].size()) + " vertices (at least 2 needed)");
    }
    for (std::size_t i = 0; i < loops[l].size(); ++i) {
      const std::uint32_t idx = loops[l][i];
      if (idx >= positions.size()) {
        throw InvalidInput(where + "loop " + std::to_string(l) + " entry " + std::to_string(i) +
                           ": vertex index " + std::to_string(idx) + " is outside the " +
                           std::to_string(positions.size()) + " positions");
      }
      if (!positions[idx].allFinite()) {
        throw InvalidInput(where + "loop " + std::to_string(l) + " entry " + std::to_string(i) +
                           ": position " + std::to_string(idx) + " is not finite");
      }
    }
  }
}

bool Distinct(const std::vector<std::uint32_t>& loop) {
  for (std::size_t i = 0; i < loop.size(); ++i) {
    for (std::size_t j = i + 1; j < loop.size(); ++j) {
      if (loop[i] == loop[j]) return false;
    }
  }
  return true;
}

double Cross(const Vec2& p, const Vec2& c, const Vec2& n) {
  return (c.x() - p.x()) * (n.y() - p.y()) - (c.y() - p.y()) * (n.x() - p.x());
}

// 2 area / longest edge squared: 0 for a needle, sqrt(3)/2 for an equilateral triangle.
double Roundness(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double longest2 =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  const double r = std::abs(Cross(a, b, c)) / longest2;
  return std::isfinite(r) ? r : 0.0;
}

// Four distinct vertices a, b, c, d: the diagonal whose two triangles turn the loop's way
// exactly; both possible: the rounder pair; neither: the less inverted pair.
void TriangulateQuad(const std::vector<std::uint32_t>& q, std::span<const Vec3> positions,
                     const Projection& proj, std::vector<Triangle>& out) {
  const Vec2 p[4] = {proj(positions[q[0]]), proj(positions[q[1]]), proj(positions[q[2]]),
                     proj(positions[q[3]])};
  const double area2 = Cross(p[0], p[1], p[2]) + Cross(p[0], p[2], p[3]);
  const int s = area2 < 0.0 ? -1 : 1;
  const bool ac = s * Orient2dSign(p[0], p[1], p[2]) > 0 && s * Orient2dSign(p[0], p[2], p[3]) > 0;
  const bool bd = s * Orient2dSign(p[1], p[2], p[3]) > 0 && s * Orient2dSign(p[1], p[3], p[0]) > 0;
  bool useAc;
  if (ac != bd) {
    useAc = ac;
  } else if (ac) {
    useAc = std::min(Roundness(p[0], p[1], p[2]), Roundness(p[0], p[2], p[3])) >=
            std::min(Roundness(p[1], p[2], p[3]), Roundness(p[1], p[3], p[0]));
  } else {
    useAc = std::min(s * Cross(p[0], p[1], p[2]), s * Cross(p[0], p[2], p[3])) >=
            std::min(s * Cross(p[1], p[2], p[3]), s * Cross(p[1], p[3], p[0]));
  }
  if (useAc) {
    out.push_back({q[0], q[1], q[2]});
    out.push_back({q[0], q[2], q[3]});
  } else {
    out.push_back({q[1], q[2], q[3]});
    out.push_back({q[1], q[3], q[0]});
  }
}

// A loop after normalization: a range of NormalizedLoops::indices, simple by index.
struct SimpleLoop {
  std::size_t begin = 0;
  std::size_t end = 0;
  double area = 0.0;  // signed, in the projection
  double perimeter = 0.0;
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // bounding box
  enum Kind { kOuter, kHole, kFlat } kind = kOuter;
};

// Exact winding test of `q` against a loop: 1 inside, -1 outside, 0 on its boundary.
int PointInLoop(const std::vector<Vec2>& pts, const SimpleLoop& loop, const Vec2& q) {
  int winding = 0;
  for (std::size_t i = loop.begin; i < loop.end; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[i + 1 < loop.end ? i + 1 : loop.begin];
    if (a == q) return 0;
    if (a.y() <= q.y()) {
      if (b.y() > q.y()) {
        const int o = Orient2dSign(a, b, q);
        if (o == 0) return 0;
        if (o > 0) ++winding;
      } else if (a.y() == q.y() && b.y() == q.y() && std::min(a.x(), b.x()) <= q.x() &&
                 q.x() <= std::max(a.x(), b.x())) {
        return 0;
      }
    } else if (b.y() <= q.y()) {
      const int o = Orient2dSign(a, b, q);
      if (o == 0) return 0;
      if (o < 0) --winding;
    }
  }
  return winding != 0 ? 1 : -1;
}

// Whether q lies within epsilon of the loop's boundary (rounded distances).
bool NearLoop(const std::vector<Vec2>& pts, const SimpleLoop& loop, const Vec2& q, double epsilon) {
  const double epsilon2 = epsilon * epsilon;
  for (std::size_t i = loop.begin; i < loop.end; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[i + 1 < loop.end ? i + 1 : loop.begin];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((a + t * ab - q).squaredNorm() <= epsilon2) return true;
  }
  return false;
}

// Whether `outer` contains `hole`: decided by the exact winding test at the first hole vertex
// farther than epsilon from the outer's boundary; a hole lying wholly within epsilon of it
// counts as inside. Vertices that close are skipped, so that a hole crossing its outer by
// less than epsilon stays that outer's hole.
bool Contains(const std::vector<Vec2>& pts, const SimpleLoop& outer, const SimpleLoop& hole,
              double epsilon) {
  const double slack = epsilon + 1e-12 * ((outer.hi - outer.lo).cwiseAbs().sum());
  if (hole.lo.x() < outer.lo.x() - slack || hole.lo.y() < outer.lo.y() - slack ||
      hole.hi.x() > outer.hi.x() + slack || hole.hi.y() > outer.hi.y() + slack) {
    return false;
  }
  for (std::size_t i = hole.begin; i < hole.end; ++i) {
    const int side = PointInLoop(pts, outer, pts[i]);
    if (side != 0 && !NearLoop(pts, outer, pts[i], epsilon)) return side > 0;
  }
  return true;
}

int AddCycle(CycleArena& nodes, const NormalizedLoops& w, const std::vector<Vec2>& pts,
             const SimpleLoop& loop, bool mirror) {
  const int first = static_cast<int>(nodes.size());
  const int count = static_cast<int>(loop.end - loop.begin);
  for (int i = 0; i < count; ++i) {
    CycleNode node;
    node.p = pts[loop.begin + i];
    if (mirror) node.p.x() = -node.p.x();
    node.index = w.indices[loop.begin + i];
    node.prev = first + (i + count - 1) % count;
    node.next = first + (i + 1) % count;
    nodes.push_back(node);
  }
  return first;
}

// The general path's buffers, kept per thread between calls (most calls are small, and their
// allocations would cost as much as their work).
struct Scratch : NormalizedLoops {
  LoopNormalizer normalizer;
  std::vector<SimpleLoop> loops;
  std::vector<Vec2> pts;
  std::vector<int> owner, starts, holes, holeStarts;
  CycleArena nodes;
  EdgeSet guard;
  EarClipper clipper;
};

std::vector<Triangle> TriangulateGeneral(std::span<const Vec3> positions,
                                         std::span<const std::vector<std::uint32_t>> loops,
                                         const Projection& proj, double epsilon) {
  thread_local Scratch w;
  w.normalizer.Run(loops, w);
  w.loops.clear();
  std::vector<Vec2>& pts = w.pts;
  pts.resize(w.indices.size());
  for (std::size_t i = 0; i < w.indices.size(); ++i) pts[i] = proj(positions[w.indices[i]]);
  for (const auto& [begin, end] : w.ranges) {
    SimpleLoop loop;
    loop.begin = begin;
    loop.end = end;
    w.loops.push_back(loop);
  }
  for (SimpleLoop& loop : w.loops) {
    const Vec2 origin = pts[loop.begin];
    loop.lo = loop.hi = origin;
    double area2 = 0.0;
    for (std::size_t i = loop.begin; i < loop.end; ++i) {
      const Vec2& a = pts[i];
      const Vec2& b = pts[i + 1 < loop.end ? i + 1 : loop.begin];
      area2 += Cross(origin, a, b);
      loop.perimeter += (b - a).norm();
      loop.lo = loop.lo.cwiseMin(a);
      loop.hi = loop.hi.cwiseMax(a);
    }
    loop.area = 0.5 * area2;
    const double flat = 0.5 * epsilon * loop.perimeter;
    loop.kind = loop.area > flat    ? SimpleLoop::kOuter
                : loop.area < -flat ? SimpleLoop::kHole
                                    : SimpleLoop::kFlat;
  }

  // Innermost containing outer of each hole (-1: none).
  const int loopCount = static_cast<int>(w.loops.size());
  std::vector<int>& owner = w.owner;
  owner.assign(loopCount, -1);
  for (int h = 0; h < loopCount; ++h) {
    if (w.loops[h].kind != SimpleLoop::kHole) continue;
    for (int o = 0; o < loopCount; ++o) {
      if (w.loops[o].kind != SimpleLoop::kOuter) continue;
      if (owner[h] >= 0 && w.loops[o].area >= w.loops[owner[h]].area) continue;
      if (Contains(pts, w.loops[o], w.loops[h], epsilon)) owner[h] = o;
    }
  }

  const bool repeats = w.repeats;
  const bool anyHole = std::any_of(owner.begin(), owner.end(), [](int o) { return o >= 0; });
  EdgeSet* guardPtr = nullptr;
  if (repeats || anyHole) {
    guardPtr = &w.guard;
    w.guard.Reset(3 * w.indices.size());
    for (const auto& [begin, end] : w.ranges) {
      for (std::size_t i = begin; i < end; ++i)
        w.guard.Add(w.indices[i], w.indices[i + 1 < end ? i + 1 : begin]);
    }
  }

  CycleArena& nodes = w.nodes;
  nodes.clear();
  std::vector<int>& starts = w.starts;
  starts.clear();
  std::vector<int>& holes = w.holes;
  std::vector<int>& holeStarts = w.holeStarts;
  for (int l = 0; l < loopCount; ++l) {
    const SimpleLoop& loop = w.loops[l];
    if (loop.kind == SimpleLoop::kHole && owner[l] >= 0) continue;  // joined below
    const int start = AddCycle(nodes, w, pts, loop, loop.area < 0.0);
    starts.push_back(start);
    if (loop.kind != SimpleLoop::kOuter) continue;
    holes.clear();
    for (int h = 0; h < loopCount; ++h) {
      if (owner[h] == l) holes.push_back(h);
    }
    std::sort(holes.begin(), holes.end(), [&](int a, int b) {
      return w.loops[a].hi.x() > w.loops[b].hi.x() ||
             (w.loops[a].hi.x() == w.loops[b].hi.x() && a < b);
    });
    holeStarts.clear();
    for (const int h : holes) holeStarts.push_back(AddCycle(nodes, w, pts, w.loops[h], false));
    for (std::size_t i = 0; i < holes.size(); ++i) {
      const int hole = holeStarts[i];
      const std::span<const int> pending(holeStarts.data() + i + 1, holeStarts.size() - i - 1);
      if (JoinHole(nodes, start, hole, pending, repeats, guardPtr)) continue;
      const SimpleLoop& loop = w.loops[holes[i]];
      for (std::size_t k = 0; k < loop.end - loop.begin; ++k) {
        nodes[hole + k].p.x() = -nodes[hole + k].p.x();  // alone, mirrored like a hole in no outer
      }
      starts.push_back(hole);
    }
  }
  std::vector<Triangle> out;
  out.reserve(w.indices.size() + 2 * loopCount);
  w.clipper.Run(nodes, starts, epsilon, guardPtr, out);
  return out;
}

}  // namespace

std::vector<Triangle> TriangulateLoops(std::span<const Vec3> positions,
                                       std::span<const std::vector<std::uint32_t>> loops,
                                       const Vec3& normal, double epsilon) {
  CheckInput(positions, loops, normal, epsilon);
  const Projection proj = ProjectionAlong(normal);
  if (loops.size() == 1 && loops[0].size() <= 4 && Distinct(loops[0])) {
    const auto& loop = loops[0];
    if (loop.size() == 3) return {{loop[0], loop[1], loop[2]}};
    if (loop.size() == 4) {
      std::vector<Triangle> out;
      out.reserve(2);
      TriangulateQuad(loop, positions, proj, out);
      return out;
    }
  }
  return TriangulateGeneral(positions, loops, proj, epsilon);
}

}  // namespace gestalt::internal
