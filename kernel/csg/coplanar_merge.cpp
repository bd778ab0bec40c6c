// Coplanar face merging: a boolean's result carries no more triangles than its faces need.
//
// Corefinement leaves planar faces cut into many triangles (every intersection curve that
// crossed them, even where the other operand's patch was then discarded). We rebuild them:
//  1. Regions: neighbouring triangles with the same face id whose four corners are coplanar
//     and which lie on opposite sides of their shared edge (exact predicates) are one planar
//     face (union-find over the edges).
//  2. Removable vertices: a vertex inside a region (no region boundary edge at it), or one on
//     a straight boundary between exactly two regions (two boundary edges, collinear, the
//     vertex strictly between their other ends). The boundary between two regions is not
//     always straight: coplanar neighbours with different face ids stay separate regions, and
//     their common boundary may bend (candleStand: a cylinder's bottom on a plate); without
//     the collinearity test such a bend was dropped, the constraint then cut across the
//     region and the exact triangulation threw "Unauthorized intersections of constraints".
//     Every other vertex is a corner and is kept, so neighbouring regions stay conforming
//     (no T-junctions).
//  3. Each region with a removable vertex is re-triangulated: its boundary, with removable
//     vertices skipped, is inserted as constraints into an exact constrained Delaunay
//     triangulation in the plane's dominant projection; triangles at odd nesting depth (inside
//     an odd number of boundary loops) are the region. A polygon with n corners and h holes
//     gets n + 2h - 2 triangles, the fewest possible without new vertices.
// Coordinates are never changed and no vertex is added, so the surface stays exactly what
// it was as a point set. Should the triangulation fail (it cannot for a valid input), the
// failure is a GeometryError saying so, never a CGAL exception escaping.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <list>
#include <optional>
#include <string>
#include <numeric>
#include <vector>

#include "kernel/core/union_find.h"
#include "kernel/core/error.h"
#include "kernel/csg/internal/exact_arrays.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/csg/internal/touching.h"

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

// The two axes of the projection that keeps the triangle pqr non-degenerate: the normal's
// largest component (compared exactly, the first of equal ones) is dropped. Every triangle of
// a planar region has a proportional normal, so every one gives the same axes.
std::pair<int, int> ProjectionAxes(const ExactPoint& p, const ExactPoint& q, const ExactPoint& r) {
  const Epeck::Vector_3 n = CGAL::cross_product(q - p, r - p);
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (CGAL::compare(CGAL::abs(n[i]), CGAL::abs(n[k])) == CGAL::LARGER) k = i;
  return {(k + 1) % 3, (k + 2) % 3};
}

Epeck::Point_2 Project(const ExactPoint& p, std::pair<int, int> axes) { return {p[axes.first], p[axes.second]}; }

bool LessXyz(const ExactPoint& p, const ExactPoint& q) { return CGAL::compare_xyz(p, q) == CGAL::SMALLER; }

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;

// The point as doubles when its coordinates are doubles (interval approximations are points).
std::optional<Epick::Point_3> AsDoubles(const ExactPoint& p) {
  const auto& a = p.approx();
  if (a.x().inf() != a.x().sup() || a.y().inf() != a.y().sup() || a.z().inf() != a.z().sup()) return std::nullopt;
  return Epick::Point_3(a.x().inf(), a.y().inf(), a.z().inf());
}

// Triangles (u, v, a) and (v, u, b) lie in one plane, on opposite sides of uv: decided exactly,
// with Epick's predicates (static filter, then exact on the doubles) when all four points are
// doubles, which is much cheaper than Epeck's exact (rational) fallback on coplanar input.
bool CoplanarAcross(const ExactPoint& u, const ExactPoint& v, const ExactPoint& a, const ExactPoint& b) {
  const std::optional<Epick::Point_3> du = AsDoubles(u), dv = AsDoubles(v), da = AsDoubles(a), db = AsDoubles(b);
  if (du && dv && da && db)
    return CGAL::coplanar(*du, *dv, *da, *db) && CGAL::coplanar_orientation(*du, *dv, *da, *db) == CGAL::NEGATIVE;
  return CGAL::coplanar(u, v, a, b) && CGAL::coplanar_orientation(u, v, a, b) == CGAL::NEGATIVE;
}

// The four coplanar points lie on one circle (exact; Epick when all are doubles).
bool Cocircular(const ExactPoint& u, const ExactPoint& v, const ExactPoint& a, const ExactPoint& b) {
  const std::optional<Epick::Point_3> du = AsDoubles(u), dv = AsDoubles(v), da = AsDoubles(a), db = AsDoubles(b);
  if (du && dv && da && db) return CGAL::coplanar_side_of_bounded_circle(*du, *dv, *da, *db) == CGAL::ON_BOUNDARY;
  return CGAL::coplanar_side_of_bounded_circle(u, v, a, b) == CGAL::ON_BOUNDARY;
}

}  // namespace

