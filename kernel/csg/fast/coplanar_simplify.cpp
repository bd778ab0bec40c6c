// SimplifyCoplanar (kernel/csg/fast/coplanar_simplify.h).
//
// A boolean on doubles cuts each input face into a fan of pieces and splits the edges it
// crosses; the pieces keep their plane id. Half-edge collapse v -> u (v's triangles re-attached
// to u, the two triangles on the edge vu dropped) removes such vertices without moving any:
//  - interior vertex (one region around v): the fan around v covers the star polygon of its
//    link; after the collapse the fan from u covers it if and only if no triangle flips (each
//    new triangle (u, w_i, w_i+1) keeps its orientation), i.e. the polygon is star-shaped from
//    u. The point set changes only by v's distance from the plane of the new triangles
//    (rounding: the region is planar by construction);
//  - boundary vertex (two regions meeting along (v, a) and (v, b), v within epsilon of the
//    segment ab): collapsing v onto a along the boundary replaces, in each region, the polygon
//    by the same polygon without its corner v: the point set changes by the triangle a v b,
//    whose height is v's distance from ab (<= epsilon).
// Orientation in a plane is decided exactly: the triangle and its replacement are projected
// along the largest axis of the old triangle's normal (an exact operation: coordinates are
// dropped, not computed) and compared with Orient2dSign (orient2d.h). The link condition (v
// and u share exactly the two apexes of the edge vu; and for a vertex of degree 3 no triangle
// on the far side would be duplicated) keeps the mesh a closed 2-manifold.
#include "kernel/csg/fast/coplanar_simplify.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <utility>

#include "kernel/core/error.h"
#include "kernel/csg/fast/orient2d.h"

namespace gestalt::internal {
namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

class Simplifier {
 public:
  Simplifier(Mesh& mesh, std::vector<std::uint32_t>& planeIds, double epsilon, const std::vector<char>& keep)
      : m_(mesh), planeIds_(planeIds), epsilon_(epsilon), keep_(keep), around_(mesh.positions.size()), alive_(mesh.triangles.size(), 1), changed_(mesh.triangles.size(), 0),
        mark_(mesh.positions.size(), 0) {
    for (std::uint32_t t = 0; t < m_.triangles.size(); ++t)
      for (std::uint32_t v : m_.triangles[t]) around_[v].push_back(t);
  }

  CoplanarSimplifyReport Run() {
    using Entry = std::pair<std::size_t, std::uint32_t>;  // (degree, vertex)
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (std::uint32_t v = 0; v < around_.size(); ++v)
      if (!around_[v].empty()) queue.emplace(around_[v].size(), v);
    while (!queue.empty()) {
      const auto [degree, v] = queue.top();
      queue.pop();
      if (degree != around_[v].size() || degree == 0) continue;  // stale: a newer entry exists
      if (!TryRemove(v)) continue;
      for (std::uint32_t w : link_) queue.emplace(around_[w].size(), w);
    }
    Compact();
    return report_;
  }

 private:
  std::pair<std::uint32_t, std::uint32_t> Region(std::uint32_t t) const {
    return {planeIds_[t], m_.faceIds.empty() ? 0u : m_.faceIds[t]};
  }

