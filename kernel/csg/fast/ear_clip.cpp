// Ear clipping of cycles (polygon_cycles.h, ClipEars).
//
// An ear at node c (neighbours p, n) is cut when it is valid: p and n are distinct vertices,
// the new edge p-n is new in both directions (guard edges), c turns left exactly, and no node
// that was not convex when the cycle began lies in the closed triangle p, c, n (nodes at the
// position of p, c or n excepted: bridge ends and touching vertices). Convex nodes never turn
// reflex as ears are cut (the angle at a vertex only shrinks), and a triangle holding any
// vertex holds a reflex one, so testing the initially reflex nodes suffices; they are kept
// sorted by x for range queries. Valid ears are cut best first (a priority queue, stale
// entries skipped by a version per node), the best being the one whose triangle is least thin
// (2 area / longest edge squared) and which makes no sliver: an ear whose tip lies within
// epsilon of the new edge, or whose new edge passes within epsilon of the vertex beyond p or n
// (a collinear run), is cut only when no other ear is left, so runs of collinear vertices are
// fanned rather than spanned. This is the choice Manifold's EarClip makes in spirit (ears
// ranked by a cost that sees nearby vertices); the code is ours.
//
// When no valid ear is left before the last triangle (epsilon-invalid input: a slightly
// self-crossing loop, a zero-area sliver, a hole outside its outer), every ear is re-examined
// (a blocking vertex may have gone), then the least bad ear is cut: the least inverted one
// among those failing only convexity, or the smallest among convex ears failing only the
// emptiness test, so inverted triangles stay as thin as the input's own inversion. If every
// ear fails the guard, the cycle is split at a vertex it passes twice (no new edge), else
// along a chord new in both directions; only a cycle whose every chord already exists forces
// a repeated edge (an index pattern no set of disjoint regions produces).
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "kernel/csg/fast/polygon_cycles.h"

namespace gestalt::internal {
namespace {

constexpr double kNotEligible = -std::numeric_limits<double>::infinity();

double SegmentDistanceSquared(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (q - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - q).squaredNorm();
}

double Cross(const Vec2& p, const Vec2& c, const Vec2& n) {
  return (c.x() - p.x()) * (n.y() - p.y()) - (c.y() - p.y()) * (n.x() - p.x());
}

struct QueuedEar {
  double priority;
  int node;
  int version;
  bool operator<(const QueuedEar& o) const {  // max-heap: higher priority, then lower node
    if (priority != o.priority) return priority < o.priority;
    return node > o.node;
  }
};

class EarClipper {
 public:
  EarClipper(CycleArena& nodes, double epsilon, EdgeSet* guard, std::vector<Triangle>& out)
      : nodes_(nodes), epsilon_(epsilon), epsilon2_(epsilon * epsilon), guard_(guard), out_(out) {}

  void Run(const std::vector<int>& starts) {
    pending_ = starts;
    while (!pending_.empty()) {
      const int start = pending_.back();
      pending_.pop_back();
      ClipCycle(start);
    }
  }

 private:
  struct Status {
    bool valid = false;
    double priority = 0.0;  // valid ears: larger is better
    double fallback = kNotEligible;  // invalid ears that pass the guard: larger is less bad
  };

  std::uint32_t Index(int n) const { return nodes_[n].index; }

  void Grow() {
    if (version_.size() < nodes_.size()) {
      version_.resize(nodes_.size(), 0);
      alive_.resize(nodes_.size(), 1);
    }
  }

  int CountAndRevive(int start) {
    int m = 0;
    int n = start;
    do {
      alive_[n] = 1;
      ++m;
      n = nodes_[n].next;
    } while (n != start);
    return m;
  }

  void BuildReflexIndex(int start) {
    reflex_.clear();
    int n = start;
    do {
      if (Orient(nodes_, nodes_[n].prev, n, nodes_[n].next) <= 0) {
        reflex_.push_back({nodes_[n].p.x(), n});
      }
      n = nodes_[n].next;
    } while (n != start);
    std::sort(reflex_.begin(), reflex_.end());
  }

