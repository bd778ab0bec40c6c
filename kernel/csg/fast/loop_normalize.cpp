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

// Appends `loop` cut at each vertex met a second time (the part since its first visit is a
// closed loop of its own).
void AddCutAtRepeats(const std::vector<std::uint32_t>& loop, NormalizedLoops& out,
                     std::vector<std::uint32_t>& stack,
                     std::unordered_map<std::uint32_t, std::size_t>& onStack) {
  auto add = [&](const std::uint32_t* first, std::size_t count) {
    if (count < 3) return;
    const std::size_t begin = out.indices.size();
    out.indices.insert(out.indices.end(), first, first + count);
    out.ranges.push_back({begin, out.indices.size()});
  };
  stack.clear();
  onStack.clear();
  for (const std::uint32_t idx : loop) {
    const auto it = onStack.find(idx);
    if (it == onStack.end()) {
      onStack.emplace(idx, stack.size());
      stack.push_back(idx);
      continue;
    }
    const std::size_t k = it->second;
    add(stack.data() + k, stack.size() - k);
    for (std::size_t i = k + 1; i < stack.size(); ++i) onStack.erase(stack[i]);
    stack.resize(k + 1);
  }
  add(stack.data(), stack.size());
}

}  // namespace

void NormalizeLoops(std::span<const std::vector<std::uint32_t>> loops, NormalizedLoops& out) {
  out.indices.clear();
  out.ranges.clear();
  // Edge records of all loops, repeats a, a merged.
  std::vector<std::uint32_t> tail;
  std::vector<int> succ;
  std::vector<std::size_t> loopStart;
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
  std::vector<std::uint32_t> sorted = tail;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) {
    for (std::size_t l = 0; l + 1 < loopStart.size(); ++l) {
      if (loopStart[l + 1] - loopStart[l] < 3) continue;
      const std::size_t begin = out.indices.size();
      out.indices.insert(out.indices.end(), tail.begin() + loopStart[l], tail.begin() + loopStart[l + 1]);
      out.ranges.push_back({begin, out.indices.size()});
    }
    return;
  }
  std::vector<std::uint32_t> head(edgeCount);
  std::vector<int> pred(edgeCount);
  for (int e = 0; e < edgeCount; ++e) {
    head[e] = tail[succ[e]];
    pred[succ[e]] = e;
  }
  std::vector<char> alive(edgeCount, 1);
  std::unordered_map<std::uint64_t, int> byKey;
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
  std::vector<char> walked(edgeCount, 0);
  std::vector<std::uint32_t> loop, stack;
  std::unordered_map<std::uint32_t, std::size_t> onStack;
  for (int e = 0; e < edgeCount; ++e) {
    if (!alive[e] || walked[e]) continue;
    loop.clear();
    for (int f = e; !walked[f]; f = succ[f]) {
      walked[f] = 1;
      loop.push_back(tail[f]);
    }
    AddCutAtRepeats(loop, out, stack, onStack);
  }
}

}  // namespace gestalt::internal
