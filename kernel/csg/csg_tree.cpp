// CSG tree evaluation: culling by bounding boxes, balanced parallel unions, memo and cache.
//
// Unions of many operands: the operands are sorted along a Morton (Z-order) curve of their
// box centres and reduced pairwise as a balanced binary tree, the two halves in parallel
// (tbb::parallel_invoke). Neighbours on the curve are near in space, so the partial unions
// stay compact and their boxes rarely overlap those of distant partial unions, which are then
// joined without a boolean (Union does that for disjoint boxes). A balanced tree does
// O(n log n) work in triangle terms where a left fold does O(n^2).
//
// The memo in each node is filled without holding its lock during evaluation (TBB may run
// another task on the waiting thread), so two threads may at worst evaluate a shared node
// twice, never deadlock.
#include "kernel/csg/csg_tree.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cstring>

#include "kernel/core/progress.h"

namespace gestalt {

struct CsgTree::Node {
  CsgOp op = CsgOp::kUnion;
  std::vector<CsgTree> operands;
  Solid solid;          // leaf
  Transform transform;  // leaf: worldFromSolid
  std::uint64_t hash = 0;
  BBox bounds;
  std::size_t planned = 0;
  mutable std::mutex memoMutex;
  mutable bool evaluated[2] = {false, false};  // per BooleanEngine
  mutable Solid memo[2];
};

namespace {

std::uint64_t Mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}

// The box of `b` mapped by `t`, grown by the rounding the double corners may carry.
BBox TransformBox(const BBox& b, const Transform& t) {
  if (b.Empty() || t.IsIdentity()) return b;
  BBox out;
  for (int i = 0; i < 8; ++i)
    out.Add(t.Point(Vec3(i & 1 ? b.max.x() : b.min.x(), i & 2 ? b.max.y() : b.min.y(), i & 4 ? b.max.z() : b.min.z())));
  const double scale = out.max.cwiseAbs().maxCoeff() + out.min.cwiseAbs().maxCoeff() + b.Diagonal();
  const Vec3 margin = Vec3::Constant(64.0 * DBL_EPSILON * scale);
  out.min -= margin;
  out.max += margin;
  return out;
}

BBox Intersect(const BBox& a, const BBox& b) {
  BBox r;
  r.min = a.min.cwiseMax(b.min);
  r.max = a.max.cwiseMin(b.max);
  return r;
}

// Serializes the user's progress callback across threads.
class ProgressCounter {
 public:
  ProgressCounter(const CsgProgress& callback, std::size_t total) : callback_(callback), total_(total), stage_("csg", total) {}
  void Step(std::size_t n = 1) {
    stage_.Advance(n);  // checkpoints (kernel/core/progress.h)
    if (!callback_ || n == 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += n;
    callback_(std::min(done_, total_), total_);
  }

 private:
  const CsgProgress& callback_;
  std::size_t total_;
  std::size_t done_ = 0;
  std::mutex mutex_;
  ProgressStage stage_;
};

std::uint32_t Spread(std::uint32_t x) {  // 10 bits -> every third bit
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

Solid Reduce(std::vector<Solid>& s, std::size_t lo, std::size_t hi, const CsgEvaluateOptions& o, ProgressCounter& progress) {
  if (hi - lo == 1) return s[lo];
  const std::size_t mid = lo + (hi - lo) / 2;
  Solid left, right;
  if (o.parallel && hi - lo > 2) {
    tbb::parallel_invoke([&] { left = Reduce(s, lo, mid, o, progress); }, [&] { right = Reduce(s, mid, hi, o, progress); });
  } else {
    left = Reduce(s, lo, mid, o, progress);
    right = Reduce(s, mid, hi, o, progress);
  }
  Solid u = Union(left, right, {o.engine});
  progress.Step();
  return u;
}

Solid UnionWith(std::vector<Solid> solids, const CsgEvaluateOptions& o, ProgressCounter& progress) {
  const std::size_t n = solids.size();
  std::erase_if(solids, [](const Solid& s) { return s.Empty(); });
  if (solids.size() < n) progress.Step(std::min(n - 1, n - solids.size()));
  if (solids.empty()) return {};
  BBox all;
  for (const Solid& s : solids) all.Add(s.Bounds());
  const Vec3 size = all.Size().cwiseMax(Vec3::Constant(DBL_MIN));
  std::vector<std::pair<std::uint32_t, std::size_t>> keys;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const Vec3 c = (solids[i].Bounds().Center() - all.min).cwiseQuotient(size) * 1023.0;
    keys.emplace_back(Spread(std::uint32_t(c.x())) | Spread(std::uint32_t(c.y())) << 1 | Spread(std::uint32_t(c.z())) << 2, i);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Solid> sorted;
  sorted.reserve(solids.size());
  for (const auto& k : keys) sorted.push_back(solids[k.second]);
  return Reduce(sorted, 0, sorted.size(), o, progress);
}

}  // namespace

// ---- CsgCache ----------------------------------------------------------------------------
bool CsgCache::Find(std::uint64_t hash, Solid& out) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = map_.find(hash);
  if (it == map_.end()) return false;
  out = it->second;
  return true;
}
void CsgCache::Insert(std::uint64_t hash, const Solid& solid) {
  std::lock_guard<std::mutex> lock(mutex_);
  map_.emplace(hash, solid);
}
std::size_t CsgCache::Size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return map_.size();
}
void CsgCache::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  map_.clear();
}