  enum class Blocking { kNone, kNear, kInside };

  // Whether a node not convex at the start lies in the closed triangle p, c, n (exactly), or
  // within epsilon of it (rounded distances).
  Blocking Blocker(int p, int c, int n) const {
    const Vec2& a = nodes_[p].p;
    const Vec2& b = nodes_[c].p;
    const Vec2& d = nodes_[n].p;
    const double minX = std::min({a.x(), b.x(), d.x()}) - epsilon_;
    const double maxX = std::max({a.x(), b.x(), d.x()}) + epsilon_;
    const double minY = std::min({a.y(), b.y(), d.y()}) - epsilon_;
    const double maxY = std::max({a.y(), b.y(), d.y()}) + epsilon_;
    Blocking result = Blocking::kNone;
    auto it = std::lower_bound(reflex_.begin(), reflex_.end(),
                               std::pair<double, int>{minX, std::numeric_limits<int>::min()});
    for (; it != reflex_.end() && it->first <= maxX; ++it) {
      const int q = it->second;
      if (!alive_[q] || q == p || q == c || q == n) continue;
      const Vec2& pq = nodes_[q].p;
      if (pq.y() < minY || pq.y() > maxY) continue;
      if (pq == a || pq == b || pq == d) continue;
      if (Orient2dSign(a, b, pq) >= 0 && Orient2dSign(b, d, pq) >= 0 &&
          Orient2dSign(d, a, pq) >= 0) {
        return Blocking::kInside;
      }
      if (epsilon2_ > 0.0 && std::min({SegmentDistanceSquared(pq, a, b),
                                       SegmentDistanceSquared(pq, b, d),
                                       SegmentDistanceSquared(pq, d, a)}) <= epsilon2_) {
        result = Blocking::kNear;
      }
    }
    return result;
  }

  Status Evaluate(int c) const {
    Status s;
    const int p = nodes_[c].prev;
    const int n = nodes_[c].next;
    if (Index(p) == Index(n)) return s;
    if (guard_ != nullptr && guard_->HasEither(Index(p), Index(n))) return s;
    const Vec2& a = nodes_[p].p;
    const Vec2& b = nodes_[c].p;
    const Vec2& d = nodes_[n].p;
    const double cross = Cross(a, b, d);
    if (Orient(nodes_, p, c, n) <= 0) {
      s.fallback = std::isfinite(cross) ? std::min(cross, 0.0) : -1e300;
      return s;
    }
    const Blocking blocking = Blocker(p, c, n);
    if (blocking == Blocking::kInside) {
      s.fallback = std::isfinite(cross) ? -cross : -1e300;
      return s;
    }
    const double longest2 = std::max({(b - a).squaredNorm(), (d - b).squaredNorm(),
                                      (a - d).squaredNorm()});
    double priority = cross / longest2;  // 2 area / longest^2, at most sqrt(3)/2
    const double base2 = (d - a).squaredNorm();
    const bool sliver = cross * cross <= epsilon2_ * base2 ||  // tip within epsilon of p-n
                        SegmentDistanceSquared(nodes_[nodes_[p].prev].p, a, d) <= epsilon2_ ||
                        SegmentDistanceSquared(nodes_[nodes_[n].next].p, a, d) <= epsilon2_;
    if (sliver) priority -= 2.0;
    if (!std::isfinite(priority)) priority = -3.0;
    if (blocking == Blocking::kNear) {
      s.fallback = 4.0 + priority;  // exactly valid: the first choice once no ear is left
      return s;
    }
    s.valid = true;
    s.priority = priority;
    return s;
  }

  void Push(int c) {
    ++version_[c];
    const Status s = Evaluate(c);
    if (s.valid) queue_.push({s.priority, c, version_[c]});
  }

