// The combinatorial clean-up of polygon loops before triangulation (polygon_triangulation.h):
// the loops rewritten, with the same boundary chain, into loops that are simple by index.
// Internal to kernel/csg/fast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gestalt::internal {

struct NormalizedLoops {
  std::vector<std::uint32_t> indices;                       // the loops, back to back
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // [begin, end) of each loop
  bool repeats = false;  // some vertex index occurred twice in the input loops
};

// Rewrites `loops` (cycles of vertex indices) into `out`, keeping the chain sum of their
// directed edges up to edges that cancel: repeats a, a merge; each pair of loop edges a -> b
// and b -> a (in one loop or two: a spike, a slit, loops touching along an edge) is removed
// and the loops reconnected at a and at b; every loop passing a vertex twice is then cut there
// into two. Each resulting loop has at least 3 distinct indices; cycles of 2 vanish.
// Keeps its buffers between calls.
class LoopNormalizer {
 public:
  void Run(std::span<const std::vector<std::uint32_t>> loops, NormalizedLoops& out);

 private:
  void AddCutAtRepeats(NormalizedLoops& out);

  std::vector<std::uint32_t> tail_, head_, sorted_, loop_, stack_;
  std::vector<int> succ_, pred_;
  std::vector<std::size_t> loopStart_;
  std::vector<char> alive_, walked_;
  std::unordered_map<std::uint64_t, int> byKey_;
  std::unordered_map<std::uint32_t, std::size_t> onStack_;
};

}  // namespace gestalt::internal
