// Coplanar face merging: a boolean's result carries no more triangles than its faces need.
//
// Corefinement leaves planar faces cut into many triangles (every intersection curve that
// crossed them, even where the other operand's patch was then discarded). We rebuild them:
//  1. Regions: neighbouring triangles with the same face id whose four corners are coplanar
//     and which lie on opposite sides of their shared edge (exact predicates) are one planar
//     face (union-find over the edges).
//  2. Removable vertices: a vertex inside a region (no region boundary edge at it), or one on
//     a straight boundary between exactly two regions (two boundary edges, the vertex strictly
//     between their other ends). Every other vertex is a corner and is kept, so neighbouring
//     regions stay conforming (no T-junctions).
//  3. Each region with a removable vertex is re-triangulated: its boundary, with removable
//     vertices skipped, is inserted as constraints into an exact constrained Delaunay
//     triangulation in the plane's dominant projection; triangles at odd nesting depth (inside
//     an odd number of boundary loops) are the region. A polygon with n corners and h holes
//     gets n + 2h - 2 triangles, the fewest possible without new vertices.
// Coordinates are never changed and no vertex is added, so the surface stays exactly what
// it was as a point set. Should the triangulation fail (it cannot for a valid input; the
// guard is for the unexpected), the surface is left unmerged.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <list>
#include <numeric>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/exact_arrays.h"
#include "kernel/csg/internal/exact_mesh.h"

namespace gestalt::internal {
namespace {

using VertexIndex = ExactSurface::Vertex_index;
using FaceIndex = ExactSurface::Face_index;
using HalfedgeIndex = ExactSurface::Halfedge_index;

struct FaceInfo {
  int nesting = -1;
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Epeck>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Epeck>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Epeck, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epeck, Tds, CGAL::No_constraint_intersection_tag>;

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t Find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  bool Unite(std::uint32_t a, std::uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a == b) return false;
    if (a > b) std::swap(a, b);
    parent_[b] = a;
    return true;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

// Flood fill of nesting depths across constrained edges (CGAL's polygon-with-holes recipe).
void MarkNesting(Cdt& cdt) {
  for (Cdt::All_faces_iterator f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
  std::list<Cdt::Edge> border;
  auto fill = [&](Cdt::Face_handle start, int level) {
    if (start->info().nesting != -1) return;
    std::list<Cdt::Face_handle> queue{start};
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) border.emplace_back(f, i);
        else queue.push_back(n);
      }
    }
  };
  fill(cdt.infinite_face(), 0);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) fill(n, e.first->info().nesting + 1);
  }
}

// The two axes of the projection that keeps the triangle pqr non-degenerate (its normal's
// largest component is dropped; checked exactly).
std::pair<int, int> ProjectionAxes(const ExactPoint& p, const ExactPoint& q, const ExactPoint& r) {
  const Epeck::Vector_3 n = CGAL::cross_product(q - p, r - p);
  int k = 0;
  double best = -1.0;
  for (int i = 0; i < 3; ++i) {
    const double a = std::abs(CGAL::to_double(n[i]));
    if (a > best && !CGAL::is_zero(n[i])) {
      best = a;
      k = i;
    }
  }
  return {(k + 1) % 3, (k + 2) % 3};
}

Epeck::Point_2 Project(const ExactPoint& p, std::pair<int, int> axes) { return {p[axes.first], p[axes.second]}; }

}  // namespace