// ---- Construction ------------------------------------------------------------------------
CsgTree::CsgTree() : node_(std::make_shared<Node>()) {}

CsgTree CsgTree::Leaf(Solid solid, const Transform& worldFromSolid) {
  auto n = std::make_shared<Node>();
  n->op = CsgOp::kLeaf;
  n->transform = worldFromSolid;
  n->bounds = TransformBox(solid.Bounds(), worldFromSolid);
  std::uint64_t h = Mix(0x1eaf, solid.Hash());
  const Mat4& m = worldFromSolid.Matrix();
  for (int i = 0; i < 16; ++i) {
    const double v = m.data()[i] + 0.0;
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = Mix(h, bits);
  }
  n->hash = h;
  n->solid = std::move(solid);
  return CsgTree(std::move(n));
}

CsgTree CsgTree::Union(std::vector<CsgTree> operands) {
  if (operands.empty()) return CsgTree();
  if (operands.size() == 1) return operands.front();
  auto n = std::make_shared<Node>();
  n->op = CsgOp::kUnion;
  std::vector<std::uint64_t> hashes;
  for (const CsgTree& t : operands) {
    n->bounds.Add(t.Bounds());
    n->planned += t.PlannedOperations();
    hashes.push_back(t.Hash());
  }
  std::sort(hashes.begin(), hashes.end());
  std::uint64_t h = 0x0b10;
  for (std::uint64_t x : hashes) h = Mix(h, x);
  n->hash = h;
  n->planned += operands.size() - 1;
  n->operands = std::move(operands);
  return CsgTree(std::move(n));
}

CsgTree CsgTree::Intersection(std::vector<CsgTree> operands) {
  if (operands.empty()) return CsgTree();
  if (operands.size() == 1) return operands.front();
  auto n = std::make_shared<Node>();
  n->op = CsgOp::kIntersection;
  std::vector<std::uint64_t> hashes;
  n->bounds = operands.front().Bounds();
  for (const CsgTree& t : operands) {
    n->bounds = Intersect(n->bounds, t.Bounds());
    n->planned += t.PlannedOperations();
    hashes.push_back(t.Hash());
  }
  std::sort(hashes.begin(), hashes.end());
  std::uint64_t h = 0x1a7e;
  for (std::uint64_t x : hashes) h = Mix(h, x);
  n->hash = h;
  n->planned += operands.size() - 1;
  n->operands = std::move(operands);
  return CsgTree(std::move(n));
}

CsgTree CsgTree::Difference(CsgTree base, std::vector<CsgTree> subtracted) {
  if (subtracted.empty()) return base;
  auto n = std::make_shared<Node>();
  n->op = CsgOp::kDifference;
  n->bounds = base.Bounds();
  n->planned = base.PlannedOperations() + subtracted.size();
  std::vector<std::uint64_t> hashes;
  for (const CsgTree& t : subtracted) {
    n->planned += t.PlannedOperations();
    hashes.push_back(t.Hash());
  }
  std::sort(hashes.begin(), hashes.end());
  std::uint64_t h = Mix(0xd1ff, base.Hash());
  for (std::uint64_t x : hashes) h = Mix(h, x);
  n->hash = h;
  n->operands.reserve(subtracted.size() + 1);
  n->operands.push_back(std::move(base));
  for (CsgTree& t : subtracted) n->operands.push_back(std::move(t));
  return CsgTree(std::move(n));
}

CsgTree CsgTree::Transformed(const Transform& t) const {
  if (t.IsIdentity()) return *this;
  switch (node_->op) {
    case CsgOp::kLeaf: return Leaf(node_->solid, t * node_->transform);
    case CsgOp::kUnion:
    case CsgOp::kIntersection:
    case CsgOp::kDifference: {
      if (node_->operands.empty()) return *this;
      std::vector<CsgTree> ops;
      for (const CsgTree& o : node_->operands) ops.push_back(o.Transformed(t));
      if (node_->op == CsgOp::kUnion) return Union(std::move(ops));
      if (node_->op == CsgOp::kIntersection) return Intersection(std::move(ops));
      CsgTree base = ops.front();
      ops.erase(ops.begin());
      return Difference(std::move(base), std::move(ops));
    }
  }
  return *this;
}

