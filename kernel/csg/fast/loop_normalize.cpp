// Loop normalization (loop_normalize.h). Each loop edge is a record with a tail, a head and a
// successor; a loop is a cycle of successors. Cancelling a -> b (e1) against b -> a (e2)
// relinks their neighbours at each end: pred(e1) -> succ(e2) at a, pred(e2) -> succ(e1) at b
// (when e1 and e2 follow each other, a spike, only the outer two are joined; a 2-cycle just
// vanishes). Heads and tails agree after every relink, so the records still form closed
// loops with the same chain minus the pair. Cutting a loop at a repeated vertex keeps every
// edge. Without a repeated index anywhere neither applies and the loops pass through.
#include "kernel/csg/fast/loop_normalize.h"

#include <algorithm>
#include <unordered_map>

namespace gestalt::internal {
namespace {

std::uint64_t Key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

}  // namespace

// Appends loop_ cut at each vertex met a second time (the part since its first visit is a
// closed loop of its own).
void LoopNormalizer::AddCutAtRepeats(NormalizedLoops& out) {
  auto add = [&](const std::uint32_t* first, std::size_t count) {
    if (count < 3) return;
    const std::size_t begin = out.indices.size();
    out.indices.insert(out.indices.end(), first, first + count);
    out.ranges.push_back({begin, out.indices.size()});
  };
  stack_.clear();
  onStack_.clear();
  for (const std::uint32_t idx : loop_) {
    const auto it = onStack_.find(idx);
    if (it == onStack_.end()) {
      onStack_.emplace(idx, stack_.size());
      stack_.push_back(idx);
      continue;
    }
    const std::size_t k = it->second;
    add(stack_.data() + k, stack_.size() - k);
    for (std::size_t i = k + 1; i < stack_.size(); ++i) onStack_.erase(stack_[i]);
    stack_.resize(k + 1);
  }
  add(stack_.data(), stack_.size());
}

void LoopNormalizer::Run(std::span<const std::vector<std::uint32_t>> loops, NormalizedLoops& out) {
  out.indices.clear();
  out.ranges.clear();
  // Edge records of all loops, repeats a, a merged.
  auto& tail = tail_;
  auto& succ = succ_;
  auto& loopStart = loopStart_;
  tail.clear();
  succ.clear();
  loopStart.clear();
  for (const auto& loop : loops) {
    const std::size_t begin = tail.size();
    for (const std::uint32_t idx : loop) {
      if (tail.size() == begin || tail.back() != idx) tail.push_back(idx);
    }
    while (tail.size() > begin + 1 && tail.back() == tail[begin]) tail.pop_back();
    if (tail.size() - begin < 2) tail.resize(begin);
    for (std::size_t i = begin; i < tail.size(); ++i) {
      succ.push_back(static_cast<int>(i + 1 < tail.size() ? i + 1 : begin));
    }
    loopStart.push_back(begin);
  }
  loopStart.push_back(tail.size());
  const int edgeCount = static_cast<int>(tail.size());
  sorted_.assign(tail.begin(), tail.end());
  std::sort(sorted_.begin(), sorted_.end());
  out.repeats = std::adjacent_find(sorted_.begin(), sorted_.end()) != sorted_.end();
  if (!out.repeats) {
    for (std::size_t l = 0; l + 1 < loopStart.size(); ++l) {
      if (loopStart[l + 1] - loopStart[l] < 3) continue;
      const std::size_t begin = out.indices.size();
      out.indices.insert(out.indices.end(), tail.begin() + loopStart[l],
                         tail.begin() + loopStart[l + 1]);
      out.ranges.push_back({begin, out.indices.size()});
    }
    return;
  }
  auto& head = head_;
  auto& pred = pred_;
  head.resize(edgeCount);
  pred.resize(edgeCount);
  for (int e = 0; e < edgeCount; ++e) {
    head[e] = tail[succ[e]];
    pred[succ[e]] = e;
  }
  auto& alive = alive_;
  alive.assign(edgeCount, 1);
  auto& byKey = byKey_;
  byKey.clear();
  for (int e = 0; e < edgeCount; ++e) byKey.emplace(Key(tail[e], head[e]), e);
  auto link = [&](int a, int b) {
    succ[a] = b;
    pred[b] = a;
  };
  for (int e1 = 0; e1 < edgeCount; ++e1) {
    if (!alive[e1]) continue;
    const auto it = byKey.find(Key(head[e1], tail[e1]));
    if (it == byKey.end() || !alive[it->second]) continue;
    const int e2 = it->second;
    const int p1 = pred[e1], s1 = succ[e1], p2 = pred[e2], s2 = succ[e2];
    if (s1 == e2 && s2 == e1) {
      // a 2-cycle: nothing is left
    } else if (s1 == e2) {
      link(p1, s2);
    } else if (s2 == e1) {
      link(p2, s1);
    } else {
      link(p1, s2);
      link(p2, s1);
    }
    alive[e1] = alive[e2] = 0;
    byKey.erase(Key(tail[e1], head[e1]));
    byKey.erase(Key(tail[e2], head[e2]));
  }
  // Walk the cycles of the remaining records.
  walked_.assign(edgeCount, 0);
  for (int e = 0; e < edgeCount; ++e) {
    if (!alive[e] || walked_[e]) continue;
    loop_.clear();
    for (int f = e; !walked_[f]; f = succ[f]) {
      walked_[f] = 1;
      loop_.push_back(tail[f]);
    }
    AddCutAtRepeats(out);
  }
}

}  // namespace gestalt::internal
