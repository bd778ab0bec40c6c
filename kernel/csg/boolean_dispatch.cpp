// Union, Intersection, Difference: the trivial cases (an empty operand, disjoint boxes, a solid
// with itself), then the engine the options name. The fast engine hands an operation to the
// exact one where its decisions do not close up (fast_boolean.h); FastEngineFallbacks counts it.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "kernel/csg/fast/coplanar_simplify.h"
#include "kernel/csg/fast/fast_boolean.h"
#include "kernel/csg/fast/fast_repair.h"
#include "kernel/csg/internal/canonical_order.h"
#include "kernel/csg/internal/exact_boolean.h"
#include "kernel/csg/internal/solid_rep.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/internal/rounding_repair.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

std::atomic<std::size_t> gFallbacks{0};

// Fewer triangles: the vertices the boolean left inside plane regions or on straight edges
// between two (coplanar_simplify.h; no vertex moves). Its collapses keep each region's triangles
// unflipped but can, where rounding left a region a few ulps from planar, fold a triangle into a
// near neighbour: the changed triangles are tested exactly, and where one is bad the
// simplification is redone keeping every vertex in reach of the bad triangles (twice; then the
// result stays unsimplified).
void SimplifyChecked(internal::FastMesh& r) {
  const double epsilon = kFastBooleanRelativeEpsilon * internal::LargestCoordinate(r.mesh);
  std::vector<char> keep;
  for (int attempt = 0; attempt < 3; ++attempt) {
    internal::FastMesh simplified = r;
    const internal::CoplanarSimplifyReport report = internal::SimplifyCoplanar(simplified.mesh, simplified.planes, epsilon, keep);
    const std::vector<std::uint32_t> bad =
        report.changed.empty() ? std::vector<std::uint32_t>{} : internal::BadTriangles(simplified.mesh, report.changed);
    if (bad.empty()) {
      r = std::move(simplified);
      return;
    }
    std::vector<BBox> reach(std::min<std::size_t>(bad.size(), 64));  // one box per bad triangle (a few)
    for (std::size_t i = 0; i < bad.size(); ++i)
      for (std::uint32_t v : simplified.mesh.triangles[bad[i]]) reach[i % reach.size()].Add(simplified.mesh.positions[v]);
    keep.resize(r.mesh.positions.size(), 0);
    for (std::size_t v = 0; v < r.mesh.positions.size(); ++v)
      for (const BBox& box : reach)
        if (box.Contains(r.mesh.positions[v])) keep[v] = 1;
  }
}

Solid Compute(internal::BooleanOp op, const Solid& a, const Solid& b, const BooleanOptions& options) {
  if (options.engine == BooleanEngine::kExact) return internal::ExactBoolean(op, a, b);
  internal::FastBooleanStats stats;
  std::optional<internal::FastMesh> r = internal::FastBoolean(op, a.Fast(), b.Fast(), &stats);
  std::string why = stats.failure ? stats.failure : "";
  if (!r || !internal::RepairFast(*r, &why)) {
    ++gFallbacks;
    if (std::getenv("GESTALT_FAST_DEBUG")) std::fprintf(stderr, "gestalt: fast boolean handed to the exact engine: %s\n", why.c_str());
    return internal::ExactBoolean(op, a, b);
  }
  if (r->mesh.triangles.empty()) return {};
  SimplifyChecked(*r);
  r->constructed.assign(r->mesh.positions.size(), 0);
  const std::vector<std::uint32_t> from = internal::CanonicalizeOrder(r->mesh, nullptr);
  std::vector<std::uint32_t> planes(from.size());
  for (std::size_t t = 0; t < from.size(); ++t) planes[t] = r->planes[from[t]];
  r->planes = std::move(planes);
  // The exact form of a fast result is the exact engine's result of the operands' exact forms,
  // made only if asked for (an exact boolean later, or a fallback): a chain never hands rounded
  // intermediates to the exact engine.
  auto rep = std::make_shared<internal::SolidRep>();
  rep->source = internal::SolidRep::Source::kFast;
  rep->bounds = r->mesh.Bounds();
  rep->fast = std::move(*r);
  rep->exactFrom = [op, a, b] { return internal::ExactBoolean(op, a, b).Exact(); };
  return Solid::FromRep(std::move(rep));
}

}  // namespace

std::size_t FastEngineFallbacks() { return gFallbacks.load(); }

Solid Union(const Solid& a, const Solid& b, const BooleanOptions& options) {
  if (a.Empty()) return b;
  if (b.Empty()) return a;
  if (a.SameAs(b)) return a;
  if (!a.Bounds().Overlaps(b.Bounds())) {
    const std::array<Solid, 2> both = {a, b};
    return JoinDisjoint(both);
  }
  return Compute(internal::BooleanOp::kUnion, a, b, options);
}

Solid Intersection(const Solid& a, const Solid& b, const BooleanOptions& options) {
  if (a.Empty() || b.Empty() || !a.Bounds().Overlaps(b.Bounds())) return {};
  if (a.SameAs(b)) return a;
  return Compute(internal::BooleanOp::kIntersection, a, b, options);
}

Solid Difference(const Solid& a, const Solid& b, const BooleanOptions& options) {
  if (a.Empty() || b.Empty() || !a.Bounds().Overlaps(b.Bounds())) return a;
  if (a.SameAs(b)) return {};
  return Compute(internal::BooleanOp::kDifference, a, b, options);
}

}  // namespace gestalt
