// Rounding an exact solid to a double Mesh that is still a valid solid.
//
// Each exact coordinate is rounded to the nearest double (exact when it is one). Rounding
// moves every vertex by at most half an ulp, which cannot change a well-shaped mesh; it can
// change one where corefinement made features at the scale of an ulp. Measured on the bench's
// sphere minus three cylinders (OpenSCAD primitives, $fn 32): the exact result does not
// self-intersect (CGAL's does_self_intersect on the Epeck mesh), but the cylinders' vertical
// edges pass within ~1e-17 of the sphere's ring vertices at the same azimuths, so the result
// has edges 1e-17 long; rounded, their triangles fold over their neighbours (64 intersecting
// pairs).
//
// What rounding breaks is repaired on the rounded mesh by short-edge collapses and cap flips
// (kernel/mesh/internal/rounding_repair.cpp), each moving the surface by at most eps::kRelative times
// the bounding-box diagonal, a round at a time; what they cannot repair is a GeometryError
// naming the first defect: a Mesh leaving the module is always a valid solid
// (Validate(...).ValidSolid()), within rounds x epsilon of the rounded one.
#include <algorithm>
#include <array>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/core/tolerance.h"
#include "kernel/csg/internal/canonical_order.h"
#include "kernel/csg/internal/exact_arrays.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/mesh/internal/rounding_repair.h"
#include "kernel/mesh/validate.h"

namespace gestalt::internal {
namespace {

// The nearest double; `moved` is set when that is not the exact value. (After Flatten, and
// for every input coordinate, the interval of a representable value is that single double.)
double Round(const Epeck::FT& x, bool& moved) {
  const std::pair<double, double> i = CGAL::to_interval(x);
  if (i.first == i.second) return i.first;
  moved = true;
  return CGAL::to_double(x.exact());
}

}  // namespace

Mesh RoundToMesh(const ExactSurface& surface) {
  Mesh m;
  m.positions.reserve(surface.number_of_vertices());
  std::vector<std::uint32_t> index(surface.num_vertices(), UINT32_MAX);
  std::vector<char> moved;  // per vertex: rounding changed it
  moved.reserve(surface.number_of_vertices());
  for (ExactSurface::Vertex_index v : surface.vertices()) {
    if ((v.idx() & 0x3ff) == 0) Checkpoint();  // kernel/core/progress.h: exact values are evaluated here
    const ExactPoint& p = surface.point(v);
    index[v.idx()] = static_cast<std::uint32_t>(m.positions.size());
    bool changed = false;
    m.positions.emplace_back(Round(p.x(), changed), Round(p.y(), changed), Round(p.z(), changed));
    moved.push_back(changed);
  }
  auto [ids, hasIds] = surface.property_map<ExactSurface::Face_index, std::uint32_t>(kFaceIdProperty);
  m.triangles.reserve(surface.number_of_faces());
  m.faceIds.reserve(surface.number_of_faces());
  for (ExactSurface::Face_index f : surface.faces()) {
    Triangle t;
    int i = 0;
    for (ExactSurface::Vertex_index v : CGAL::vertices_around_face(surface.halfedge(f), surface)) t[i++] = index[v.idx()];
    m.triangles.push_back(t);
    m.faceIds.push_back(hasIds ? ids[f] : 0u);
  }
  CanonicalizeOrder(m, &moved);

  const RoundingRepairReport repair =
      RepairRounding(m, BadTriangles(m, TrianglesWithMovedCorner(m, moved)), eps::kRelative * m.Bounds().Diagonal());
  if (repair.bad.empty()) {
    if (repair.rounds == 0) return m;
    const ValidationReport r = Validate(m, {.selfIntersections = false, .maxDefectsPerKind = 1});
    if (r.ValidSolid()) return m;
    throw GeometryError("CSG: rounding the exact result to double precision: repair left " + DescribeInvalid(m, r));
  }
  const ValidationReport r = Validate(m, {.selfIntersections = true, .maxDefectsPerKind = 1});
  throw GeometryError(
      "CSG: the exact result is valid but its rounding to double precision is not, and neither collapsing edges "
      "nor flipping caps within 1e-12 of the size repaired it (" +
      std::to_string(repair.rounds) + " rounds): " + DescribeInvalid(m, r));
}

}  // namespace gestalt::internal
