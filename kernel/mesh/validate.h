// Validation: what is wrong with a mesh, and where.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

enum class DefectKind {
  kOpenEdge,                 // an edge used by one triangle
  kNonManifoldEdge,          // an edge used by three or more triangles
  kNonManifoldVertex,        // a vertex whose triangles form more than one fan
  kInconsistentOrientation,  // two triangles traverse their shared edge the same way
  kInwardOrientation,        // closed and consistent, but the enclosed volume is negative
  kDegenerateTriangle,       // zero area (repeated index, or collinear corners, decided exactly)
  kDuplicateTriangle,        // the same three vertices as an earlier triangle
  kSelfIntersection,         // two triangles that meet other than in corners / edges they share
                             // (by index or by exact position: coincident vertices are one here)
  kUnusedVertex,             // a vertex no triangle uses (reported, but not an error)
};
const char* ToString(DefectKind kind);

struct Defect {
  DefectKind kind;
  std::vector<std::uint32_t> triangles;  // the triangles involved
  std::vector<std::uint32_t> vertices;   // the vertices involved (an edge's two ends, ...)
  std::string Describe(const Mesh& mesh) const;  // one line with indices and coordinates
};

struct ValidateOptions {
  bool selfIntersections = true;        // the exact test costs O(n log n); off for quick checks
  std::size_t maxDefectsPerKind = 20;   // listed; all are counted
};

struct ValidationReport {
  std::vector<Defect> defects;          // at most maxDefectsPerKind of each kind
  std::vector<std::size_t> counts;      // per DefectKind, all of them
  bool closed = false;                  // no open edges
  bool manifold = false;                // no non-manifold edges or vertices
  bool oriented = false;                // consistent orientation, outward if closed
  std::size_t Count(DefectKind k) const { return counts[static_cast<std::size_t>(k)]; }
  // A valid closed 2-manifold: closed, manifold, outward, no degenerate, duplicate or
  // self-intersecting triangles (unused vertices are allowed).
  bool ValidSolid() const;
};

// Throws InvalidInput for out-of-range indices or non-finite positions (those are not
// defects of a mesh but a broken one).
ValidationReport Validate(const Mesh& mesh, const ValidateOptions& options = {});

namespace internal {
// Pairs of triangles that intersect other than in shared vertices or edges, decided with
// exact predicates (kernel/core/exact_predicates.h, CGAL's for the general cases). At most `maxPairs` are returned; the count is exact.
struct SelfIntersections {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  std::size_t count = 0;
};
SelfIntersections FindSelfIntersections(const Mesh& mesh, std::size_t maxPairs);
// The same, restricted to the pairs in which at least one triangle is in `candidates` (sorted,
// distinct triangle indices): what a caller needs who knows that two triangles outside the
// set cannot intersect (they are unchanged from a mesh known to be free of intersections).
SelfIntersections FindSelfIntersections(const Mesh& mesh, std::span<const std::uint32_t> candidates, std::size_t maxPairs);
}  // namespace internal

}  // namespace gestalt