  void Cut(int c) {
    const int p = nodes_[c].prev;
    const int n = nodes_[c].next;
    out_.push_back({Index(p), Index(c), Index(n)});
    if (guard_ != nullptr) {
      guard_->Add(Index(n), Index(p));
      guard_->Add(Index(p), Index(n));
    }
    nodes_[p].next = n;
    nodes_[n].prev = p;
    alive_[c] = 0;
    ++version_[c];
  }

  // Splits the cycle through `start` at two nodes of one index; false when there are none.
  bool SplitAtRepeat(int start) {
    repeats_.clear();
    int n = start;
    do {
      repeats_.push_back({Index(n), n});
      n = nodes_[n].next;
    } while (n != start);
    std::sort(repeats_.begin(), repeats_.end());
    for (std::size_t i = 1; i < repeats_.size(); ++i) {
      if (repeats_[i].first != repeats_[i - 1].first) continue;
      const int a = repeats_[i - 1].second;
      const int b = repeats_[i].second;
      // a -> ... -> bPrev -> b -> ... -> aPrev -> a  becomes  a -> ... -> bPrev -> a  and
      // b -> ... -> aPrev -> b (a and b are the same vertex, so no edge changes).
      const int aPrev = nodes_[a].prev;
      const int bPrev = nodes_[b].prev;
      nodes_[bPrev].next = a;
      nodes_[a].prev = bPrev;
      nodes_[aPrev].next = b;
      nodes_[b].prev = aPrev;
      pending_.push_back(a);
      pending_.push_back(b);
      return true;
    }
    return false;
  }

  // Splits the cycle along a chord whose edge is new in both directions; false when none is.
  bool SplitAlongChord(int start) {
    for (int a = start;; a = nodes_[a].next) {
      for (int b = nodes_[nodes_[a].next].next; b != nodes_[a].prev; b = nodes_[b].next) {
        if (Index(a) == Index(b) || guard_->HasEither(Index(a), Index(b))) continue;
        guard_->Add(Index(a), Index(b));
        guard_->Add(Index(b), Index(a));
        // a -> ... -> b -> ... -> a  becomes  a -> ... -> b -> a  and  b' -> ... -> a' -> b'.
        const int a2 = static_cast<int>(nodes_.size());
        const int b2 = a2 + 1;
        nodes_.push_back(nodes_[a]);
        nodes_.push_back(nodes_[b]);
        Grow();
        const int aPrev = nodes_[a].prev;
        const int bNext = nodes_[b].next;
        nodes_[b].next = a;
        nodes_[a].prev = b;
        nodes_[b2].next = bNext;
        nodes_[bNext].prev = b2;
        nodes_[aPrev].next = a2;
        nodes_[a2].prev = aPrev;
        nodes_[a2].next = b2;
        nodes_[b2].prev = a2;
        pending_.push_back(a);
        pending_.push_back(b2);
        return true;
      }
      if (nodes_[a].next == start) return false;
    }
  }

  enum class Fallback { kRequeued, kCut, kSplit };

  // No valid ear is queued and m > 3: re-examine every ear, else cut the least bad one, else
  // split the cycle.
  Fallback CutLeastBad(int& start, int& m) {
    int best = -1;
    double bestScore = kNotEligible;
    int n = start;
    do {
      ++version_[n];
      const Status s = Evaluate(n);
      if (s.valid) queue_.push({s.priority, n, version_[n]});
      if (s.fallback > bestScore) {
        bestScore = s.fallback;
        best = n;
      }
      n = nodes_[n].next;
    } while (n != start);
    if (!queue_.empty()) return Fallback::kRequeued;  // a blocking vertex had gone
    if (best < 0) {
      if (SplitAtRepeat(start)) return Fallback::kSplit;
      if (guard_ != nullptr && SplitAlongChord(start)) return Fallback::kSplit;
      // Every chord exists already: cut the most convex ear, repeating an edge.
      n = start;
      do {
        const double cross = Cross(nodes_[nodes_[n].prev].p, nodes_[n].p, nodes_[nodes_[n].next].p);
        if (best < 0 || cross > bestScore) {
          bestScore = cross;
          best = n;
        }
        n = nodes_[n].next;
      } while (n != start);
    }
    CutAndUpdate(best, start, m);
    return Fallback::kCut;
  }

