// Regularized booleans of Solids through CGAL's corefinement with exact constructions.
//
// Lecture 8.2.1: A op* B = closure(interior(A op B)). Corefinement splits both surfaces along
// their intersection curves, classifies each patch as inside or outside the other solid and
// keeps the patches the operation needs. All predicates and all constructed points are exact
// (Epeck), so coplanar and touching configurations are decided correctly: coplanar faces with
// the same orientation are kept once (union, intersection), opposite ones cancel (which is the
// regularization: two cubes sharing a face unite without an inner face, and intersect to
// nothing). CGAL reports a result that is not 2-manifold (operands touching along an edge or
// at a vertex only) instead of producing it; we turn that into a GeometryError.
//
// Face provenance rides on a face property through a corefinement visitor: a split face's
// pieces inherit its id, and faces copied from the second operand keep theirs.
// Bounding boxes are checked first: disjoint operands need no corefinement at all.
#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <optional>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/csg/solid.h"

namespace gestalt {
namespace internal {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using FaceDescriptor = ExactSurface::Face_index;

struct IdState {
  const ExactSurface* first = nullptr;
  FaceIdMap firstIds, secondIds, firstPlanes, secondPlanes;
  std::uint32_t pending = 0, pendingPlane = kUnknownPlane;
  FaceIdMap& Of(const ExactSurface& m) { return &m == first ? firstIds : secondIds; }
  FaceIdMap& PlanesOf(const ExactSurface& m) { return &m == first ? firstPlanes : secondPlanes; }
};

// Carries face ids and plane classes through the corefinement (copied by value inside CGAL:
// shares its state). A split face's pieces lie in its plane: they inherit its class, or,
// when it had none, get a fresh one.
struct IdVisitor : PMP::Corefinement::Default_visitor<ExactSurface> {
  std::shared_ptr<IdState> state;
  std::shared_ptr<std::uint32_t> nextPlane;
  void before_subface_creations(FaceDescriptor f, ExactSurface& tm) {
    state->pending = state->Of(tm)[f];
    std::uint32_t& p = state->PlanesOf(tm)[f];
    if (p == kUnknownPlane) p = (*nextPlane)++;
    state->pendingPlane = p;
  }
  void after_subface_created(FaceDescriptor f, ExactSurface& tm) {
    state->Of(tm)[f] = state->pending;
    state->PlanesOf(tm)[f] = state->pendingPlane;
  }
  void after_face_copy(FaceDescriptor fOld, const ExactSurface& src, FaceDescriptor fNew, ExactSurface& tgt) {
    state->Of(tgt)[fNew] = state->Of(src)[fOld];
    state->PlanesOf(tgt)[fNew] = state->PlanesOf(src)[fOld];
  }
};

// Renumbers the second operand's plane classes after the first's; returns the next free one.
std::uint32_t SeparatePlanes(FaceIdMap& first, const ExactSurface& a, FaceIdMap& second, const ExactSurface& b) {
  std::uint32_t n = 0;
  for (FaceDescriptor f : a.faces())
    if (first[f] != kUnknownPlane) n = std::max(n, first[f] + 1);
  std::uint32_t m = n;
  for (FaceDescriptor f : b.faces())
    if (second[f] != kUnknownPlane) {
      second[f] += n;
      m = std::max(m, second[f] + 1);
    }
  return m;
}

enum class Op { kUnion, kIntersection, kDifference };

const char* Name(Op op) {
  switch (op) {
    case Op::kUnion: return "Union";
    case Op::kIntersection: return "Intersection";
    case Op::kDifference: return "Difference";
  }
  return "";
}

// True when the point's coordinates are doubles (their interval approximations are points).
bool IsDoublePoint(const ExactPoint& p) {
  const auto& a = p.approx();
  return a.x().inf() == a.x().sup() && a.y().inf() == a.y().sup() && a.z().inf() == a.z().sup();
}

// Evaluates every constructed coordinate exactly. CGAL then prunes the lazy-evaluation graph
// below the point (so it does not grow along a chain of booleans) and recomputes its interval
// approximation from the exact value, so equal exact points have equal intervals afterwards.
// Input coordinates (doubles) are leaves already.
void Flatten(ExactSurface& s) {
  for (ExactSurface::Vertex_index v : s.vertices())
    if (!IsDoublePoint(s.point(v))) (void)CGAL::exact(s.point(v));
}

// A position held by two distinct vertices: corefinement's answer where the result touches
// itself in a point (operands meeting only in a vertex). After Flatten, equal exact points have
// equal interval approximations, so candidates are found by sorting those (doubles) and only
// runs of equal intervals are compared exactly.
// Also a vertex shared by two fans of triangles (CGAL keeps those in some configurations):
// its incoming halfedges outnumber the ones met circulating around it.
std::optional<Vec3> CoincidentVertex(const ExactSurface& s) {
  std::vector<std::uint32_t> incoming(s.num_vertices(), 0);
  for (ExactSurface::Halfedge_index h : s.halfedges()) ++incoming[s.target(h).idx()];
  auto toVec = [&](ExactSurface::Vertex_index v) {
    const ExactPoint& p = s.point(v);
    return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  for (ExactSurface::Vertex_index v : s.vertices()) {
    std::uint32_t fan = 0;
    for (ExactSurface::Halfedge_index h : CGAL::halfedges_around_target(s.halfedge(v), s)) {
      (void)h;
      ++fan;
    }
    if (fan != incoming[v.idx()]) return toVec(v);
  }
  using Key = std::array<double, 6>;
  std::vector<std::pair<Key, ExactSurface::Vertex_index>> keys;
  keys.reserve(s.number_of_vertices());
  for (ExactSurface::Vertex_index v : s.vertices()) {
    const auto& a = s.point(v).approx();
    keys.push_back({{a.x().inf(), a.y().inf(), a.z().inf(), a.x().sup(), a.y().sup(), a.z().sup()}, v});
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i + 1;
    while (j < keys.size() && keys[j].first == keys[i].first) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = a + 1; b < j; ++b)
        if (s.point(keys[a].second) == s.point(keys[b].second)) return toVec(keys[a].second);
    i = j;
  }
  return std::nullopt;
}

Solid Corefine(Op op, const Solid& a, const Solid& b) {
  ExactSurface sa = a.Exact()->surface;  // corefinement modifies its inputs: copies
  ExactSurface sb = b.Exact()->surface;
  IdVisitor visitor;
  visitor.state = std::make_shared<IdState>();
  visitor.state->first = &sa;
  visitor.state->firstIds = FaceIds(sa);
  visitor.state->secondIds = FaceIds(sb);
  visitor.state->firstPlanes = PlaneIds(sa);
  visitor.state->secondPlanes = PlaneIds(sb);
  visitor.nextPlane = std::make_shared<std::uint32_t>(
      SeparatePlanes(visitor.state->firstPlanes, sa, visitor.state->secondPlanes, sb));
  const auto np = CGAL::parameters::visitor(visitor);
  bool ok = false;
  switch (op) {
    case Op::kUnion: ok = PMP::corefine_and_compute_union(sa, sb, sa, np); break;
    case Op::kIntersection: ok = PMP::corefine_and_compute_intersection(sa, sb, sa, np); break;
    case Op::kDifference: ok = PMP::corefine_and_compute_difference(sa, sb, sa, np); break;
  }
  if (!ok)
    throw GeometryError(std::string(Name(op)) +
                        ": the result would not be a 2-manifold (the operands touch only along an edge or at a "
                        "vertex there); a Solid cannot hold it: move an operand apart or let them overlap");
  if (sa.has_garbage()) sa.collect_garbage();
  Flatten(sa);
  if (const std::optional<Vec3> p = CoincidentVertex(sa)) {
    char where[96];
    std::snprintf(where, sizeof where, "(%.9g, %.9g, %.9g)", p->x(), p->y(), p->z());
    throw GeometryError(std::string(Name(op)) + ": the result would not be a 2-manifold (it touches itself only at the vertex " +
                        where + "); a Solid cannot hold it: move an operand apart or let them overlap");
  }
  MergeCoplanarFaces(sa);
  return Solid::FromExact(MakeExactSolid(std::move(sa)));
}

}  // namespace
}  // namespace internal

Solid Union(const Solid& a, const Solid& b) {
  if (a.Empty()) return b;
  if (b.Empty()) return a;
  if (a.Exact() == b.Exact()) return a;
  if (!a.Bounds().Overlaps(b.Bounds())) {
    const std::array<Solid, 2> both = {a, b};
    return JoinDisjoint(both);
  }
  return internal::Corefine(internal::Op::kUnion, a, b);
}

Solid Intersection(const Solid& a, const Solid& b) {
  if (a.Empty() || b.Empty() || !a.Bounds().Overlaps(b.Bounds())) return {};
  if (a.Exact() == b.Exact()) return a;
  return internal::Corefine(internal::Op::kIntersection, a, b);
}

Solid Difference(const Solid& a, const Solid& b) {
  if (a.Empty() || b.Empty() || !a.Bounds().Overlaps(b.Bounds())) return a;
  if (a.Exact() == b.Exact()) return {};
  return internal::Corefine(internal::Op::kDifference, a, b);
}

}  // namespace gestalt
