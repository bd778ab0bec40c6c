// Bounded-error Hausdorff distance between triangle meshes: the refinement.
//
// Algorithm (a branch-and-bound over the triangles of A, in the spirit of Tang, Lee and Kim,
// "Interactive Hausdorff distance computation for general polygonal models", SIGGRAPH 2009):
//   h(A, B) = max_{p in A} d(p, B),  d(p, B) = min_{t in B} d(p, t).
// * Lower bound: every sample point p (the vertices of A, the centroids of its triangles,
//   then the midpoints made by refinement) has d(p, B) computed through a bounding-volume
//   hierarchy of B (internal/triangle_bvh.h); the largest is L, attained at that point.
// * Upper bound U(T) of a sub-triangle T of A from its corners' distances and closest
//   triangles (internal/hausdorff_cells.cpp): convexity of the distance to one triangle of
//   B, per piece of T when its corners see different triangles, and the Lipschitz bound.
// * A max-heap orders the sub-triangles by U. While the largest U exceeds L + tol, the top
//   ones are split into four at their edge midpoints (the three midpoints become samples
//   and may raise L). Sub-triangles whose U <= L + tol are dropped from the heap; their
//   largest U is kept, and since L never decreases they stay within tol of the final L.
//   At the end upper = max(dropped U, heap top U, L): every point of A lies in some leaf.
// * The heap is processed in batches of its top sub-triangles, split in parallel (TBB);
//   the batch order is the heap order, so the result does not depend on the thread count.
// * Symmetric: both one-sided problems share the lower bound (a triangle of B need not be
//   refined below max(L_AB, L_BA) + tol), and the result is the larger of each bound.
// * Rounding: midpoints and distances are rounded (a computed midpoint is off its edge by
//   an ulp, a computed distance off by a few). Both bounds get an allowance of
//   eps::kHausdorffRoundoff times the largest coordinate, far above those errors (and above ~60
//   levels of midpoint rounding), so lower <= exact <= upper holds for the mesh as given.
#include "kernel/mesh/hausdorff.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/hausdorff_cells.h"
#include "kernel/mesh/internal/triangle_bvh.h"

namespace gestalt {
namespace {

// Coordinates beyond this would overflow squared distances; refused.
constexpr double kMaxCoordinate = 1e150;
// Sub-triangles split per parallel batch: large enough to amortize the task overhead, small
// enough that the heap order (largest bound first) is kept nearly exactly.
constexpr std::size_t kBatch = 4096;

// ---- one direction: refine the triangles of `from` against `to` ----------------------------

using internal::HausdorffCell;
using internal::CellBounds;
using internal::ClosestHit;
using internal::DistanceSample;
using internal::TriangleBvh;

// The refinement tolerance and the rounding allowance for meshes a and b.
struct Accuracy {
  double tol = 0.0;        // refine until upper - lower <= tol (before the allowance) ...
  double distanceRel = 0.0;  // ... or <= 2 distanceRel lower (HausdorffOptions)
  double allowance = 0.0;  // subtracted from lower and added to upper for rounding
  // The refinement tolerance at lower bound l: with the allowance a on both ends, the result's
  // upper - lower is (U + a) - (l - a) <= 2 r (l - a) when U - l <= 2 r l - 2 a (1 + r).
  double Tol(double l) const { return std::max(tol, 2.0 * distanceRel * l - 2.0 * allowance * (1.0 + distanceRel)); }
};

class Direction {
 public:
  // The sample pass: distances of the used vertices of `from` and of its triangles' centroids.
  // The centroid's closest triangle is the natural candidate for the single-triangle bound
  // when the corners' closest ones are ties on shared edges (identical or coincident meshes).
  Direction(const Mesh& from, const TriangleBvh& to) : from_(from), to_(to), bounds_(to) {
    const std::size_t nv = from.positions.size(), nf = from.triangles.size();
    std::vector<char> used(nv, 0);
    for (const Triangle& t : from.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
    samples_.resize(nv + nf);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      ClosestHit previous;
      bool havePrevious = false;
      for (std::size_t v = r.begin(); v != r.end(); ++v) {
        DistanceSample& s = samples_[v];
        s.p = from.positions[v];
        if (!used[v]) continue;
        // Neighbouring vertex indices are usually near in space: the last answer is a hint.
        const ClosestHit hint = havePrevious ? ClosestHit{to_.SquaredDistance(s.p, previous.tri), previous.tri} : ClosestHit{};
        previous = to_.Closest(s.p, hint);
        havePrevious = true;
        s.d2 = previous.d2;
        s.tri = previous.tri;
      }
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t f = r.begin(); f != r.end(); ++f) {
        const Triangle& t = from.triangles[f];
        DistanceSample& c = samples_[nv + f];
        c.p = (samples_[t[0]].p + samples_[t[1]].p + samples_[t[2]].p) / 3.0;
        const ClosestHit hit = to_.Closest(c.p, to_.Hint(c.p, samples_[t[0]].tri, samples_[t[1]].tri));
        c.d2 = hit.d2;
        c.tri = hit.tri;
      }
    });
    for (std::size_t v = 0; v < nv; ++v) {
      if (used[v]) NoteSample(static_cast<std::uint32_t>(v));
    }
    for (std::size_t f = 0; f < nf; ++f) NoteSample(static_cast<std::uint32_t>(nv + f));
  }

