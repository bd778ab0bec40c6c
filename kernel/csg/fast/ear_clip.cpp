// Ear clipping of cycles (ear_clip.h).
//
// An ear at node c (neighbours p, n) is cut when it is valid: p and n are distinct vertices,
// the new edge p-n is new in both directions (guard edges), c turns left exactly, and no node
// that was not convex when the cycle began lies in the closed triangle p, c, n (nodes at the
// position of p, c or n excepted: bridge ends and touching vertices). Convex nodes never turn
// reflex as ears are cut (the angle at a vertex only shrinks), and a triangle holding any
// vertex holds a reflex one, so testing the initially reflex nodes suffices; they are kept
// in a uniform grid (node_grid.h) for range queries. A reflex node within epsilon of the
// triangle but not in it makes the ear a fallback (below). An ear found blocked waits for its
// blocker to go, then is looked at again. Valid ears are cut best first (a binary heap, stale
// entries skipped by a version per node), the best being the one whose triangle is least thin
// (2 area / longest edge squared) and which makes no sliver: an ear whose tip lies within
// epsilon of the new edge, or whose new edge passes within epsilon of the vertex beyond p or n
// (a collinear run), is cut only when no other ear is left, so runs of collinear vertices are
// fanned rather than spanned. This is the choice Manifold's EarClip makes in spirit (ears
// ranked by a cost that sees nearby vertices); the code is ours.
//
// When no valid ear is left before the last triangle (epsilon-invalid input: a slightly
// self-crossing loop, a zero-area sliver, a hole outside its outer), every ear is re-examined
// (a blocking vertex may have gone), then the least bad ear is cut: first a flat one (its
// tip within epsilon of the new edge: harmless), then the one of least area among the
// inverted ones, the convex ones holding a vertex or larger than the rest of the cycle (a
// fold), and those only within epsilon of a vertex (exactly valid, counted at half their
// area: where a polygon crosses itself by less than epsilon an edge can pass through such an
// ear with no vertex in it), so inverted triangles stay as thin as the input's inversion. If
// every ear fails the guard, the cycle is split at a vertex it passes twice (no new edge), else
// along a chord new in both directions; only a cycle whose every chord already exists forces
// a repeated edge (an index pattern no set of disjoint regions produces).
#include "kernel/csg/fast/ear_clip.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernel/csg/fast/node_grid.h"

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

}  // namespace

class EarClipper::State {
 public:
  void Run(CycleArena& nodes, const std::vector<int>& starts, double epsilon, EdgeSet* guard,
           std::vector<Triangle>& out) {
    nodes_ = &nodes;
    out_ = &out;
    guard_ = guard;
    epsilon_ = epsilon;
    epsilon2_ = epsilon * epsilon;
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
    double priority = 0.0;           // valid ears: larger is better
    double fallback = kNotEligible;  // invalid ears that pass the guard: larger is less bad
    int blocker = -1;  // a node in or near the triangle: the ear is looked at again when it goes
  };

  CycleNode& N(int n) { return (*nodes_)[n]; }
  const CycleNode& N(int n) const { return (*nodes_)[n]; }
  std::uint32_t Index(int n) const { return N(n).index; }

  void Grow() {
    if (version_.size() < nodes_->size()) {
      version_.resize(nodes_->size(), 0);
      alive_.resize(nodes_->size(), 1);
      waitHead_.resize(nodes_->size(), -1);
    }
  }

  int CountAndRevive(int start) {
    int m = 0;
    int n = start;
    do {
      alive_[n] = 1;
      waitHead_[n] = -1;
      ++m;
      n = N(n).next;
    } while (n != start);
    return m;
  }

  void BuildReflexIndex(int start) {
    reflex_.clear();
    int n = start;
    do {
      if (Orient(*nodes_, N(n).prev, n, N(n).next) <= 0) reflex_.push_back(n);
      n = N(n).next;
    } while (n != start);
    grid_.Build(*nodes_, reflex_);
  }

  // Twice the cycle's signed area, and the rounding allowed when comparing ears with it.
  void MeasureArea(int start) {
    area2_ = 0.0;
    Vec2 lo = N(start).p, hi = lo;
    int n = start;
    do {
      area2_ += Cross(N(start).p, N(n).p, N(N(n).next).p);
      lo = lo.cwiseMin(N(n).p);
      hi = hi.cwiseMax(N(n).p);
      n = N(n).next;
    } while (n != start);
    const double size = (hi - lo).norm();
    areaSlack_ = 1e-9 * size * size + 4.0 * epsilon_ * size;
  }

