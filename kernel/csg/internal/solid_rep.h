// What a Solid holds (kernel/csg/README.md, "Two engines"): one primary representation and the
// others derived from it on first use, each at most once.
//  - kMesh: a checked input mesh (valid solid, exact in doubles). The fast engine takes it as
//    it is; the exact representation is made from it when an exact boolean needs it.
//  - kFast: a result of the fast engine: closed and 2-manifold by indices, its constructed
//    vertices rounded. ToMesh is its repaired copy (RepairRounding around the constructed
//    vertices); the exact representation is made from that.
//  - kExact: a result of the exact engine (CGAL Epeck); ToMesh rounds it once, the fast
//    engine takes that rounding.
// `exactFrom`, when set, makes the exact representation without leaving exact arithmetic
// (a transform of a solid whose exact form exists or can be made, a join of such solids).
// Internal to kernel/csg: no CGAL here.
#pragma once

#include <functional>
#include <memory>
#include <mutex>

#include "kernel/core/bbox.h"
#include "kernel/csg/fast/fast_boolean.h"

namespace gestalt::internal {

struct ExactSolid;

struct SolidRep {
  enum class Source { kMesh, kFast, kExact };
  Source source = Source::kMesh;
  BBox bounds;
  FastMesh fast;                      // kMesh, kFast: primary; kExact: derived (Fast)
  std::shared_ptr<const ExactSolid> exact;  // kExact: primary; else derived (Exact)
  std::function<std::shared_ptr<const ExactSolid>()> exactFrom;

  mutable std::once_flag fastOnce, exactOnce, meshOnce;
  mutable FastMesh fastDerived;
  mutable std::shared_ptr<const ExactSolid> exactDerived;
  mutable Mesh repaired;        // kFast: ToMesh
};

}  // namespace gestalt::internal