  double Lower() const { return std::sqrt(std::max(lowerD2_, 0.0)); }
  const Vec3& From() const { return samples_[lowerSample_].p; }
  // The proven bound so far (without the rounding allowance).
  double Upper() const { return std::max({settled_, heap_.empty() ? 0.0 : heap_.front().upper, Lower()}); }
  bool Converged() const { return converged_; }
  std::size_t Refinements() const { return refinements_; }

  // Refines until every cell is within acc.Tol(L) of L = max(Lower(), floor), or `budget`
  // (sub-triangles still allowed) runs out.
  void Refine(double floor, const Accuracy& acc, std::size_t& budget) {
    const auto threshold_of = [&] {
      const double l = std::max(Lower(), floor);
      return l + acc.Tol(l);
    };
    MakeRoots(threshold_of());
    std::vector<HausdorffCell> batch;
    std::vector<HausdorffCell> children;
    for (;;) {
      double threshold = threshold_of();
      if (heap_.empty()) break;
      if (heap_.front().upper <= threshold) {  // the largest is settled, so all are
        settled_ = std::max(settled_, heap_.front().upper);
        heap_.clear();
        break;
      }
      batch.clear();
      while (!heap_.empty() && batch.size() < kBatch && heap_.front().upper > threshold && budget >= 4) {
        std::pop_heap(heap_.begin(), heap_.end());
        batch.push_back(heap_.back());
        heap_.pop_back();
        budget -= 4;
      }
      if (batch.empty()) break;  // work limit
      const std::size_t base = samples_.size();
      samples_.resize(base + 3 * batch.size());
      children.resize(4 * batch.size());
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, batch.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) Split(batch[i], base + 3 * i, threshold, &children[4 * i]);
      });
      refinements_ += children.size();
      for (std::size_t s = base; s < samples_.size(); ++s) NoteSample(static_cast<std::uint32_t>(s));
      threshold = threshold_of();
      for (const HausdorffCell& c : children) {
        if (c.upper <= threshold) {
          settled_ = std::max(settled_, c.upper);
        } else {
          heap_.push_back(c);
          std::push_heap(heap_.begin(), heap_.end());
        }
      }
    }
    converged_ = heap_.empty();
  }

 private:
  void NoteSample(std::uint32_t s) {
    if (samples_[s].d2 > lowerD2_) {
      lowerD2_ = samples_[s].d2;
      lowerSample_ = s;
    }
  }

  // The root cells (A's triangles), once, when the first target is known.
  void MakeRoots(double target) {
    if (rootsMade_) return;
    rootsMade_ = true;
    const std::size_t nv = from_.positions.size(), nf = from_.triangles.size();
    heap_.resize(nf);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t f = r.begin(); f != r.end(); ++f) {
        const Triangle& t = from_.triangles[f];
        heap_[f] = bounds_.Make(samples_, t[0], t[1], t[2], samples_[nv + f].tri, target);
      }
    });
    std::make_heap(heap_.begin(), heap_.end());
  }

  // Splits `cell` into four at its edge midpoints, written to samples [base, base + 3) and
  // out[0..3]. Runs concurrently for distinct cells: touches only its own slots.
  void Split(const HausdorffCell& cell, std::size_t base, double target, HausdorffCell* out) {
    const std::uint32_t c0 = cell.corner[0], c1 = cell.corner[1], c2 = cell.corner[2];
    const std::uint32_t edges[3][2] = {{c0, c1}, {c1, c2}, {c2, c0}};
    for (int e = 0; e < 3; ++e) {
      const DistanceSample& a = samples_[edges[e][0]];
      const DistanceSample& b = samples_[edges[e][1]];
      DistanceSample& m = samples_[base + e];
      m.p = 0.5 * (a.p + b.p);
      const ClosestHit hit = to_.Closest(m.p, to_.Hint(m.p, a.tri, b.tri));
      m.d2 = hit.d2;
      m.tri = hit.tri;
    }
    const auto m01 = static_cast<std::uint32_t>(base), m12 = m01 + 1, m20 = m01 + 2;
    out[0] = bounds_.Make(samples_, c0, m01, m20, cell.best, target);
    out[1] = bounds_.Make(samples_, m01, c1, m12, cell.best, target);
    out[2] = bounds_.Make(samples_, m20, m12, c2, cell.best, target);
    out[3] = bounds_.Make(samples_, m01, m12, m20, cell.best, target);
  }

  const Mesh& from_;
  const TriangleBvh& to_;
  CellBounds bounds_;
  std::vector<DistanceSample> samples_;
  std::vector<HausdorffCell> heap_;          // std::make_heap order: largest upper bound first
  double settled_ = 0.0;            // largest bound of the cells dropped as settled
  double lowerD2_ = -1.0;           // below any distance, so the first sample is `from`
  std::uint32_t lowerSample_ = 0;
  std::size_t refinements_ = 0;
  bool rootsMade_ = false;
  bool converged_ = true;
};

