// CGAL behind the renderer's own types: see exact_geometry.h. CGAL's headers compile slowly,
// so this is the only file of gestalt_render that includes them.
#include "render/internal/exact_geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <tuple>

#include "render/internal/predicates.h"

namespace gestalt::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
using P3 = K::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, std::size_t, CGAL::Box_intersection_d::ID_EXPLICIT>;

P3 ToCgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

bool Collinear(const Vec3 t[3]) {
  return Orient2d({t[0].x(), t[0].y()}, {t[1].x(), t[1].y()}, {t[2].x(), t[2].y()}) == 0 &&
         Orient2d({t[0].y(), t[0].z()}, {t[1].y(), t[1].z()}, {t[2].y(), t[2].z()}) == 0 &&
         Orient2d({t[0].z(), t[0].x()}, {t[1].z(), t[1].x()}, {t[2].z(), t[2].x()}) == 0;
}

int Sign(CGAL::Orientation o) { return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0); }

std::vector<Box> Boxes(const Mesh& mesh) {
  std::vector<Box> boxes;
  boxes.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const Vec3& p = mesh.positions[t[0]];
    const Vec3& q = mesh.positions[t[1]];
    const Vec3& r = mesh.positions[t[2]];
    const Vec3 lo = p.cwiseMin(q).cwiseMin(r);
    const Vec3 hi = p.cwiseMax(q).cwiseMax(r);
    double l[3] = {lo.x(), lo.y(), lo.z()};
    double h[3] = {hi.x(), hi.y(), hi.z()};
    boxes.emplace_back(l, h, f);
  }
  return boxes;
}

// The part of triangle x on the plane of triangle y, as two points (a segment, possibly a
// point), given the exact sides s[k] of x's corners; false when x misses the plane.
bool CrossSection(const Vec3 x[3], const int s[3], const Vec3 y[3], Vec3 out[2]) {
  const Vec3 n = (y[1] - y[0]).cross(y[2] - y[0]);
  int count = 0;
  for (int k = 0; k < 3 && count < 2; ++k) {
    if (s[k] == 0) out[count++] = x[k];
  }
  for (int k = 0; k < 3 && count < 2; ++k) {
    const int j = (k + 1) % 3;
    if (s[k] * s[j] < 0) {
      const double dk = n.dot(x[k] - y[0]), dj = n.dot(x[j] - y[0]);
      const double t = dk - dj != 0.0 ? std::clamp(dk / (dk - dj), 0.0, 1.0) : 0.5;
      out[count++] = x[k] + t * (x[j] - x[k]);
    }
  }
  if (count == 1) out[1] = out[0];
  return count > 0;
}

// The edge k (corners k, k + 1 mod 3) whose two corners have side 0 while the third has not,
// or -1.
std::int8_t EdgeInPlane(const int s[3]) {
  for (int k = 0; k < 3; ++k)
    if (s[k] == 0 && s[(k + 1) % 3] == 0 && s[(k + 2) % 3] != 0) return static_cast<std::int8_t>(k);
  return -1;
}