  void PushQueue(const QueuedEar& ear) {
    heap_.push_back(ear);
    std::push_heap(heap_.begin(), heap_.end());
  }

  enum class Blocking { kNone, kNear, kInside };

  // Whether a node not convex at the start lies in the closed triangle p, c, n (exactly), or
  // within epsilon of it (rounded distances).
  // `blocker`: the node found in (or, for kNear, near) the triangle. Each candidate is first
  // screened in doubles: more than epsilon (plus a bound on the rounding, 1e-14 of the
  // lengths) right of an edge's line, it is farther than epsilon from the triangle.
  Blocking Blocker(int p, int c, int n, int& blocker) const {
    const Vec2& a = N(p).p;
    const Vec2& b = N(c).p;
    const Vec2& d = N(n).p;
    const Vec2* corner[3] = {&a, &b, &d};
    Vec2 edge[3];
    double slack[3];
    for (int e = 0; e < 3; ++e) {
      edge[e] = *corner[(e + 1) % 3] - *corner[e];
      const double len = std::abs(edge[e].x()) + std::abs(edge[e].y());
      slack[e] = len * (epsilon_ + 1e-14 * len);
    }
    const double minX = std::min({a.x(), b.x(), d.x()}) - epsilon_;
    const double maxX = std::max({a.x(), b.x(), d.x()}) + epsilon_;
    const double minY = std::min({a.y(), b.y(), d.y()}) - epsilon_;
    const double maxY = std::max({a.y(), b.y(), d.y()}) + epsilon_;
    bool near = false;
    const bool inside = grid_.Any(a, b, d, epsilon_, [&](int q) {
      if (!alive_[q] || q == p || q == c || q == n) return false;
      const Vec2& pq = N(q).p;
      if (pq.x() < minX || pq.x() > maxX || pq.y() < minY || pq.y() > maxY) return false;
      for (int e = 0; e < 3; ++e) {
        const Vec2 r = pq - *corner[e];
        const double cross = edge[e].x() * r.y() - edge[e].y() * r.x();
        const double len = std::abs(edge[e].x()) + std::abs(edge[e].y());
        if (cross < -(slack[e] + 1e-14 * len * (std::abs(r.x()) + std::abs(r.y())))) return false;
      }
      if (pq == a || pq == b || pq == d) return false;
      if (Orient2dSign(a, b, pq) >= 0 && Orient2dSign(b, d, pq) >= 0 &&
          Orient2dSign(d, a, pq) >= 0) {
        blocker = q;
        return true;
      }
      if (!near && epsilon2_ > 0.0 &&
          std::min({SegmentDistanceSquared(pq, a, b), SegmentDistanceSquared(pq, b, d),
                    SegmentDistanceSquared(pq, d, a)}) <= epsilon2_) {
        near = true;
        blocker = q;
      }
      return false;
    });
    if (inside) return Blocking::kInside;
    return near ? Blocking::kNear : Blocking::kNone;
  }

  Status Evaluate(int c) const {
    Status s;
    const int p = N(c).prev;
    const int n = N(c).next;
    if (Index(p) == Index(n)) return s;
    if (guard_ != nullptr && guard_->HasEither(Index(p), Index(n))) return s;
    const Vec2& a = N(p).p;
    const Vec2& b = N(c).p;
    const Vec2& d = N(n).p;
    const double cross = Cross(a, b, d);
    if (Orient(*nodes_, p, c, n) <= 0) {
      // Flat within epsilon: harmless, the first choice once no ear is left; else by area.
      const double height = std::abs(cross) / (d - a).norm();
      s.fallback = !std::isfinite(cross) ? -1e300
                   : height <= epsilon_  ? 8.0 - (epsilon_ > 0.0 ? height / epsilon_ : 0.0)
                                         : -std::abs(cross);
      return s;
    }
    if (Folds(cross)) {  // larger than what is left: the cycle overlaps itself
      s.fallback = std::isfinite(cross) ? area2_ - cross : -1e300;
      return s;
    }
    const Blocking blocking = Blocker(p, c, n, s.blocker);
    if (blocking == Blocking::kInside) {
      s.fallback = std::isfinite(cross) ? -cross : -1e300;
      return s;
    }
    const double longest2 =
        std::max({(b - a).squaredNorm(), (d - b).squaredNorm(), (a - d).squaredNorm()});
    double priority = cross / longest2;  // 2 area / longest^2, at most sqrt(3)/2
    const double base2 = (d - a).squaredNorm();
    const bool sliver = cross * cross <= epsilon2_ * base2 ||  // tip within epsilon of p-n
                        SegmentDistanceSquared(N(N(p).prev).p, a, d) <= epsilon2_ ||
                        SegmentDistanceSquared(N(N(n).next).p, a, d) <= epsilon2_;
    if (sliver) priority -= 2.0;
    if (!std::isfinite(priority)) priority = -3.0;
    if (blocking == Blocking::kNear) {
      s.fallback = -0.5 * cross;  // exactly valid, yet the polygon may cross itself here
      return s;
    }
    s.valid = true;
    s.priority = priority;
    return s;
  }