CsgOp CsgTree::Op() const { return node_->op; }
const std::vector<CsgTree>& CsgTree::Operands() const { return node_->operands; }
std::uint64_t CsgTree::Hash() const { return node_->hash; }
BBox CsgTree::Bounds() const { return node_->bounds; }
std::size_t CsgTree::PlannedOperations() const { return node_->planned; }

// ---- Evaluation --------------------------------------------------------------------------
class CsgEvaluator {
 public:
  CsgEvaluator(const CsgEvaluateOptions& o, std::size_t total) : options_(o), progress_(o.progress, total) {}

  Solid Evaluate(const CsgTree& tree) {
    const CsgTree::Node& n = *tree.node_;
    const int engine = options_.engine == BooleanEngine::kExact ? 1 : 0;
    {
      std::lock_guard<std::mutex> lock(n.memoMutex);
      if (n.evaluated[engine]) {
        progress_.Step(n.planned);
        return n.memo[engine];
      }
    }
    Solid result;
    const std::uint64_t key = Mix(n.hash, 0xe9 + engine);
    if (options_.cache && options_.cache->Find(key, result)) {
      progress_.Step(n.planned);
    } else {
      result = Compute(n);
      if (options_.cache) options_.cache->Insert(key, result);
    }
    std::lock_guard<std::mutex> lock(n.memoMutex);
    n.memo[engine] = result;
    n.evaluated[engine] = true;
    return result;
  }

 private:
  std::vector<Solid> EvaluateAll(const std::vector<CsgTree>& trees) {
    std::vector<Solid> out(trees.size());
    if (options_.parallel && trees.size() > 1) {
      tbb::parallel_for(std::size_t{0}, trees.size(), [&](std::size_t i) { out[i] = Evaluate(trees[i]); });
    } else {
      for (std::size_t i = 0; i < trees.size(); ++i) out[i] = Evaluate(trees[i]);
    }
    return out;
  }

  Solid Compute(const CsgTree::Node& n) {
    switch (n.op) {
      case CsgOp::kLeaf: return n.solid.Transformed(n.transform);
      case CsgOp::kUnion: {
        if (n.operands.empty()) return {};
        return UnionWith(EvaluateAll(n.operands), options_, progress_);
      }
      case CsgOp::kIntersection: {
        // Disjoint boxes anywhere: empty, without evaluating anything.
        if (n.bounds.Empty()) {
          progress_.Step(n.planned);
          return {};
        }
        std::vector<Solid> s = EvaluateAll(n.operands);
        std::sort(s.begin(), s.end(), [](const Solid& a, const Solid& b) {
          return a.Bounds().Size().prod() < b.Bounds().Size().prod();
        });
        Solid r = s.front();
        for (std::size_t i = 1; i < s.size(); ++i) {
          r = r.Empty() ? r : gestalt::Intersection(r, s[i], {options_.engine});
          progress_.Step();
        }
        return r;
      }
      case CsgOp::kDifference: {
        Solid base = Evaluate(n.operands.front());
        std::vector<CsgTree> hits;
        std::size_t skipped = 0;
        for (std::size_t i = 1; i < n.operands.size(); ++i) {
          const CsgTree& t = n.operands[i];
          if (!base.Empty() && base.Bounds().Overlaps(t.Bounds())) hits.push_back(t);
          else skipped += t.PlannedOperations() + 1;
        }
        progress_.Step(skipped);
        if (hits.empty()) return base;
        std::vector<Solid> cutters = EvaluateAll(hits);
        std::erase_if(cutters, [&](const Solid& c) { return c.Empty() || !c.Bounds().Overlaps(base.Bounds()); });
        // One union of the cutters (hits.size() - 1 planned steps), then one difference.
        const std::size_t n1 = hits.size();
        const std::size_t kept = cutters.size();
        Solid cutter = UnionWith(std::move(cutters), options_, progress_);
        if (kept < n1) progress_.Step(n1 - std::max<std::size_t>(kept, 1));
        Solid r = gestalt::Difference(base, cutter, {options_.engine});
        progress_.Step();
        return r;
      }
    }
    return {};
  }

  const CsgEvaluateOptions& options_;
  ProgressCounter progress_;
};

Solid CsgTree::Evaluate(const CsgEvaluateOptions& options) const {
  CsgEvaluator e(options, node_->planned);
  return e.Evaluate(*this);
}

Solid UnionAll(std::vector<Solid> solids, const CsgEvaluateOptions& options) {
  ProgressCounter progress(options.progress, solids.empty() ? 0 : solids.size() - 1);
  return UnionWith(std::move(solids), options, progress);
}

}  // namespace gestalt
