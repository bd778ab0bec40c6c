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
// Repair, on the rounded mesh, with every decision exact on the doubles:
//  1. find the triangles that intersect others (Validate's exact test) or became degenerate
//     (exactly collinear corners). Only triangles with a corner that rounding moved are
//     tested (against all others): the exact surface is a valid solid, so two triangles with
//     all corners unmoved are unchanged and cannot intersect. Most vertices of a boolean's
//     result are input vertices (doubles), so this is a small part of the mesh;
//  2. around them, collapse edges no longer than eps::kRelative times the bounding-box
//     diagonal, shortest first, each only if the link condition holds (the two ends share
//     exactly the two opposite vertices, so the mesh stays a closed 2-manifold); the kept end
//     keeps its rounded position, so the surface moves by at most that length;
//  3. test again; at most kMaxRounds rounds.
// What cannot be repaired that way is a GeometryError naming the first defect: a Mesh leaving
// the module is always a valid solid (Validate(...).ValidSolid()).
#include <algorithm>
#include <array>
#include <string>
#include <tuple>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"
#include "kernel/csg/internal/exact_arrays.h"

#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/mesh/validate.h"

namespace gestalt::internal {
namespace {

constexpr int kMaxRounds = 8;

// The nearest double; `moved` is set when that is not the exact value. (After Flatten, and
// for every input coordinate, the interval of a representable value is that single double.)
double Round(const Epeck::FT& x, bool& moved) {
  const std::pair<double, double> i = CGAL::to_interval(x);
  if (i.first == i.second) return i.first;
  moved = true;
  return CGAL::to_double(x.exact());
}

// Triangles taking part in an exact self-intersection or with exactly collinear corners.
// With `candidates` (sorted), only those are tested, alone and against all others: the caller
// knows that the other triangles are exactly those of the valid exact solid.
std::vector<std::uint32_t> BadTriangles(const Mesh& m, const std::vector<std::uint32_t>* candidates = nullptr) {
  std::vector<std::uint32_t> bad;
  const SelfIntersections si = candidates ? FindSelfIntersections(m, *candidates, SIZE_MAX) : FindSelfIntersections(m, SIZE_MAX);
  for (const auto& [a, b] : si.pairs) {
    bad.push_back(a);
    bad.push_back(b);
  }
  auto collinear = [&](std::uint32_t t) {
    const Triangle& tri = m.triangles[t];
    if (Collinear(m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]])) bad.push_back(t);
  };
  if (candidates)
    for (std::uint32_t t : *candidates) collinear(t);
  else
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) collinear(t);
  std::sort(bad.begin(), bad.end());
  bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  return bad;
}

