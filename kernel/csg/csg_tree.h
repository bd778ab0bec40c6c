// The CSG tree: n-ary union / intersection / difference over leaves (Solids with transforms),
// lazily evaluated and cached by a structural hash (DESIGN.md, "Performance").
//
// Trees are immutable values sharing their nodes; building one costs nothing, Evaluate does
// the work once per node (memoized) and, with a CsgCache, once per structurally equal subtree
// across trees. A reader builds trees bottom-up: Leaf for each primitive, Union / Intersection
// / Difference for each group, Transformed for a matrix above a subtree.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "kernel/csg/solid.h"

namespace gestalt {

enum class CsgOp { kLeaf, kUnion, kIntersection, kDifference };

// Evaluated subtrees by structural hash; thread-safe; share one between trees (and readers)
// so equal subtrees are evaluated once.
class CsgCache {
 public:
  bool Find(std::uint64_t hash, Solid& out) const;
  void Insert(std::uint64_t hash, const Solid& solid);
  std::size_t Size() const;
  void Clear();

 private:
  mutable std::mutex mutex_;
  std::unordered_map<std::uint64_t, Solid> map_;
};

// Called after each pairwise operation with the count done and the count planned (the plan
// counts n - 1 operations per n-ary node; culled ones count as done). May be called from
// several threads, never concurrently.
using CsgProgress = std::function<void(std::size_t done, std::size_t total)>;

struct CsgEvaluateOptions {
  CsgProgress progress = {};   // optional
  CsgCache* cache = nullptr;   // optional, shared across evaluations
  bool parallel = true;        // evaluate operands and balanced unions with TBB
  BooleanEngine engine = BooleanEngine::kExact;  // which engine computes each operation
};

class CsgTree {
 public:
  // The empty tree (evaluates to the empty solid).
  CsgTree();
  static CsgTree Leaf(Solid solid, const Transform& worldFromSolid = {});
  // n-ary nodes; an empty operand list gives the empty tree.
  static CsgTree Union(std::vector<CsgTree> operands);
  static CsgTree Intersection(std::vector<CsgTree> operands);
  // base minus the union of `subtracted`.
  static CsgTree Difference(CsgTree base, std::vector<CsgTree> subtracted);

  // The tree with `t` applied after each leaf's transform (pushed down to the leaves).
  CsgTree Transformed(const Transform& t) const;

  CsgOp Op() const;
  const std::vector<CsgTree>& Operands() const;  // for a difference: base first
  // Structural hash: leaves by their solid's hash and transform; union and intersection do not
  // depend on the order of their operands.
  std::uint64_t Hash() const;
  // A box containing the evaluated solid, computed without evaluating.
  BBox Bounds() const;
  // Pairwise operations an evaluation plans (n - 1 per n-ary node).
  std::size_t PlannedOperations() const;

  // The solid, evaluated on first call and memoized in the tree's nodes. Bounding boxes cull
  // first: union operands that do not overlap are joined without a boolean, subtracted
  // operands that miss the base are dropped unevaluated, an intersection with disjoint boxes
  // is empty. Unions are reduced as a balanced tree over operands sorted along a Morton
  // curve, in parallel. Memoized per engine (the cache keys include the engine). Throws what
  // the booleans throw (GeometryError).
  Solid Evaluate(const CsgEvaluateOptions& options = {}) const;

 private:
  struct Node;
  explicit CsgTree(std::shared_ptr<const Node> node) : node_(std::move(node)) {}
  std::shared_ptr<const Node> node_;
  friend class CsgEvaluator;
};

inline CsgTree operator+(const CsgTree& a, const CsgTree& b) { return CsgTree::Union({a, b}); }
inline CsgTree operator-(const CsgTree& a, const CsgTree& b) { return CsgTree::Difference(a, {b}); }
inline CsgTree operator&(const CsgTree& a, const CsgTree& b) { return CsgTree::Intersection({a, b}); }

// Union of many solids: balanced, parallel, disjoint neighbours joined without a boolean.
Solid UnionAll(std::vector<Solid> solids, const CsgEvaluateOptions& options = {});

}  // namespace gestalt
