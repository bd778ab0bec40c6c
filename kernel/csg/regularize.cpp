// The regularized result of a boolean as a face set, from two corefined surfaces.
//
// Used where CGAL's corefine_and_compute_* refuses because its output would not be a
// 2-manifold (the operands touch along an edge or in a vertex): the surfaces are corefined
// without output (PMP::corefine), so no face of one crosses the other's surface, and each face
// is classified by a point strictly inside it (its centroid, exact):
//   outside / inside the other solid (Side_of_triangle_mesh: exact ray parity with Epeck),
//   or on its surface, then with the same or the opposite orientation as the other surface's
//   face there (the face of the other surface that contains the centroid, found with an AABB
//   tree; the sign of the normals' dot product).
// Kept (lecture 8.2.1, closure of the interior of A op B):
//   union         A out, B out, A on-same
//   intersection  A in,  B in,  A on-same
//   difference    A out, B in (reversed), A on-opposite
// Coincident opposite faces of a union or intersection are where the solids only touch: the
// result has no face there. The face set is then made a 2-manifold surface by BuildSheets.
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/internal/touching.h"

namespace gestalt::internal {
namespace {

using Primitive = CGAL::AABB_face_graph_triangle_primitive<ExactSurface>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Epeck, Primitive>>;
using FaceIndex = ExactSurface::Face_index;

enum class Side { kOutside, kInside, kOnSame, kOnOpposite };

struct Corners {
  ExactPoint p, q, r;
};

Corners CornersOf(const ExactSurface& s, FaceIndex f) {
  const ExactSurface::Halfedge_index h = s.halfedge(f);
  return {s.point(s.source(h)), s.point(s.target(h)), s.point(s.target(s.next(h)))};
}

// Classifies faces of one surface against the solid bounded by another.
class Classifier {
 public:
  explicit Classifier(const ExactSurface& other) : other_(other), tree_(faces(other).first, faces(other).second, other), side_(tree_) {
    tree_.accelerate_distance_queries();
  }

  Side Classify(const ExactSurface& s, FaceIndex f) {
    const Corners c = CornersOf(s, f);
    const ExactPoint centroid = CGAL::centroid(c.p, c.q, c.r);
    const CGAL::Bounded_side b = side_(centroid);
    if (b == CGAL::ON_BOUNDED_SIDE) return Side::kInside;
    if (b == CGAL::ON_UNBOUNDED_SIDE) return Side::kOutside;
    const Epeck::Vector_3 n = CGAL::cross_product(c.q - c.p, c.r - c.p);
    hits_.clear();
    tree_.all_intersected_primitives(centroid, std::back_inserter(hits_));
    for (FaceIndex g : hits_) {
      const Corners d = CornersOf(other_, g);
      if (!CGAL::coplanar(c.p, c.q, c.r, d.p) || !CGAL::coplanar(c.p, c.q, c.r, d.q) || !CGAL::coplanar(c.p, c.q, c.r, d.r)) continue;
      const Epeck::Vector_3 m = CGAL::cross_product(d.q - d.p, d.r - d.p);
      return CGAL::is_positive(n * m) ? Side::kOnSame : Side::kOnOpposite;
    }
    throw GeometryError("CSG: internal error: a face on the other operand's surface lies in none of its faces' planes");
  }

 private:
  const ExactSurface& other_;
  Tree tree_;
  CGAL::Side_of_triangle_mesh<ExactSurface, Epeck, CGAL::Default, Tree> side_;
  std::vector<FaceIndex> hits_;
};

bool Keep(BooleanOp op, bool first, Side side) {
  switch (op) {
    case BooleanOp::kUnion: return side == Side::kOutside || (first && side == Side::kOnSame);
    case BooleanOp::kIntersection: return side == Side::kInside || (first && side == Side::kOnSame);
    case BooleanOp::kDifference:
      return first ? (side == Side::kOutside || side == Side::kOnOpposite) : side == Side::kInside;
  }
  return false;
}

// Appends the kept faces of `s` (classified against `other`) to `out`.
void AppendKept(BooleanOp op, bool first, const ExactSurface& s, const ExactSurface& other, ExactArrays& out) {
  Classifier classify(other);
  auto [ids, hasIds] = s.property_map<FaceIndex, std::uint32_t>(kFaceIdProperty);
  auto [planes, hasPlanes] = s.property_map<FaceIndex, std::uint32_t>(kPlaneProperty);
  std::vector<std::uint32_t> index(s.num_vertices(), UINT32_MAX);
  const bool reverse = op == BooleanOp::kDifference && !first;
  for (FaceIndex f : s.faces()) {
    if (!Keep(op, first, classify.Classify(s, f))) continue;
    Triangle t;
    int k = 0;
    for (ExactSurface::Vertex_index v : CGAL::vertices_around_face(s.halfedge(f), s)) {
      std::uint32_t& i = index[v.idx()];
      if (i == UINT32_MAX) {
        i = static_cast<std::uint32_t>(out.points.size());
        out.points.push_back(s.point(v));
      }
      t[k++] = i;
    }
    if (reverse) std::swap(t[1], t[2]);
    out.triangles.push_back(t);
    out.faceIds.push_back(hasIds ? ids[f] : 0u);
    out.planes.push_back(hasPlanes ? planes[f] : kUnknownPlane);
  }
}

}  // namespace

bool TouchedPinch(const ExactSurface& s, const std::vector<char>& twin, const ExactSurface& other) {
  if (std::find(twin.begin(), twin.end(), 1) == twin.end()) return false;
  Tree tree(faces(other).first, faces(other).second, other);
  CGAL::Side_of_triangle_mesh<ExactSurface, Epeck, CGAL::Default, Tree> side(tree);
  for (ExactSurface::Vertex_index v : s.vertices())
    if (twin[v.idx()] && side(s.point(v)) == CGAL::ON_BOUNDARY) return true;
  for (ExactSurface::Edge_index e : s.edges()) {
    const ExactSurface::Vertex_index u = s.vertex(e, 0), v = s.vertex(e, 1);
    if (!twin[u.idx()] && !twin[v.idx()]) continue;  // a duplicated edge may be joined at one end
    if (tree.do_intersect(Epeck::Segment_3(s.point(u), s.point(v)))) return true;
  }
  return false;
}

ExactArrays SelectRegularizedFaces(BooleanOp op, const ExactSurface& a, const ExactSurface& b) {
  ExactArrays out;
  AppendKept(op, true, a, b, out);
  AppendKept(op, false, b, a, out);
  return out;
}

}  // namespace gestalt::internal
