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
// The trivial cases (empty or disjoint operands, a solid with itself) are decided before
// (boolean_dispatch.cpp).
#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <algorithm>
#include <array>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/csg/internal/exact_arrays.h"
#include "kernel/csg/internal/exact_boolean.h"
#include "kernel/csg/internal/exact_mesh.h"
#include "kernel/csg/internal/touching.h"
#include "kernel/csg/solid.h"

namespace gestalt {
namespace internal {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using FaceDescriptor = ExactSurface::Face_index;

struct IdState {
  const ExactSurface* first = nullptr;
  FaceIdMap firstIds, secondIds, firstPlanes, secondPlanes, firstSplit, secondSplit;
  std::uint32_t pending = 0, pendingPlane = kUnknownPlane;
  FaceIdMap& Of(const ExactSurface& m) { return &m == first ? firstIds : secondIds; }
  FaceIdMap& PlanesOf(const ExactSurface& m) { return &m == first ? firstPlanes : secondPlanes; }
  FaceIdMap& SplitOf(const ExactSurface& m) { return &m == first ? firstSplit : secondSplit; }
};

FaceIdMap SplitMarks(ExactSurface& m) { return m.add_property_map<ExactSurface::Face_index, std::uint32_t>(kSplitProperty, 0).first; }

// Carries face ids and plane classes through the corefinement (copied by value inside CGAL:
// shares its state). A split face's pieces lie in its plane: they inherit its class, or,
// when it had none, get a fresh one.
struct IdVisitor : PMP::Corefinement::Default_visitor<ExactSurface> {
  std::shared_ptr<IdState> state;
  std::shared_ptr<std::uint32_t> nextPlane;
  // Cancellation (kernel/core/progress.h) at each step CGAL reports.
  void progress_filtering_intersections(double) const { Checkpoint(); }
  void edge_face_intersections_step() const { Checkpoint(); }
  void intersection_of_coplanar_faces_step() const { Checkpoint(); }
  void triangulating_faces_step() const { Checkpoint(); }
  void build_output_step() const { Checkpoint(); }
  void before_subface_creations(FaceDescriptor f, ExactSurface& tm) {
    state->pending = state->Of(tm)[f];
    std::uint32_t& p = state->PlanesOf(tm)[f];
    if (p == kUnknownPlane) p = (*nextPlane)++;
    state->pendingPlane = p;
    state->SplitOf(tm)[f] = 1;  // the face itself becomes one of the pieces
  }
  void after_subface_created(FaceDescriptor f, ExactSurface& tm) {
    state->Of(tm)[f] = state->pending;
    state->PlanesOf(tm)[f] = state->pendingPlane;
    state->SplitOf(tm)[f] = 1;
  }
  void after_face_copy(FaceDescriptor fOld, const ExactSurface& src, FaceDescriptor fNew, ExactSurface& tgt) {
    state->Of(tgt)[fNew] = state->Of(src)[fOld];
    state->PlanesOf(tgt)[fNew] = state->PlanesOf(src)[fOld];
    state->SplitOf(tgt)[fNew] = state->SplitOf(src)[fOld];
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

using Op = BooleanOp;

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

IdVisitor MakeVisitor(ExactSurface& sa, ExactSurface& sb) {
  IdVisitor visitor;
  visitor.state = std::make_shared<IdState>();
  visitor.state->first = &sa;
  visitor.state->firstIds = FaceIds(sa);
  visitor.state->secondIds = FaceIds(sb);
  visitor.state->firstPlanes = PlaneIds(sa);
  visitor.state->secondPlanes = PlaneIds(sb);
  visitor.state->firstSplit = SplitMarks(sa);
  visitor.state->secondSplit = SplitMarks(sb);
  visitor.nextPlane = std::make_shared<std::uint32_t>(
      SeparatePlanes(visitor.state->firstPlanes, sa, visitor.state->secondPlanes, sb));
  return visitor;
}

// CGAL refuses results that touch themselves along an edge (not a 2-manifold as a point set):
// corefine without output, select the regularized faces and split the touching edges and
// vertices ourselves (regularize.cpp, sheets.cpp). Operands that touch themselves are
// corefined with their coincident features made known (touching_boolean.cpp).
ExactSurface CorefineTouching(Op op, const Solid& a, const Solid& b) {
  ExactSurface sa = a.Exact()->surface;
  ExactSurface sb = b.Exact()->surface;
  IdVisitor visitor = MakeVisitor(sa, sb);
  const CoincidentFeatureMap fa = CoincidentFeatures(sa), fb = CoincidentFeatures(sb);
  PMP::corefine(sa, sb, CGAL::parameters::visitor(visitor).non_manifold_feature_map(fa), CGAL::parameters::non_manifold_feature_map(fb));
  return BuildSheets(SelectRegularizedFaces(op, sa, sb));
}

ExactSurface CorefineUnmerged(Op op, const Solid& a, const Solid& b) {
  // An operand touching itself where the other's surface passes: CGAL's boolean cannot take it.
  if (PinchConflict(a.Exact()->surface, b.Exact()->surface)) return CorefineTouching(op, a, b);
  ExactSurface sa = a.Exact()->surface;  // corefinement modifies its inputs: copies
  ExactSurface sb = b.Exact()->surface;
  IdVisitor visitor = MakeVisitor(sa, sb);
  const auto np = CGAL::parameters::visitor(visitor);
  bool ok = false;
  switch (op) {
    case Op::kUnion: ok = PMP::corefine_and_compute_union(sa, sb, sa, np); break;
    case Op::kIntersection: ok = PMP::corefine_and_compute_intersection(sa, sb, sa, np); break;
    case Op::kDifference: ok = PMP::corefine_and_compute_difference(sa, sb, sa, np); break;
  }
  if (!ok) {
    sa = CorefineTouching(op, a, b);
  } else {
    if (sa.has_garbage()) sa.collect_garbage();
    // A result touching itself in a vertex: CGAL may leave one vertex with several fans.
    if (HasMultiFanVertex(sa)) sa = BuildSheets(ToArrays(sa));
  }
  return sa;
}

Solid Corefine(Op op, const Solid& a, const Solid& b) {
  ExactSurface sa = CorefineUnmerged(op, a, b);
  Flatten(sa);
  CanonicalizeCocircular(sa);
  MergeCoplanarFaces(sa);
  return Solid::FromExact(MakeExactSolid(std::move(sa)));
}

}  // namespace

// The operands overlap and neither is empty (boolean_dispatch.cpp decided the trivial cases).
Solid ExactBoolean(BooleanOp op, const Solid& a, const Solid& b) { return Corefine(op, a, b); }

}  // namespace internal
}  // namespace gestalt