// One round of short-edge collapses around the bad triangles; false when none was possible.
bool CollapseShortEdges(Mesh& m, const std::vector<std::uint32_t>& bad, double maxLength) {
  const std::size_t nv = m.positions.size();
  std::vector<std::vector<std::uint32_t>> around(nv);  // vertex -> triangles
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (std::uint32_t v : m.triangles[t]) around[v].push_back(t);

  struct Edge {
    double length;
    std::uint32_t a, b;
  };
  std::vector<Edge> edges;
  for (std::uint32_t t : bad)
    for (std::uint32_t v : m.triangles[t])
      for (std::uint32_t u : around[v])
        for (int i = 0; i < 3; ++i) {
          const std::uint32_t a = m.triangles[u][i], b = m.triangles[u][(i + 1) % 3];
          if (a > b) continue;  // each edge once per triangle pair
          const double len = (m.positions[a] - m.positions[b]).norm();
          if (len <= maxLength) edges.push_back({len, a, b});
        }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.length != y.length ? x.length < y.length : std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });

  std::vector<char> locked(nv, 0), removed(m.triangles.size(), 0);
  std::vector<std::uint32_t> na, nb;
  auto neighbours = [&](std::uint32_t v, std::vector<std::uint32_t>& out) {
    out.clear();
    for (std::uint32_t t : around[v])
      for (std::uint32_t w : m.triangles[t])
        if (w != v) out.push_back(w);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  bool any = false;
  for (const Edge& e : edges) {
    if (locked[e.a] || locked[e.b]) continue;
    // The triangles on the edge and their apexes.
    std::vector<std::uint32_t> onEdge, apexes;
    for (std::uint32_t t : around[e.a]) {
      const Triangle& tri = m.triangles[t];
      if (std::find(tri.begin(), tri.end(), e.b) == tri.end()) continue;
      onEdge.push_back(t);
      for (std::uint32_t w : tri)
        if (w != e.a && w != e.b) apexes.push_back(w);
    }
    if (onEdge.size() != 2 || apexes[0] == apexes[1]) continue;
    // Link condition: the ends' common neighbours are exactly the two apexes.
    neighbours(e.a, na);
    neighbours(e.b, nb);
    std::vector<std::uint32_t> common;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    std::sort(apexes.begin(), apexes.end());
    if (common != apexes || na.size() + nb.size() <= 6) continue;  // (<= 6: a tetrahedron)
    // Collapse b onto a.
    for (std::uint32_t t : onEdge) removed[t] = 1;
    for (std::uint32_t t : around[e.b])
      if (!removed[t])
        for (std::uint32_t& w : m.triangles[t])
          if (w == e.b) w = e.a;
    for (std::uint32_t v : na) locked[v] = 1;
    for (std::uint32_t v : nb) locked[v] = 1;
    locked[e.a] = locked[e.b] = 1;
    any = true;
  }
  if (!any) return false;
  std::size_t k = 0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    if (removed[t]) continue;
    m.triangles[k] = m.triangles[t];
    if (!m.faceIds.empty()) m.faceIds[k] = m.faceIds[t];
    ++k;
  }
  m.triangles.resize(k);
  if (!m.faceIds.empty()) m.faceIds.resize(k);
  return true;
}

// Drops the vertices no triangle uses (left by collapses), keeping the order of the rest.
void DropUnusedVertices(Mesh& m) {
  std::vector<std::uint32_t> index(m.positions.size(), UINT32_MAX);
  for (const Triangle& t : m.triangles)
    for (std::uint32_t v : t) index[v] = 0;
  std::uint32_t n = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    if (index[v] == 0) {
      index[v] = n;
      m.positions[n++] = m.positions[v];
    }
  m.positions.resize(n);
  for (Triangle& t : m.triangles)
    for (std::uint32_t& v : t) v = index[v];
}

// Puts the mesh in a canonical order that depends on its geometry only: vertices sorted by
// position, each triangle rotated to start at its smallest index, triangles sorted. CGAL's
// corefinement visits intersections in an order that depends on memory addresses, so without
// this the same boolean gives the same triangles in a different order from call to call.
void Canonicalize(Mesh& m, std::vector<char>& moved) {
  const std::size_t n = m.positions.size();
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = m.positions[a], &q = m.positions[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  });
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

  // The exact surface is a valid solid, so two triangles whose corners all kept their exact
  // positions are exactly as they were there: neither degenerate nor intersecting each other.
  // Only triangles with a rounded corner need the test (alone and against all others).
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    const Triangle& tri = m.triangles[t];
    if (moved[tri[0]] || moved[tri[1]] || moved[tri[2]]) candidates.push_back(t);
  }
  std::vector<std::uint32_t> bad = BadTriangles(m, &candidates);
  if (bad.empty()) return m;
  const double maxLength = eps::kRelative * m.Bounds().Diagonal();
  for (int round = 0; round < kMaxRounds && !bad.empty(); ++round) {
    if (!CollapseShortEdges(m, bad, maxLength)) break;
    bad = BadTriangles(m);
  }
  if (bad.empty()) {
    DropUnusedVertices(m);
    const ValidationReport r = Validate(m, {.selfIntersections = false, .maxDefectsPerKind = 1});
    if (r.ValidSolid()) return m;
    throw GeometryError("CSG: rounding the exact result to double precision: repair left " + DescribeInvalid(m, r));
  }
  const ValidationReport r = Validate(m, {.selfIntersections = true, .maxDefectsPerKind = 1});
  throw GeometryError(
      "CSG: the exact result is valid but its rounding to double precision is not, and collapsing edges shorter "
      "than 1e-12 of the size did not repair it: " +
      DescribeInvalid(m, r));
}

}  // namespace gestalt::internal
