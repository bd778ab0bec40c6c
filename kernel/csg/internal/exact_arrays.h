// Flat arrays of an exact surface (points, triangles, face ids): the form in which solids are
// transformed, joined and rebuilt. Internal to the CGAL translation units of kernel/csg.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/mesh/validate.h"

namespace gestalt::internal {

struct ExactArrays {
  std::vector<ExactPoint> points;
  std::vector<Triangle> triangles;
  std::vector<std::uint32_t> faceIds;  // one per triangle
  std::vector<std::uint32_t> planes;   // one per triangle, or empty (all kUnknownPlane)

  std::uint32_t PlaneCount() const {
    std::uint32_t n = 0;
    for (std::uint32_t p : planes)
      if (p != kUnknownPlane) n = std::max(n, p + 1);
    return n;
  }

  void Append(const ExactArrays& o) {
    const std::uint32_t planeOffset = PlaneCount();
    planes.resize(triangles.size(), kUnknownPlane);
    for (std::size_t f = 0; f < o.triangles.size(); ++f) {
      const std::uint32_t p = o.planes.empty() ? kUnknownPlane : o.planes[f];
      planes.push_back(p == kUnknownPlane ? p : p + planeOffset);
    }
    const auto offset = static_cast<std::uint32_t>(points.size());
    points.insert(points.end(), o.points.begin(), o.points.end());
    for (const Triangle& t : o.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    faceIds.insert(faceIds.end(), o.faceIds.begin(), o.faceIds.end());
  }
};

ExactArrays ToArrays(const ExactSurface& s);
// Throws GeometryError if the triangles do not form a 2-manifold (an internal error).
ExactSurface FromArrays(const ExactArrays& a);

// One line naming what makes `mesh` not a valid solid, with an example and the other counts.
std::string DescribeInvalid(const Mesh& mesh, const ValidationReport& report);

}  // namespace gestalt::internal