// The segment where two non-coplanar triangles cross (Moeller's interval method, 1997): each
// triangle's section by the other's plane lies on the planes' common line; the overlap of the
// two sections is the result. Side tests are exact (orient3d), the points rounded once. False
// for no contact, a single point, or coplanar triangles. edgeA / edgeB: the edge of a / b that
// lies in the other's plane (two corners exactly on it), or -1.
bool CrossSegment(const Vec3 a[3], const Vec3 b[3], Vec3& p, Vec3& q, std::int8_t& edgeA, std::int8_t& edgeB) {
  int sb[3], sa[3];
  for (int k = 0; k < 3; ++k) sb[k] = Orient3d(a[0], a[1], a[2], b[k]);
  if ((sb[0] > 0 && sb[1] > 0 && sb[2] > 0) || (sb[0] < 0 && sb[1] < 0 && sb[2] < 0)) return false;
  if (sb[0] == 0 && sb[1] == 0 && sb[2] == 0) return false;  // coplanar: an area, not a curve
  for (int k = 0; k < 3; ++k) sa[k] = Orient3d(b[0], b[1], b[2], a[k]);
  if ((sa[0] > 0 && sa[1] > 0 && sa[2] > 0) || (sa[0] < 0 && sa[1] < 0 && sa[2] < 0)) return false;
  Vec3 ca[2], cb[2];
  if (!CrossSection(a, sa, b, ca) || !CrossSection(b, sb, a, cb)) return false;
  const Vec3 dir = (a[1] - a[0]).cross(a[2] - a[0]).cross((b[1] - b[0]).cross(b[2] - b[0]));
  double ta0 = dir.dot(ca[0]), ta1 = dir.dot(ca[1]), tb0 = dir.dot(cb[0]), tb1 = dir.dot(cb[1]);
  if (ta0 > ta1) std::swap(ta0, ta1), std::swap(ca[0], ca[1]);
  if (tb0 > tb1) std::swap(tb0, tb1), std::swap(cb[0], cb[1]);
  const double lo = std::max(ta0, tb0), hi = std::min(ta1, tb1);
  if (!(lo < hi)) return false;
  edgeA = EdgeInPlane(sa);
  edgeB = EdgeInPlane(sb);
  p = ta0 >= tb0 ? ca[0] : cb[0];
  q = ta1 <= tb1 ? ca[1] : cb[1];
  return p != q;
}

}  // namespace

int Orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c) {
  return Sign(CGAL::orientation(P2(a.x(), a.y()), P2(b.x(), b.y()), P2(c.x(), c.y())));
}

int Orient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return Sign(CGAL::orientation(ToCgal(a), ToCgal(b), ToCgal(c), ToCgal(d)));
}

std::vector<IntersectionPiece> IntersectObjects(const std::vector<const Mesh*>& objects) {
  std::vector<IntersectionPiece> pieces;
  std::vector<std::vector<Box>> boxes(objects.size());
  std::vector<BBox> bounds(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    boxes[i] = Boxes(*objects[i]);
    bounds[i] = objects[i]->Bounds();
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (std::size_t j = i + 1; j < objects.size(); ++j) {
      if (boxes[i].empty() || boxes[j].empty() || !bounds[i].Overlaps(bounds[j])) continue;
      const Mesh& mi = *objects[i];
      const Mesh& mj = *objects[j];
      auto report = [&](const Box& bi, const Box& bj) {
        const Triangle& fi = mi.triangles[bi.handle()];
        const Triangle& fj = mj.triangles[bj.handle()];
        const Vec3 ti[3] = {mi.positions[fi[0]], mi.positions[fi[1]], mi.positions[fi[2]]};
        const Vec3 tj[3] = {mj.positions[fj[0]], mj.positions[fj[1]], mj.positions[fj[2]]};
        if (Collinear(ti) || Collinear(tj)) return;
        Vec3 p, q;
        std::int8_t edgeI, edgeJ;
        if (!CrossSegment(ti, tj, p, q, edgeI, edgeJ)) return;
        pieces.push_back({p, q, static_cast<std::uint32_t>(i),
                          static_cast<std::uint32_t>(bi.handle()), static_cast<std::uint32_t>(j),
                          static_cast<std::uint32_t>(bj.handle()), edgeI, edgeJ});
      };
      // box_intersection_d reorders its inputs; copies keep ours intact.
      std::vector<Box> a = boxes[i];
      std::vector<Box> b = boxes[j];
      CGAL::box_intersection_d(a.begin(), a.end(), b.begin(), b.end(), report);
    }
  }
  // A segment along an edge shared by two triangles of one object comes once from each.
  auto key = [](const IntersectionPiece& p) {
    const bool swap = std::lexicographical_compare(p.b.data(), p.b.data() + 3, p.a.data(), p.a.data() + 3);
    const Vec3& lo = swap ? p.b : p.a;
    const Vec3& hi = swap ? p.a : p.b;
    return std::make_tuple(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
  };
  std::stable_sort(pieces.begin(), pieces.end(), [&](const IntersectionPiece& x, const IntersectionPiece& y) { return key(x) < key(y); });
  pieces.erase(std::unique(pieces.begin(), pieces.end(),
                           [&](const IntersectionPiece& x, const IntersectionPiece& y) { return key(x) == key(y); }),
               pieces.end());
  return pieces;
}

}  // namespace gestalt::internal
