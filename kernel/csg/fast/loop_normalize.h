// The combinatorial clean-up of polygon loops before triangulation (polygon_triangulation.h):
// the loops rewritten, with the same boundary chain, into loops that are simple by index.
// Internal to kernel/csg/fast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace gestalt::internal {

struct NormalizedLoops {
  std::vector<std::uint32_t> indices;                     // the loops, back to back
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // [begin, end) of each loop
};

// Rewrites `loops` (cycles of vertex indices) into `out`, keeping the chain sum of their
// directed edges up to edges that cancel: repeats a, a merge; each pair of loop edges a -> b
// and b -> a (in one loop or two: a spike, a slit, loops touching along an edge) is removed
// and the loops reconnected at a and at b; every loop passing a vertex twice is then cut there
// into two. Each resulting loop has at least 3 distinct indices; cycles of 2 vanish.
void NormalizeLoops(std::span<const std::vector<std::uint32_t>> loops, NormalizedLoops& out);

}  // namespace gestalt::internal
