// Ear clipping of polygon cycles (polygon_cycles.h) for the polygon triangulation
// (polygon_triangulation.h); the algorithm note is in ear_clip.cpp. Internal to
// kernel/csg/fast.
#pragma once

#include <memory>
#include <vector>

#include "kernel/csg/fast/polygon_cycles.h"

namespace gestalt::internal {

// Keeps its buffers between runs (one per thread saves the allocations of small calls).
class EarClipper {
 public:
  EarClipper();
  ~EarClipper();
  EarClipper(const EarClipper&) = delete;
  EarClipper& operator=(const EarClipper&) = delete;

  // Cuts the cycles listed in `starts` into triangles appended to `out`, best ear first.
  // `guardEdges`: every edge so far (loop edges, bridges), checked before each new edge is
  // made and extended with it; null when no vertex index repeats (no check is needed). Nodes
  // may be added to `nodes` (cycles split along a chord). Consumes the cycles.
  void Run(CycleArena& nodes, const std::vector<int>& starts, double epsilon, EdgeSet* guardEdges,
           std::vector<Triangle>& out);

 private:
  class State;
  std::unique_ptr<State> state_;
};

}  // namespace gestalt::internal