  // Drops spikes x -> p -> c -> p' -> y (the cycle going to c and straight back, p and p'
  // one vertex) at `c` and, as each drop can make another, at p: x -> p -> y remains, the
  // edges p -> c and c -> p cancelling.
  void DropSpikes(int c, int& start, int& m) {
    while (m >= 4 && alive_[c]) {
      const int p = nodes_[c].prev;
      const int n = nodes_[c].next;
      if (Index(p) != Index(n)) return;
      const int y = nodes_[n].next;
      nodes_[p].next = y;
      nodes_[y].prev = p;
      alive_[c] = alive_[n] = 0;
      ++version_[c];
      ++version_[n];
      if (start == c || start == n) start = p;
      m -= 2;
      Push(p);
      Push(y);
      c = p;
    }
  }

  void ClipCycle(int start) {
    Grow();
    int m = CountAndRevive(start);
    queue_ = {};
    if (m >= 4) {
      cycle_.clear();
      int n = start;
      do {
        cycle_.push_back(n);
        n = nodes_[n].next;
      } while (n != start);
      for (const int c : cycle_) DropSpikes(c, start, m);
    }
    if (m < 3) {  // a 2-cycle a -> b -> a: its two edges cancel
      for (int i = 0, n = start; i < m; ++i, n = nodes_[n].next) alive_[n] = 0;
      return;
    }
    if (m > 3) {
      BuildReflexIndex(start);
      queue_ = {};
      int n = start;
      do {
        Push(n);
        n = nodes_[n].next;
      } while (n != start);
    }
    while (m > 3) {
      if (queue_.empty()) {
        const Fallback f = CutLeastBad(start, m);
        if (f == Fallback::kSplit) return;
        continue;
      }
      const QueuedEar ear = queue_.top();
      queue_.pop();
      const int c = ear.node;
      if (!alive_[c] || ear.version != version_[c]) continue;
      const int p = nodes_[c].prev;
      const int n = nodes_[c].next;
      if (guard_ != nullptr && guard_->HasEither(Index(p), Index(n))) continue;
      CutAndUpdate(c, start, m);
    }
    if (m < 3) {
      for (int i = 0, n = start; i < m; ++i, n = nodes_[n].next) alive_[n] = 0;
      return;
    }
    const int p = nodes_[start].prev;
    const int n = nodes_[start].next;
    out_.push_back({Index(p), Index(start), Index(n)});
    alive_[p] = alive_[start] = alive_[n] = 0;
  }

  void CutAndUpdate(int c, int& start, int& m) {
    const int p = nodes_[c].prev;
    const int n = nodes_[c].next;
    if (c == start) start = n;
    Cut(c);
    --m;
    Push(p);
    Push(n);
    DropSpikes(p, start, m);
    DropSpikes(n, start, m);
  }

  CycleArena& nodes_;
  double epsilon_;
  double epsilon2_;
  EdgeSet* guard_;
  std::vector<Triangle>& out_;
  std::vector<int> pending_;
  std::vector<int> version_;
  std::vector<char> alive_;
  std::vector<std::pair<double, int>> reflex_;
  std::vector<std::pair<std::uint32_t, int>> repeats_;
  std::vector<int> cycle_;
  std::priority_queue<QueuedEar> queue_;
};

}  // namespace

void ClipEars(CycleArena& nodes, const std::vector<int>& starts, double epsilon,
              EdgeSet* guardEdges, std::vector<Triangle>& out) {
  EarClipper(nodes, epsilon, guardEdges, out).Run(starts);
}

}  // namespace gestalt::internal
