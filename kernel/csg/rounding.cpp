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
#include "kernel/core/tolerance.h"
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

// Puts the mesh in a canonical order that depends on its geometry only: vertices sorted by
// position, each triangle rotated to start at its smallest index, triangles sorted. CGAL's
// corefinement visits intersections in an order that depends on memory addresses, so without
// this the same boolean gives the same triangles in a different order from call to call.
// Coincident vertices (where the solid touches itself, one per fan) are ordered by the sorted
// positions of their neighbours, which differ between the copies.
void Canonicalize(Mesh& m, std::vector<char>& moved) {
  const std::size_t n = m.positions.size();
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  auto less = [](const Vec3& p, const Vec3& q) { return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z()); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return less(m.positions[a], m.positions[b]) || (m.positions[a] == m.positions[b] && a < b);
  });
  std::vector<char> twin(n, 0);
  bool anyTwin = false;
  for (std::size_t k = 1; k < n; ++k)
    if (m.positions[order[k]] == m.positions[order[k - 1]]) {
      twin[order[k]] = twin[order[k - 1]] = 1;
      anyTwin = true;
    }
  if (anyTwin) {
    std::vector<std::vector<Vec3>> neighbours(n);
    for (const Triangle& t : m.triangles)
      for (int c = 0; c < 3; ++c)
        if (twin[t[c]]) {
          neighbours[t[c]].push_back(m.positions[t[(c + 1) % 3]]);
          neighbours[t[c]].push_back(m.positions[t[(c + 2) % 3]]);
        }
    for (std::vector<Vec3>& v : neighbours) std::sort(v.begin(), v.end(), less);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i + 1;
      while (j < n && m.positions[order[j]] == m.positions[order[i]]) ++j;
      std::stable_sort(order.begin() + i, order.begin() + j, [&](std::uint32_t a, std::uint32_t b) {
        return std::lexicographical_compare(neighbours[a].begin(), neighbours[a].end(), neighbours[b].begin(), neighbours[b].end(), less);
      });
      i = j;
    }
  }
  std::vector<std::uint32_t> index(n);
  std::vector<Vec3> positions(n);
  std::vector<char> movedSorted(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    index[order[k]] = k;
    positions[k] = m.positions[order[k]];
    movedSorted[k] = moved[order[k]];
  }
  m.positions = std::move(positions);
  moved = std::move(movedSorted);
  std::vector<std::pair<Triangle, std::uint32_t>> faces(m.triangles.size());
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    Triangle t = {index[m.triangles[f][0]], index[m.triangles[f][1]], index[m.triangles[f][2]]};
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};  // same orientation
    faces[f] = {t, m.faceIds.empty() ? 0u : m.faceIds[f]};
  }
  std::sort(faces.begin(), faces.end());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    m.triangles[f] = faces[f].first;
    if (!m.faceIds.empty()) m.faceIds[f] = faces[f].second;
  }
}

}  // namespace

Mesh RoundToMesh(const ExactSurface& surface) {
  Mesh m;
  m.positions.reserve(surface.number_of_vertices());
  std::vector<std::uint32_t> index(surface.num_vertices(), UINT32_MAX);
  std::vector<char> moved;  // per vertex: rounding changed it
  moved.reserve(surface.number_of_vertices());
  for (ExactSurface::Vertex_index v : surface.vertices()) {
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
  Canonicalize(m, moved);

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