void ClassifyPlanes(ExactSurface& s) {
  if (s.has_garbage()) s.collect_garbage();
  FaceIdMap planes = PlaneIds(s);
  UnionFind regions(s.num_faces());
  for (ExactSurface::Edge_index e : s.edges()) {
    const HalfedgeIndex h = s.halfedge(e), o = s.opposite(h);
    if (s.is_border(h) || s.is_border(o)) continue;
    if (CoplanarAcross(s.point(s.source(h)), s.point(s.target(h)), s.point(s.target(s.next(h))), s.point(s.target(s.next(o)))))
      regions.Unite(s.face(h).idx(), s.face(o).idx());
  }
  for (FaceIndex f : s.faces()) planes[f] = regions.Find(f.idx());
}

// Where a planar face's Delaunay triangulation is not unique (four or more corners on one
// circle: rectangles, regular polygons, a sphere's trapezoids), CGAL's triangulation of the
// faces that corefinement splits chooses by insertion order, and that order follows containers
// ordered by memory address: the same boolean could come out triangulated differently from
// call to call. Here every such choice is made by geometry alone: an edge between two pieces of
// one split face (both marked kSplitProperty, one face id and plane class) whose quadrilateral
// is strictly convex with its four corners on one circle (exact, in the plane) is flipped when
// the smallest corner (exact xyz order) is not on it. Each flip replaces an edge by one through
// a smaller vertex, so this ends; on a cocircular convex cell it ends in the fan from the
// cell's smallest corner whatever the starting triangulation. Faces not split keep their
// triangles (their order is the input's, which is deterministic), and the merge's own CDT
// below is fed in exact xyz order.
void CanonicalizeCocircular(ExactSurface& s) {
  auto [split, hasSplit] = s.property_map<FaceIndex, std::uint32_t>(kSplitProperty);
  if (!hasSplit) return;
  FaceIdMap ids = FaceIds(s);
  FaceIdMap planes = PlaneIds(s);
  std::vector<HalfedgeIndex> work;
  for (ExactSurface::Edge_index e : s.edges()) work.push_back(s.halfedge(e));
  std::size_t flips = 0;
  const std::size_t maxFlips = 4 * s.number_of_edges() + 16;  // a guard: the potential argument bounds it
  while (!work.empty() && flips < maxFlips) {
    const HalfedgeIndex h = work.back();
    work.pop_back();
    const HalfedgeIndex o = s.opposite(h);
    if (s.is_border(h) || s.is_border(o)) continue;
    const FaceIndex f1 = s.face(h), f2 = s.face(o);
    if (!split[f1] || !split[f2] || ids[f1] != ids[f2] || planes[f1] == kUnknownPlane || planes[f1] != planes[f2]) continue;
    const VertexIndex u = s.source(h), v = s.target(h), a = s.target(s.next(h)), b = s.target(s.next(o));
    const ExactPoint &pu = s.point(u), &pv = s.point(v), &pa = s.point(a), &pb = s.point(b);
    // The smallest corner must be a or b (else the edge is the canonical one already).
    const ExactPoint& m = LessXyz(pu, pv) ? pu : pv;
    if (!LessXyz(pa, m) && !LessXyz(pb, m)) continue;
    if (!Cocircular(pu, pv, pa, pb)) continue;
    // Strictly convex: u and v strictly on opposite sides of ab (a and b are, across uv).
    const CGAL::Orientation ou = CGAL::coplanar_orientation(pa, pb, pu, pv);
    if (ou != CGAL::NEGATIVE) continue;
    if (CGAL::halfedge(a, b, s).second) continue;  // ab is an edge elsewhere: keep the manifold
    CGAL::Euler::flip_edge(h, s);
    ++flips;
    for (HalfedgeIndex g : {s.next(h), s.prev(h), s.next(o), s.prev(o)}) work.push_back(g);
  }
  s.remove_property_map(split);
}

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
    if (!CoplanarAcross(s.point(s.source(h)), s.point(s.target(h)), s.point(s.target(s.next(h))), s.point(s.target(s.next(o)))))
      continue;
    anyMerged |= regions.Unite(f1.idx(), f2.idx());
  }
  std::vector<std::uint32_t> regionOf(faceCount);
  for (FaceIndex f : s.faces()) regionOf[f.idx()] = regions.Find(f.idx());
  // Each region is one plane class from now on (numbered by its root face).
  for (FaceIndex f : s.faces()) planes[f] = regionOf[f.idx()];
  if (!anyMerged) return;
  auto region = [&](HalfedgeIndex h) { return s.is_border(h) ? UINT32_MAX : regionOf[s.face(h).idx()]; };

  // 2. Removable vertices. Where the solid touches itself (coincident vertices), the regions
  // around are kept as they are: a triangulation would weld the copies, and a copy dropped from
  // a straight boundary would leave its twin on another region's edge.
  std::vector<char> pinned = CoincidentVertices(s);
  std::vector<char> pinnedRegion(faceCount, 0);
  for (FaceIndex f : s.faces())
    for (VertexIndex v : CGAL::vertices_around_face(s.halfedge(f), s))
      if (pinned[v.idx()]) pinnedRegion[regionOf[f.idx()]] = 1;
  for (FaceIndex f : s.faces())
    if (pinnedRegion[regionOf[f.idx()]])
      for (VertexIndex v : CGAL::vertices_around_face(s.halfedge(f), s)) pinned[v.idx()] = 1;
  std::vector<char> removable(s.num_vertices(), 0);
  bool anyRemovable = false;
  for (VertexIndex v : s.vertices()) {
    if (s.is_isolated(v) || pinned[v.idx()]) continue;
    int boundaryEdges = 0;
    VertexIndex ends[2];
    for (HalfedgeIndex h : CGAL::halfedges_around_target(s.halfedge(v), s)) {
      if (region(h) == region(s.opposite(h))) continue;
      if (boundaryEdges < 2) ends[boundaryEdges] = s.source(h);
      ++boundaryEdges;
    }
    const bool r = boundaryEdges == 0 ||
                   (boundaryEdges == 2 && CGAL::collinear(s.point(ends[0]), s.point(v), s.point(ends[1])) &&
                    CGAL::collinear_are_strictly_ordered_along_line(s.point(ends[0]), s.point(v), s.point(ends[1])));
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
    // Vertex -> CDT handle, shared by all regions: reset after each (allocating it per region
    // made the merge quadratic in the mesh size).
    std::vector<Cdt::Vertex_handle> handle(s.num_vertices());
    std::vector<VertexIndex> inserted;
    for (std::uint32_t r = 0; r < faceCount; ++r) {
      if (members[r].empty()) continue;
      const FaceIndex ref = members[r].front();
      const HalfedgeIndex hr = s.halfedge(ref);
      const ExactPoint &p = s.point(s.source(hr)), &q = s.point(s.target(hr)), &pr = s.point(s.target(s.next(hr)));
      const std::pair<int, int> axes = ProjectionAxes(p, q, pr);
      const bool reversed = CGAL::orientation(Project(p, axes), Project(q, axes), Project(pr, axes)) == CGAL::NEGATIVE;

      Cdt cdt;
      for (VertexIndex v : inserted) handle[v.idx()] = Cdt::Vertex_handle();
      inserted.clear();
      auto insert = [&](VertexIndex v) {
        if (handle[v.idx()] == Cdt::Vertex_handle()) {
          handle[v.idx()] = cdt.insert(Project(s.point(v), axes));
          handle[v.idx()]->info() = newIndex[v.idx()];
          inserted.push_back(v);
        }
        return handle[v.idx()];
      };
      std::vector<std::pair<VertexIndex, VertexIndex>> constraints;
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
          constraints.emplace_back(s.source(h), s.target(g));
        }
      }
      // Inserted in an order that depends on the geometry alone (points in exact xyz order,
      // then the constraints by their ends' ranks), not on the order of the surface's faces
      // (which follows CGAL's address-ordered containers): where the Delaunay triangulation is
      // not unique (cocircular corners), the same region is then triangulated the same way.
      std::vector<VertexIndex> corners;
      for (const auto& [a, b] : constraints) {
        corners.push_back(a);
        corners.push_back(b);
      }
      std::sort(corners.begin(), corners.end());
      corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
      std::sort(corners.begin(), corners.end(), [&](VertexIndex a, VertexIndex b) { return LessXyz(s.point(a), s.point(b)); });
      for (VertexIndex v : corners) insert(v);
      for (auto& [a, b] : constraints)
        if (LessXyz(s.point(b), s.point(a))) std::swap(a, b);
      std::sort(constraints.begin(), constraints.end(), [&](const auto& x, const auto& y) {
        if (x.first != y.first) return LessXyz(s.point(x.first), s.point(y.first));
        return LessXyz(s.point(x.second), s.point(y.second));
      });
      for (const auto& [a, b] : constraints) cdt.insert_constraint(insert(a), insert(b));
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
  } catch (const std::exception& e) {  // CGAL::Failure_exception, Intersection_of_constraints_exception
    throw GeometryError(std::string("CSG: internal error: re-triangulating a planar face of the result failed (") + e.what() +
                        ")");
  }
}

}  // namespace gestalt::internal
