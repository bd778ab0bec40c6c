// Exact self-intersection test for an indexed triangle mesh (CGAL Epick predicates).
//
// Candidate pairs come from CGAL's box_self_intersection_d on the triangles' bounding boxes.
// A pair counts as intersecting when the triangles meet anywhere other than in the corners
// they share, by index or by position (distinct vertices at one exact position are one here: a
// solid that touches itself along an edge or in a vertex is stored with such coincident
// copies, kernel/csg/README.md):
//   - no shared vertex: any contact (CGAL::do_intersect of the two triangles);
//   - one shared vertex v: the edge opposite v in either triangle touches the other triangle
//     (two triangles that meet only in v cannot reach each other's opposite edge, and any
//     other contact reaches one of them);
//   - a shared edge: only a coplanar fold, with both opposite vertices on the same side;
//   - three shared vertices: a duplicate, reported as such by validation, not here; but three
//     shared positions with distinct vertices are two coincident triangles: intersecting.
// Triangles with collinear corners are skipped (validation reports them as degenerate): the
// predicates above assume proper triangles. Numbers are exact: Epick's filtered predicates
// fall back to exact arithmetic when the double filter cannot decide; the shared-edge case and
// collinearity, whose coplanar configurations are the common case of CAD meshes and need the
// exact stage every time, use exact_predicates.h (exact zeros proven in doubles).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <functional>
#include <tuple>
#include <vector>

#include "kernel/core/exact_predicates.h"
#include "kernel/core/progress.h"
#include "kernel/mesh/validate.h"

namespace gestalt::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using T3 = K::Triangle_3;
using S3 = K::Segment_3;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

P3 ToCgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

bool Intersect(const Mesh& mesh, std::uint32_t fa, std::uint32_t fb) {
  const Triangle& a = mesh.triangles[fa];
  const Triangle& b = mesh.triangles[fb];
  int sharedA[3], sharedB[3], shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j] || mesh.positions[a[i]] == mesh.positions[b[j]]) {  // by index or by exact position
        sharedA[shared] = i;
        sharedB[shared] = j;
        ++shared;
      }
  const P3 pa[3] = {ToCgal(mesh.positions[a[0]]), ToCgal(mesh.positions[a[1]]), ToCgal(mesh.positions[a[2]])};
  const P3 pb[3] = {ToCgal(mesh.positions[b[0]]), ToCgal(mesh.positions[b[1]]), ToCgal(mesh.positions[b[2]])};
  const T3 ta(pa[0], pa[1], pa[2]), tb(pb[0], pb[1], pb[2]);
  switch (shared) {
    case 0:
      return CGAL::do_intersect(ta, tb);
    case 1: {
      const int i = sharedA[0], j = sharedB[0];
      const S3 oppositeA(pa[(i + 1) % 3], pa[(i + 2) % 3]);
      const S3 oppositeB(pb[(j + 1) % 3], pb[(j + 2) % 3]);
      return CGAL::do_intersect(oppositeA, tb) || CGAL::do_intersect(oppositeB, ta);
    }
    case 2: {
      const int apexA = 3 - sharedA[0] - sharedA[1], apexB = 3 - sharedB[0] - sharedB[1];
      const Vec3& e0 = mesh.positions[a[sharedA[0]]];
      const Vec3& e1 = mesh.positions[a[sharedA[1]]];
      const Vec3& ca = mesh.positions[a[apexA]];
      const Vec3& cb = mesh.positions[b[apexB]];
      if (Orient3dSign(e0, e1, ca, cb) != 0) return false;
      return CoplanarSide(e0, e1, ca, cb) > 0;
    }
    default:
      return !(std::is_permutation(a.begin(), a.end(), b.begin()));
  }
}

}  // namespace

namespace {

// The box of triangle f, or nothing for a degenerate triangle (skipped, see the note above).
bool TriangleBox(const Mesh& mesh, std::size_t f, std::vector<Box>& boxes) {
  const Triangle& t = mesh.triangles[f];
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
  const Vec3 &p = mesh.positions[t[0]], &q = mesh.positions[t[1]], &r = mesh.positions[t[2]];
  if (Collinear(p, q, r)) return false;
  const Vec3 lo = p.cwiseMin(q).cwiseMin(r), hi = p.cwiseMax(q).cwiseMax(r);
  double blo[3] = {lo.x(), lo.y(), lo.z()}, bhi[3] = {hi.x(), hi.y(), hi.z()};
  boxes.emplace_back(blo, bhi, f);
  return true;
}

struct PairCollector {
  const Mesh& mesh;
  std::size_t maxPairs;
  SelfIntersections result;
  std::size_t calls = 0;
  void operator()(const Box& x, const Box& y) {
    if ((++calls & 0x3ff) == 0) Checkpoint();  // kernel/core/progress.h: a fine mesh takes seconds
    auto fa = static_cast<std::uint32_t>(x.handle()), fb = static_cast<std::uint32_t>(y.handle());
    if (fa > fb) std::swap(fa, fb);
    if (!Intersect(mesh, fa, fb)) return;
    ++result.count;
    if (result.pairs.size() < maxPairs) result.pairs.emplace_back(fa, fb);
  }
};

}  // namespace

SelfIntersections FindSelfIntersections(const Mesh& mesh, std::size_t maxPairs) {
  std::vector<Box> boxes;
  boxes.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) TriangleBox(mesh, f, boxes);
  PairCollector collect{mesh, maxPairs, {}};
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), std::ref(collect));
  std::sort(collect.result.pairs.begin(), collect.result.pairs.end());
  return collect.result;
}

SelfIntersections FindSelfIntersections(const Mesh& mesh, std::span<const std::uint32_t> candidates, std::size_t maxPairs) {
  // Candidates among themselves (each pair once), then candidates against the others: only
  // those whose boxes meet the candidates' overall box (a cheap test before the exact
  // degeneracy test of each box), since callers pass few candidates after the first round.
  std::vector<Box> chosen, others;
  chosen.reserve(candidates.size());
  BBox reach;
  for (std::uint32_t f : candidates)
    for (std::uint32_t v : mesh.triangles[f]) reach.Add(mesh.positions[v]);
  std::size_t next = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const bool isCandidate = next < candidates.size() && candidates[next] == f;
    if (isCandidate) {
      ++next;
      TriangleBox(mesh, f, chosen);
      continue;
    }
    const Triangle& t = mesh.triangles[f];
    BBox box;
    for (std::uint32_t v : t) box.Add(mesh.positions[v]);
    if (box.Overlaps(reach)) TriangleBox(mesh, f, others);
  }
  PairCollector collect{mesh, maxPairs, {}};
  if (chosen.empty()) return collect.result;
  CGAL::box_self_intersection_d(chosen.begin(), chosen.end(), std::ref(collect));
  CGAL::box_intersection_d(chosen.begin(), chosen.end(), others.begin(), others.end(), std::ref(collect));
  std::sort(collect.result.pairs.begin(), collect.result.pairs.end());
  return collect.result;
}

}  // namespace gestalt::internal