// ---- input checks and tolerances -----------------------------------------------------------

void CheckMesh(const Mesh& mesh, const char* where, const char* which) {
  const std::string name = std::string(where) + ": mesh '" + which + "'";
  mesh.CheckIndices(name.c_str());
  if (mesh.Empty()) throw InvalidInput(name + " has no triangles");
  for (const Triangle& t : mesh.triangles) {
    for (std::uint32_t v : t) {
      if (!(mesh.positions[v].cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
        throw InvalidInput(name + ": vertex " + std::to_string(v) + " has a coordinate beyond 1e150 (squared distances would overflow)");
      }
    }
  }
}

void CheckOptions(const HausdorffOptions& o, const char* where) {
  if (!std::isfinite(o.relativeError) || o.relativeError < 0.0) {
    throw InvalidInput(std::string(where) + ": relativeError must be finite and >= 0, got " + std::to_string(o.relativeError));
  }
  if (!std::isfinite(o.absoluteError) || o.absoluteError < 0.0) {
    throw InvalidInput(std::string(where) + ": absoluteError must be finite and >= 0, got " + std::to_string(o.absoluteError));
  }
  if (!(o.distanceRelativeError >= 0.0 && o.distanceRelativeError < 1.0)) {
    throw InvalidInput(std::string(where) + ": distanceRelativeError must be in [0, 1), got " +
                       std::to_string(o.distanceRelativeError));
  }
}

Accuracy MakeAccuracy(const Mesh& a, const Mesh& b, const HausdorffOptions& o) {
  BBox box = a.Bounds();
  box.Add(b.Bounds());
  const double magnitude = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  Accuracy acc;
  acc.allowance = eps::kHausdorffRoundoff * std::max(magnitude, box.Diagonal());
  const double requested = std::max({o.absoluteError, o.relativeError * box.Diagonal(), 4.0 * acc.allowance});
  acc.tol = requested - 2.0 * acc.allowance;  // the allowance widens both ends
  acc.distanceRel = o.distanceRelativeError;
  return acc;
}

HausdorffResult Finish(const Direction& d, double allowance) {
  HausdorffResult r;
  r.lower = std::max(d.Lower() - allowance, 0.0);
  r.upper = d.Upper() + allowance;
  r.from = d.From();
  r.converged = d.Converged();
  r.refinements = d.Refinements();
  return r;
}

}  // namespace

HausdorffResult OneSidedHausdorff(const Mesh& from, const Mesh& to, const HausdorffOptions& options) {
  CheckMesh(from, "OneSidedHausdorff", "from");
  CheckMesh(to, "OneSidedHausdorff", "to");
  CheckOptions(options, "OneSidedHausdorff");
  const Accuracy acc = MakeAccuracy(from, to, options);
  const TriangleBvh tree(to);
  Direction dir(from, tree);
  std::size_t budget = options.maxRefinements;
  dir.Refine(0.0, acc, budget);
  return Finish(dir, acc.allowance);
}

HausdorffResult SymmetricHausdorff(const Mesh& a, const Mesh& b, const HausdorffOptions& options) {
  CheckMesh(a, "SymmetricHausdorff", "a");
  CheckMesh(b, "SymmetricHausdorff", "b");
  CheckOptions(options, "SymmetricHausdorff");
  const Accuracy acc = MakeAccuracy(a, b, options);
  std::optional<TriangleBvh> treeA, treeB;
  tbb::parallel_invoke([&] { treeA.emplace(a); }, [&] { treeB.emplace(b); });
  Direction ab(a, *treeB);
  Direction ba(b, *treeA);
  // Each direction needs refining only down to the larger of the two lower bounds.
  std::size_t budget = options.maxRefinements;
  ab.Refine(ba.Lower(), acc, budget);
  ba.Refine(ab.Lower(), acc, budget);
  const HausdorffResult rab = Finish(ab, acc.allowance), rba = Finish(ba, acc.allowance);
  HausdorffResult r = rab.lower >= rba.lower ? rab : rba;
  r.upper = std::max(rab.upper, rba.upper);
  r.converged = rab.converged && rba.converged;
  r.refinements = rab.refinements + rba.refinements;
  return r;
}

std::vector<double> PointDistances(const std::vector<Vec3>& points, const Mesh& to) {
  CheckMesh(to, "PointDistances", "to");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite() || !(points[i].cwiseAbs().maxCoeff() <= kMaxCoordinate)) {
      throw InvalidInput("PointDistances: point " + std::to_string(i) + " is not finite or beyond 1e150");
    }
  }
  const TriangleBvh tree(to);
  std::vector<double> out(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
    ClosestHit previous;
    bool havePrevious = false;
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const ClosestHit hint = havePrevious ? ClosestHit{tree.SquaredDistance(points[i], previous.tri), previous.tri} : ClosestHit{};
      previous = tree.Closest(points[i], hint);
      havePrevious = true;
      out[i] = std::sqrt(previous.d2);
    }
  });
  return out;
}

}  // namespace gestalt