  // The link of v as a cycle w_0 .. w_k-1 (link_) and the triangle (v, w_i, w_i+1) of each
  // step (fan_); false unless v's triangles form one closed fan.
  bool Link(std::uint32_t v) {
    const std::vector<std::uint32_t>& tris = around_[v];
    struct Step {
      std::uint32_t from, to, tri;
    };
    std::vector<Step> steps;
    steps.reserve(tris.size());
    for (std::uint32_t t : tris) {
      const Triangle& tri = m_.triangles[t];
      const int k = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      steps.push_back({tri[(k + 1) % 3], tri[(k + 2) % 3], t});
    }
    std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) { return a.from < b.from; });
    for (std::size_t i = 1; i < steps.size(); ++i)
      if (steps[i].from == steps[i - 1].from) return false;
    link_.clear();
    fan_.clear();
    std::uint32_t w = steps.front().from;
    for (std::size_t n = 0; n < steps.size(); ++n) {
      const auto it = std::lower_bound(steps.begin(), steps.end(), w, [](const Step& s, std::uint32_t x) { return s.from < x; });
      if (it == steps.end() || it->from != w) return false;
      link_.push_back(w);
      fan_.push_back(it->tri);
      w = it->to;
    }
    return w == steps.front().from && link_.size() >= 3;
  }

  // The orientation of (p, q, r) projected along `axis` (dropped).
  int Orientation(const Vec3& p, const Vec3& q, const Vec3& r, int axis) const {
    const int x = (axis + 1) % 3, y = (axis + 2) % 3;
    return Orient2dSign(Vec2(p[x], p[y]), Vec2(q[x], q[y]), Vec2(r[x], r[y]));
  }

  // Whether collapsing v onto link_[j] keeps the link condition and flips no triangle; the
  // largest distance of v from a new triangle's plane in `distance`.
  bool CanCollapse(std::uint32_t v, std::size_t j, double& distance) {
    const std::size_t k = link_.size();
    const std::uint32_t u = link_[j];
    const std::size_t prev = (j + k - 1) % k, next = (j + 1) % k;
    ++stamp_;
    for (std::uint32_t t : around_[u])
      for (std::uint32_t w : m_.triangles[t]) mark_[w] = stamp_;
    for (std::size_t i = 0; i < k; ++i)
      if (i != prev && i != j && i != next && mark_[link_[i]] == stamp_) return false;
    if (k == 3) {  // the one triangle left, (u, w_next, w_prev), must not exist on u's far side
      for (std::uint32_t t : around_[u]) {
        const Triangle& tri = m_.triangles[t];
        if (std::find(tri.begin(), tri.end(), v) == tri.end() && std::find(tri.begin(), tri.end(), link_[prev]) != tri.end() &&
            std::find(tri.begin(), tri.end(), link_[next]) != tri.end())
          return false;
      }
    }
    const std::vector<Vec3>& p = m_.positions;
    distance = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      if (i == prev || i == j) continue;  // the two triangles on the edge vu go
      const Vec3& a = p[link_[i]];
      const Vec3& b = p[link_[(i + 1) % k]];
      const Vec3 n = (a - p[v]).cross(b - p[v]);
      int axis = 0;
      n.cwiseAbs().maxCoeff(&axis);
      const int before = Orientation(p[v], a, b, axis);
      if (before == 0 || Orientation(p[u], a, b, axis) != before) return false;
      const Vec3 m = (a - p[u]).cross(b - p[u]);
      distance = std::max(distance, std::abs(m.dot(p[v] - p[u])) / m.norm());
    }
    return true;
  }

  bool TryRemove(std::uint32_t v) {
    if (!keep_.empty() && keep_[v]) return false;
    if (!Link(v)) return false;
    const std::size_t k = link_.size();
    std::vector<std::size_t> boundary;  // i where the edge (v, w_i) separates two regions
    for (std::size_t i = 0; i < k; ++i)
      if (Region(fan_[(i + k - 1) % k]) != Region(fan_[i])) boundary.push_back(i);
    std::vector<std::size_t> candidates;
    double lineDistance = 0.0;
    if (boundary.empty()) {
      candidates.resize(k);
      for (std::size_t i = 0; i < k; ++i) candidates[i] = i;
      std::sort(candidates.begin(), candidates.end(),
                [&](std::size_t a, std::size_t b) { return around_[link_[a]].size() < around_[link_[b]].size(); });
    } else if (boundary.size() == 2) {
      const Vec3& a = m_.positions[link_[boundary[0]]];
      const Vec3& b = m_.positions[link_[boundary[1]]];
      const Vec3& x = m_.positions[v];
      const Vec3 ab = b - a;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0.0 ? (x - a).dot(ab) / len2 : -1.0;
      if (!(t > 0.0 && t < 1.0)) return false;
      lineDistance = (x - (a + t * ab)).norm();
      if (lineDistance > epsilon_) return false;
      candidates = {boundary[0], boundary[1]};
    } else {
      return false;
    }
    for (std::size_t j : candidates) {
      double planeDistance = 0.0;
      if (!CanCollapse(v, j, planeDistance)) continue;
      Collapse(v, j);
      (boundary.empty() ? report_.interiorRemoved : report_.boundaryRemoved) += 1;
      report_.maxDistance = std::max({report_.maxDistance, planeDistance, lineDistance});
      return true;
    }
    return false;
  }

  void Collapse(std::uint32_t v, std::size_t j) {
    const std::size_t k = link_.size();
    const std::uint32_t u = link_[j];
    const std::uint32_t gone[2] = {fan_[(j + k - 1) % k], fan_[j]};
    for (std::uint32_t t : gone) {
      alive_[t] = 0;
      for (std::uint32_t w : m_.triangles[t]) {
        std::vector<std::uint32_t>& a = around_[w];
        a.erase(std::remove(a.begin(), a.end(), t), a.end());
      }
    }
    for (std::uint32_t t : around_[v]) {
      for (std::uint32_t& w : m_.triangles[t])
        if (w == v) w = u;
      around_[u].push_back(t);
      changed_[t] = 1;
    }
    around_[v].clear();
  }

  void Compact() {
    std::vector<std::uint32_t> index(m_.positions.size(), kNone);
    std::size_t n = 0;
    const bool ids = !m_.faceIds.empty();
    for (std::size_t t = 0; t < m_.triangles.size(); ++t) {
      if (!alive_[t]) continue;
      if (changed_[t]) report_.changed.push_back(static_cast<std::uint32_t>(n));
      m_.triangles[n] = m_.triangles[t];
      planeIds_[n] = planeIds_[t];
      if (ids) m_.faceIds[n] = m_.faceIds[t];
      ++n;
    }
    m_.triangles.resize(n);
    planeIds_.resize(n);
    if (ids) m_.faceIds.resize(n);
    for (const Triangle& t : m_.triangles)
      for (std::uint32_t v : t) index[v] = 0;
    const bool normals = !m_.normals.empty();
    std::uint32_t kept = 0;
    for (std::size_t v = 0; v < m_.positions.size(); ++v) {
      if (index[v] == kNone) continue;
      index[v] = kept;
      m_.positions[kept] = m_.positions[v];
      if (normals) m_.normals[kept] = m_.normals[v];
      ++kept;
    }
    m_.positions.resize(kept);
    if (normals) m_.normals.resize(kept);
    for (Triangle& t : m_.triangles)
      for (std::uint32_t& v : t) v = index[v];
  }

  Mesh& m_;
  std::vector<std::uint32_t>& planeIds_;
  double epsilon_;
  const std::vector<char>& keep_;
  std::vector<std::vector<std::uint32_t>> around_;  // vertex -> its live triangles
  std::vector<char> alive_, changed_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  std::vector<std::uint32_t> link_, fan_;
  CoplanarSimplifyReport report_;
};

}  // namespace

CoplanarSimplifyReport SimplifyCoplanar(Mesh& mesh, std::vector<std::uint32_t>& planeIds, double epsilon,
                                        const std::vector<char>& keep) {
  mesh.CheckIndices("SimplifyCoplanar");
  if (planeIds.size() != mesh.triangles.size()) {
    throw InvalidInput("SimplifyCoplanar: " + std::to_string(planeIds.size()) + " plane ids for " +
                       std::to_string(mesh.triangles.size()) + " triangles");
  }
  if (!(epsilon >= 0.0)) throw InvalidInput("SimplifyCoplanar: epsilon must be >= 0");
  if (!keep.empty() && keep.size() != mesh.positions.size())
    throw InvalidInput("SimplifyCoplanar: " + std::to_string(keep.size()) + " keep marks for " +
                       std::to_string(mesh.positions.size()) + " vertices");
  return Simplifier(mesh, planeIds, epsilon, keep).Run();
}

}  // namespace gestalt::internal