  void Push(int c) {
    ++version_[c];
    const Status s = Evaluate(c);
    if (s.valid) PushQueue({s.priority, c, version_[c]});
    if (s.blocker >= 0) Wait(c, s.blocker);
  }

  // Ear c waits for node q to go (its triangle held q or came within epsilon of it).
  void Wait(int c, int q) {
    waiters_.push_back({c, version_[c], waitHead_[q]});
    waitHead_[q] = static_cast<int>(waiters_.size()) - 1;
  }

  // Node q went: the ears that waited for it, unchanged since, are looked at again.
  void Wake(int q) {
    for (int w = waitHead_[q]; w >= 0;) {
      const Waiter waiter = waiters_[w];
      w = waiter.next;
      if (alive_[waiter.ear] && version_[waiter.ear] == waiter.version) Push(waiter.ear);
    }
    waitHead_[q] = -1;
  }

  // Whether an ear of twice the area `cross` is larger than the cycle's remaining area, which
  // no ear of a simple cycle is (rounding allowed for).
  bool Folds(double cross) const { return cross > area2_ + areaSlack_; }

  void Cut(int c) {
    const int p = N(c).prev;
    const int n = N(c).next;
    area2_ -= Cross(N(p).p, N(c).p, N(n).p);
    out_->push_back({Index(p), Index(c), Index(n)});
    if (guard_ != nullptr) {
      guard_->Add(Index(n), Index(p));
      guard_->Add(Index(p), Index(n));
    }
    N(p).next = n;
    N(n).prev = p;
    alive_[c] = 0;
    ++version_[c];
    Wake(c);
  }

  // Splits the cycle through `start` at two nodes of one index; false when there are none.
  bool SplitAtRepeat(int start) {
    repeats_.clear();
    int n = start;
    do {
      repeats_.push_back({Index(n), n});
      n = N(n).next;
    } while (n != start);
    std::sort(repeats_.begin(), repeats_.end());
    for (std::size_t i = 1; i < repeats_.size(); ++i) {
      if (repeats_[i].first != repeats_[i - 1].first) continue;
      const int a = repeats_[i - 1].second;
      const int b = repeats_[i].second;
      // a -> ... -> bPrev -> b -> ... -> aPrev -> a  becomes  a -> ... -> bPrev -> a  and
      // b -> ... -> aPrev -> b (a and b are the same vertex, so no edge changes).
      const int aPrev = N(a).prev;
      const int bPrev = N(b).prev;
      N(bPrev).next = a;
      N(a).prev = bPrev;
      N(aPrev).next = b;
      N(b).prev = aPrev;
      pending_.push_back(a);
      pending_.push_back(b);
      return true;
    }
    return false;
  }

