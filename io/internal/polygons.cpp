#include "io/internal/polygons.h"

#include <algorithm>
#include <cmath>

#include "kernel/core/error.h"
#include "kernel/shape2d/internal/triangulate.h"

namespace gestalt::internal {

Vec3 NewellNormal(const std::vector<Vec3>& p, const std::uint32_t* face, std::size_t n) {
  Vec3 normal = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& a = p[face[i]];
    const Vec3& b = p[face[(i + 1) % n]];
    normal += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  return normal;
}

namespace {

// The corners relative to the first, scaled by a power of two (exactly) to unit size: the
// products of the tests below neither underflow (a 1e-150 polygon) nor overflow (1e300).
std::vector<Vec3> UnitCorners(const std::vector<Vec3>& p, const std::uint32_t* face, std::size_t n) {
  double big = 0.0;
  for (std::size_t k = 1; k < n; ++k) big = std::max(big, (p[face[k]] - p[face[0]]).cwiseAbs().maxCoeff());
  int e = 0;
  if (big > 0.0 && std::isfinite(big)) std::frexp(big, &e);
  const double s = std::ldexp(1.0, -e);
  std::vector<Vec3> q;
  for (std::size_t k = 0; k < n; ++k) q.push_back((p[face[k]] - p[face[0]]) * s);
  return q;
}

}  // namespace

std::optional<std::vector<Triangle>> TriangulatePolygon(const std::vector<Vec3>& points, const std::uint32_t* corners, std::size_t n,
                                                        const Vec3& givenNormal, bool fanWhenConvex) {
  // At unit size; `givenNormal` gives only the side (its size may have under- or overflowed).
  const std::vector<Vec3> p = UnitCorners(points, corners, n);
  std::vector<std::uint32_t> index(n);
  for (std::uint32_t k = 0; k < n; ++k) index[k] = k;
  const std::uint32_t* face = index.data();
  Vec3 normal = NewellNormal(p, face, n);
  if (normal.dot(givenNormal) < 0.0) normal = -normal;
  if (!(normal.squaredNorm() > 0.0) || !normal.allFinite()) return std::nullopt;
  std::vector<Triangle> out;
  bool convex = fanWhenConvex;
  for (std::size_t k = 0; k < n && convex; ++k) {
    const Vec3 &a = p[face[k]], &b = p[face[(k + 1) % n]], &c = p[face[(k + 2) % n]];
    convex = (b - a).cross(c - b).dot(normal) > 0.0;
  }
  if (convex) {
    for (std::uint32_t k = 1; k + 1 < n; ++k) out.push_back({0, k, k + 1});
    return out;
  }
  const Vec3 unit = normal.normalized();
  const Vec3 u = (std::fabs(unit.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(unit).normalized();
  const Vec3 v = unit.cross(u);
  std::vector<Vec2> flat;
  for (std::size_t k = 0; k < n; ++k) flat.emplace_back(p[face[k]].dot(u), p[face[k]].dot(v));
  for (const Vec2& f : flat)
    if (!f.allFinite()) return std::nullopt;
  std::vector<std::array<std::uint32_t, 3>> tris;
  try {
    tris = TriangulateContours({flat});  // counter-clockwise in (u, v), so about `normal`
  } catch (const GeometryError&) {
    return std::nullopt;  // a crossing needs a vertex the polygon does not have
  }
  // A simple polygon of n corners has exactly n - 2 triangles, all of positive area, whose
  // areas sum to the polygon's: anything else crosses or touches itself.
  double area = 0.0, sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) area += flat[k].x() * flat[(k + 1) % n].y() - flat[(k + 1) % n].x() * flat[k].y();
  for (const auto& t : tris) {
    const Vec2 e1 = flat[t[1]] - flat[t[0]], e2 = flat[t[2]] - flat[t[0]];
    const double twice = e1.x() * e2.y() - e1.y() * e2.x();
    if (!(twice > 0.0)) return std::nullopt;
    sum += twice;
  }
  if (tris.size() != n - 2 || std::fabs(sum - area) > 1e-9 * std::fabs(area)) return std::nullopt;
  for (const auto& t : tris) out.push_back({t[0], t[1], t[2]});
  return out;
}

void PolygonCollector::Add(const std::uint32_t* corners, std::size_t n, std::uint64_t where) {
  if (n > 3 && !withIds_) StartIds();
  if (n > 3) {
    pending_.push_back({mesh_.triangles.size(), corners_.size(), static_cast<std::uint32_t>(n), where});
    corners_.insert(corners_.end(), corners, corners + n);
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    mesh_.triangles.push_back({corners[0], corners[k], corners[k + 1]});
    if (withIds_) mesh_.faceIds.push_back(polygons_);
  }
  ++polygons_;
}

void PolygonCollector::Finish(const std::function<void(std::uint64_t, const std::string&)>& fail) {
  for (const Pending& q : pending_) {
    const std::uint32_t* face = corners_.data() + q.firstCorner;
    const std::vector<Vec3> unit = UnitCorners(mesh_.positions, face, q.count);
    std::vector<std::uint32_t> order(q.count);
    for (std::uint32_t k = 0; k < q.count; ++k) order[k] = k;
    const Vec3 normal = NewellNormal(unit, order.data(), q.count);
    bool repeats = false;  // a corner listed twice in a row: the fan's degenerate triangle stays, as before
    for (std::uint32_t k = 0; k < q.count; ++k) repeats |= mesh_.positions[face[k]] == mesh_.positions[face[(k + 1) % q.count]];
    // A repeated corner, or all corners on a line: the fan stays (validation reports its
    // degenerate triangles). No area with corners off a line: lobes that cancel (a bow tie).
    if (repeats) continue;
    if (normal == Vec3::Zero()) {
      bool collinear = true;
      for (std::uint32_t k = 2; k < q.count && collinear; ++k) {
        collinear = unit[1].cross(unit[k]) == Vec3::Zero();
      }
      if (collinear) continue;
    }
    if (normal == Vec3::Zero()) {
      fail(q.where, "a polygon of " + std::to_string(q.count) + " corners crosses itself (its lobes' areas cancel)");
      return;  // `fail` throws
    }
    const std::optional<std::vector<Triangle>> tris = TriangulatePolygon(mesh_.positions, face, q.count, normal);
    if (!tris) {
      fail(q.where, "a polygon of " + std::to_string(q.count) + " corners crosses itself (in its best-fit plane); no triangulation covers it");
      return;  // `fail` throws
    }
    for (std::size_t k = 0; k < tris->size(); ++k) {
      const Triangle& t = (*tris)[k];
      mesh_.triangles[q.firstTriangle + k] = {face[t[0]], face[t[1]], face[t[2]]};
    }
  }
  pending_.clear();
  corners_.clear();
}

void PolygonCollector::StartIds() {
  withIds_ = true;
  mesh_.faceIds.reserve(mesh_.triangles.capacity());
  for (std::uint32_t i = 0; i < mesh_.triangles.size(); ++i) mesh_.faceIds.push_back(i);
}

}  // namespace gestalt::internal
