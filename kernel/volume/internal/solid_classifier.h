// Exact classification of boxes and points against a closed triangle mesh (CGAL Epick: exact
// predicates; kernel/volume/internal/solid_classifier.cpp is the only file that includes CGAL
// here). Used by the octree build.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "kernel/core/bbox.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

class SolidClassifier {
 public:
  // `mesh` must be a valid closed solid (the caller checked it); it is copied.
  explicit SolidClassifier(const Mesh& mesh);
  ~SolidClassifier();
  SolidClassifier(const SolidClassifier&) = delete;
  SolidClassifier& operator=(const SolidClassifier&) = delete;

  std::size_t TriangleCount() const;
  // Appends to `out` the triangles among `candidates` that meet the closed box (exact).
  void Overlapping(const BBox& box, std::span<const std::uint32_t> candidates,
                   std::vector<std::uint32_t>& out) const;
  // True when p is strictly inside. p must not lie on the surface (exact; it then reports
  // "outside", which callers avoid by testing only points of cells no triangle meets).
  bool Inside(const Vec3& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gestalt::internal
