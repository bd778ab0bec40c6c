// Booleans with an operand that touches itself exactly where the other operand's surface passes.
//
// A Solid touching itself along an edge or in a vertex stores the contact as coincident but
// distinct vertices and edges (sheets.cpp). Where the other surface passes through such a
// contact, CGAL's corefine_and_compute_* would make one intersection point per copy, all at one
// position, and its triangulation of the other surface's faces then fails (a crash, not an
// exception). PMP::corefine takes a description of such coincident features (the named
// parameter non_manifold_feature_map, CGAL 5.3+, not documented; see CGAL PR #5049): the
// copies of a vertex, and the copies of an edge, are then one feature for the intersection
// computation, with one intersection node each, which is shared by all copies. The face
// selection (regularize.cpp) and BuildSheets then make the result, as for any result that
// touches itself.
//
// CGAL's own builder of that description (Non_manifold_feature_map's constructor) groups an
// edge only when both of its ends are coincident copies; a contact edge whose one end is
// joined (one fan: the vertex is shared by both copies of the edge) is then missed and the
// crash remains. CoincidentFeatures groups every set of edges at one position, whichever of
// their ends are shared.
#include <algorithm>
#include <limits>
#include <vector>

#include "kernel/csg/internal/touching.h"

namespace gestalt::internal {
namespace {

using VertexIndex = ExactSurface::Vertex_index;
using EdgeIndex = ExactSurface::Edge_index;

// Exact xyz order, then the index (so the groups' order and their first members, which CGAL
// uses as representatives, depend on the surface alone).
struct LessPlaced {
  const ExactSurface& s;
  bool operator()(VertexIndex a, VertexIndex b) const {
    const CGAL::Comparison_result c = CGAL::compare_xyz(s.point(a), s.point(b));
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && a < b);
  }
};

}  // namespace

bool PinchConflict(const ExactSurface& a, const ExactSurface& b) {
  return TouchedPinch(a, CoincidentVertices(a), b) || TouchedPinch(b, CoincidentVertices(b), a);
}

CoincidentFeatureMap CoincidentFeatures(ExactSurface& s) {
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  CoincidentFeatureMap m;
  m.e_nm_id = get(CoincidentFeatureMap::Edge_to_id_tag(), s);
  m.v_nm_id = get(CoincidentFeatureMap::Vertex_to_id_tag(), s);
  for (VertexIndex v : s.vertices()) put(m.v_nm_id, v, kNone);
  for (EdgeIndex e : s.edges()) put(m.e_nm_id, e, kNone);
  const std::vector<char> twin = CoincidentVertices(s);
  if (std::find(twin.begin(), twin.end(), 1) == twin.end()) return m;
  const LessPlaced less{s};

  std::vector<VertexIndex> copies;
  for (VertexIndex v : s.vertices())
    if (twin[v.idx()]) copies.push_back(v);
  std::sort(copies.begin(), copies.end(), less);
  for (std::size_t i = 0; i < copies.size();) {
    std::size_t j = i + 1;
    while (j < copies.size() && s.point(copies[j]) == s.point(copies[i])) ++j;
    for (std::size_t k = i; k < j; ++k) put(m.v_nm_id, copies[k], m.non_manifold_vertices.size());
    m.non_manifold_vertices.emplace_back(copies.begin() + i, copies.begin() + j);
    i = j;
  }

  // Edges with a coincident end, by their ends' positions (smaller end first).
  struct PlacedEdge {
    VertexIndex lo, hi;
    EdgeIndex e;
  };
  std::vector<PlacedEdge> edges;
  for (EdgeIndex e : s.edges()) {
    VertexIndex u = s.vertex(e, 0), v = s.vertex(e, 1);
    if (!twin[u.idx()] && !twin[v.idx()]) continue;
    if (less(v, u)) std::swap(u, v);
    edges.push_back({u, v, e});
  }
  std::sort(edges.begin(), edges.end(), [&](const PlacedEdge& x, const PlacedEdge& y) {
    if (const CGAL::Comparison_result c = CGAL::compare_xyz(s.point(x.lo), s.point(y.lo)); c != CGAL::EQUAL) return c == CGAL::SMALLER;
    if (const CGAL::Comparison_result c = CGAL::compare_xyz(s.point(x.hi), s.point(y.hi)); c != CGAL::EQUAL) return c == CGAL::SMALLER;
    return x.e < y.e;
  });
  auto samePlace = [&](const PlacedEdge& x, const PlacedEdge& y) {
    return s.point(x.lo) == s.point(y.lo) && s.point(x.hi) == s.point(y.hi);
  };
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && samePlace(edges[j], edges[i])) ++j;
    if (j - i > 1) {
      std::vector<EdgeIndex>& group = m.non_manifold_edges.emplace_back();
      for (std::size_t k = i; k < j; ++k) {
        put(m.e_nm_id, edges[k].e, m.non_manifold_edges.size() - 1);
        group.push_back(edges[k].e);
      }
    }
    i = j;
  }
  return m;
}

}  // namespace gestalt::internal