  // Splits the cycle along a chord whose edge is new in both directions; false when none is.
  bool SplitAlongChord(int start) {
    for (int a = start;; a = N(a).next) {
      for (int b = N(N(a).next).next; b != N(a).prev; b = N(b).next) {
        if (Index(a) == Index(b) || guard_->HasEither(Index(a), Index(b))) continue;
        guard_->Add(Index(a), Index(b));
        guard_->Add(Index(b), Index(a));
        // a -> ... -> b -> ... -> a  becomes  a -> ... -> b -> a  and  b' -> ... -> a' -> b'.
        const int a2 = static_cast<int>(nodes_->size());
        const int b2 = a2 + 1;
        nodes_->push_back(N(a));
        nodes_->push_back(N(b));
        Grow();
        const int aPrev = N(a).prev;
        const int bNext = N(b).next;
        N(b).next = a;
        N(a).prev = b;
        N(b2).next = bNext;
        N(bNext).prev = b2;
        N(aPrev).next = a2;
        N(a2).prev = aPrev;
        N(a2).next = b2;
        N(b2).prev = a2;
        pending_.push_back(a);
        pending_.push_back(b2);
        return true;
      }
      if (N(a).next == start) return false;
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
      if (s.valid) PushQueue({s.priority, n, version_[n]});
      if (s.blocker >= 0) Wait(n, s.blocker);
      if (s.fallback > bestScore) {
        bestScore = s.fallback;
        best = n;
      }
      n = N(n).next;
    } while (n != start);
    if (!heap_.empty()) return Fallback::kRequeued;  // a blocking vertex had gone
    if (best < 0) {
      if (SplitAtRepeat(start)) return Fallback::kSplit;
      if (guard_ != nullptr && SplitAlongChord(start)) return Fallback::kSplit;
      // Every chord exists already: cut the most convex ear, repeating an edge.
      n = start;
      do {
        const double cross = Cross(N(N(n).prev).p, N(n).p, N(N(n).next).p);
        if (best < 0 || cross > bestScore) {
          bestScore = cross;
          best = n;
        }
        n = N(n).next;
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
      const int p = N(c).prev;
      const int n = N(c).next;
      if (Index(p) != Index(n)) return;
      const int y = N(n).next;
      N(p).next = y;
      N(y).prev = p;
      alive_[c] = alive_[n] = 0;
      ++version_[c];
      ++version_[n];
      Wake(c);
      Wake(n);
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
    heap_.clear();
    waiters_.clear();
    if (m >= 4) {
      cycle_.clear();
      int n = start;
      do {
        cycle_.push_back(n);
        n = N(n).next;
      } while (n != start);
      for (const int c : cycle_) DropSpikes(c, start, m);
    }
    if (m < 3) {  // a 2-cycle a -> b -> a: its two edges cancel
      for (int i = 0, n = start; i < m; ++i, n = N(n).next) alive_[n] = 0;
      return;
    }
    if (m > 3) {
      BuildReflexIndex(start);
      MeasureArea(start);
      heap_.clear();
      int n = start;
      do {
        Push(n);
        n = N(n).next;
      } while (n != start);
    }
    while (m > 3) {
      if (heap_.empty()) {
        const Fallback f = CutLeastBad(start, m);
        if (f == Fallback::kSplit) return;
        continue;
      }
      std::pop_heap(heap_.begin(), heap_.end());
      const QueuedEar ear = heap_.back();
      heap_.pop_back();
      const int c = ear.node;
      if (!alive_[c] || ear.version != version_[c]) continue;
      const int p = N(c).prev;
      const int n = N(c).next;
      if (guard_ != nullptr && guard_->HasEither(Index(p), Index(n))) continue;
      if (Folds(Cross(N(p).p, N(c).p, N(n).p))) continue;  // looked at again if none is left
      CutAndUpdate(c, start, m);
    }
    if (m < 3) {
      for (int i = 0, n = start; i < m; ++i, n = N(n).next) alive_[n] = 0;
      return;
    }
    const int p = N(start).prev;
    const int n = N(start).next;
    out_->push_back({Index(p), Index(start), Index(n)});
    alive_[p] = alive_[start] = alive_[n] = 0;
  }

  void CutAndUpdate(int c, int& start, int& m) {
    const int p = N(c).prev;
    const int n = N(c).next;
    if (c == start) start = n;
    Cut(c);
    --m;
    Push(p);
    Push(n);
    DropSpikes(p, start, m);
    DropSpikes(n, start, m);
  }

  CycleArena* nodes_ = nullptr;
  std::vector<Triangle>* out_ = nullptr;
  EdgeSet* guard_ = nullptr;
  double epsilon_ = 0.0;
  double epsilon2_ = 0.0;
  double area2_ = 0.0;  // twice the signed area of the cycle being clipped
  double areaSlack_ = 0.0;
  std::vector<int> pending_;
  std::vector<int> version_;
  std::vector<char> alive_;
  std::vector<int> reflex_;
  NodeGrid grid_;
  std::vector<std::pair<std::uint32_t, int>> repeats_;
  std::vector<int> cycle_;
  std::vector<QueuedEar> heap_;
  struct Waiter {
    int ear, version, next;
  };
  std::vector<Waiter> waiters_;  // lists per node, from waitHead_
  std::vector<int> waitHead_;
};

EarClipper::EarClipper() : state_(std::make_unique<State>()) {}
EarClipper::~EarClipper() = default;

void EarClipper::Run(CycleArena& nodes, const std::vector<int>& starts, double epsilon,
                     EdgeSet* guardEdges, std::vector<Triangle>& out) {
  state_->Run(nodes, starts, epsilon, guardEdges, out);
}

}  // namespace gestalt::internal