void MergeCoplanarFaces(ExactSurface& s) {
  if (s.has_garbage()) s.collect_garbage();
  const std::size_t faceCount = s.number_of_faces();
  if (faceCount < 3) return;
  FaceIdMap ids = FaceIds(s);
  FaceIdMap planes = PlaneIds(s);

  // 1. Regions. Faces of one known plane class are coplanar and, in a valid solid, on
  // opposite sides of a shared edge (else they would overlap): no predicate needed.
  UnionFind regions(faceCount);
  bool anyMerged = false;
  for (ExactSurface::Edge_index e : s.edges()) {
    const HalfedgeIndex h = s.halfedge(e), o = s.opposite(h);
    if (s.is_border(h) || s.is_border(o)) continue;
    const FaceIndex f1 = s.face(h), f2 = s.face(o);
    if (ids[f1] != ids[f2]) continue;
    if (planes[f1] != kUnknownPlane && planes[f1] == planes[f2]) {
      anyMerged |= regions.Unite(f1.idx(), f2.idx());
      continue;
    }
    const ExactPoint& u = s.point(s.source(h));
    const ExactPoint& v = s.point(s.target(h));
    const ExactPoint& a = s.point(s.target(s.next(h)));
    const ExactPoint& b = s.point(s.target(s.next(o)));
    if (!CGAL::coplanar(u, v, a, b) || CGAL::coplanar_orientation(u, v, a, b) != CGAL::NEGATIVE) continue;
    anyMerged |= regions.Unite(f1.idx(), f2.idx());
  }
  std::vector<std::uint32_t> regionOf(faceCount);
  for (FaceIndex f : s.faces()) regionOf[f.idx()] = regions.Find(f.idx());
  // Each region is one plane class from now on (numbered by its root face).
  for (FaceIndex f : s.faces()) planes[f] = regionOf[f.idx()];
  if (!anyMerged) return;
  auto region = [&](HalfedgeIndex h) { return s.is_border(h) ? UINT32_MAX : regionOf[s.face(h).idx()]; };

  // 2. Removable vertices.
  std::vector<char> removable(s.num_vertices(), 0);
  bool anyRemovable = false;
  for (VertexIndex v : s.vertices()) {
    if (s.is_isolated(v)) continue;
    int boundaryEdges = 0;
    VertexIndex ends[2];
    for (HalfedgeIndex h : CGAL::halfedges_around_target(s.halfedge(v), s)) {
      if (region(h) == region(s.opposite(h))) continue;
      if (boundaryEdges < 2) ends[boundaryEdges] = s.source(h);
      ++boundaryEdges;
    }
    const bool r = boundaryEdges == 0 ||
                   (boundaryEdges == 2 && CGAL::collinear_are_strictly_ordered_along_line(s.point(ends[0]), s.point(v), s.point(ends[1])));
    removable[v.idx()] = r;
    anyRemovable |= r;
  }
  if (!anyRemovable) return;

  std::vector<char> dirty(faceCount, 0);
  for (FaceIndex f : s.faces())
    for (VertexIndex v : CGAL::vertices_around_face(s.halfedge(f), s))
      if (removable[v.idx()]) dirty[regionOf[f.idx()]] = 1;

  // 3. Output: kept vertices, clean regions' triangles as they are, dirty ones re-triangulated.
  ExactArrays out;
  std::vector<std::uint32_t> newIndex(s.num_vertices(), UINT32_MAX);
  for (VertexIndex v : s.vertices()) {
    if (removable[v.idx()] || s.is_isolated(v)) continue;
    newIndex[v.idx()] = static_cast<std::uint32_t>(out.points.size());
    out.points.push_back(s.point(v));
  }
  std::vector<std::vector<FaceIndex>> members(faceCount);
  for (FaceIndex f : s.faces()) {
    const std::uint32_t r = regionOf[f.idx()];
    if (dirty[r]) {
      members[r].push_back(f);
      continue;
    }
    Triangle t;
    int i = 0;
    for (VertexIndex v : CGAL::vertices_around_face(s.halfedge(f), s)) t[i++] = newIndex[v.idx()];
    out.triangles.push_back(t);
    out.faceIds.push_back(ids[f]);
    out.planes.push_back(r);
  }

  try {
    for (std::uint32_t r = 0; r < faceCount; ++r) {
      if (members[r].empty()) continue;
      const FaceIndex ref = members[r].front();
      const HalfedgeIndex hr = s.halfedge(ref);
      const ExactPoint &p = s.point(s.source(hr)), &q = s.point(s.target(hr)), &pr = s.point(s.target(s.next(hr)));
      const std::pair<int, int> axes = ProjectionAxes(p, q, pr);
      const bool reversed = CGAL::orientation(Project(p, axes), Project(q, axes), Project(pr, axes)) == CGAL::NEGATIVE;

      Cdt cdt;
      std::vector<Cdt::Vertex_handle> handle(s.num_vertices());
      auto insert = [&](VertexIndex v) {
        if (handle[v.idx()] == Cdt::Vertex_handle()) {
          handle[v.idx()] = cdt.insert(Project(s.point(v), axes));
          handle[v.idx()]->info() = newIndex[v.idx()];
        }
        return handle[v.idx()];
      };
      for (FaceIndex f : members[r]) {
        for (HalfedgeIndex h : CGAL::halfedges_around_face(s.halfedge(f), s)) {
          if (region(s.opposite(h)) == r || removable[s.source(h).idx()]) continue;
          // Follow the boundary over removable vertices to the next corner.
          HalfedgeIndex g = h;
          while (removable[s.target(g).idx()]) {
            HalfedgeIndex n = s.next(g);
            while (region(s.opposite(n)) == r) n = s.next(s.opposite(n));
            g = n;
          }
          cdt.insert_constraint(insert(s.source(h)), insert(s.target(g)));
        }
      }
      MarkNesting(cdt);
      for (Cdt::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (f->info().nesting % 2 != 1) continue;
        Triangle t = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
        if (reversed) std::swap(t[1], t[2]);
        out.triangles.push_back(t);
        out.faceIds.push_back(ids[ref]);
        out.planes.push_back(r);
      }
    }
    ExactSurface merged = FromArrays(out);
    s = std::move(merged);
  } catch (const CGAL::Failure_exception&) {
    // Leave the surface unmerged (see the note at the top).
  } catch (const GeometryError&) {
  }
}

}  // namespace gestalt::internal
