#include "kernel/procedural/particle_collider.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/procedural/terrain.h"

namespace gestalt {
namespace {

constexpr std::uint32_t kLeafSize = 4;
// Barycentric slack (relative): a chord through an edge or corner shared by two triangles
// meets at least one of them despite rounding.
constexpr double kBarycentricSlack = 1e-12;

// Slab test of the segment a + s d, s in [0, sMax], against the box.
bool SegmentMeetsBox(const Vec3& a, const Vec3& d, double sMax, const BBox& box) {
  double lo = 0.0, hi = sMax;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (a[i] < box.min[i] || a[i] > box.max[i]) return false;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (box.min[i] - a[i]) * inv, t1 = (box.max[i] - a[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

}  // namespace

ParticleCollider::ParticleCollider(const Mesh& mesh) {
  if (mesh.triangles.empty()) throw InvalidInput("ParticleCollider: the mesh has no triangles");
  BBox all;
  for (const auto& t : mesh.triangles) {
    for (std::uint32_t v : t) {
      if (v >= mesh.positions.size()) {
        throw InvalidInput("ParticleCollider: vertex index " + std::to_string(v) + " out of range (" +
                           std::to_string(mesh.positions.size()) + " vertices)");
      }
    }
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    if (!a.allFinite() || !b.allFinite() || !c.allFinite()) throw InvalidInput("ParticleCollider: non-finite vertex");
    const Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 0.0)) continue;
    tris_.push_back({a, b - a, c - a, n / len});
    all.Add(a);
    all.Add(b);
    all.Add(c);
  }
  if (tris_.empty()) throw InvalidInput("ParticleCollider: every triangle of the mesh is degenerate");
  scale_ = all.Diagonal();
  nodes_.reserve(2 * tris_.size() / kLeafSize + 2);
  Build(0, static_cast<std::uint32_t>(tris_.size()), 0);
}

std::shared_ptr<const ParticleCollider> ParticleCollider::FromSolid(const Solid& solid) {
  return std::make_shared<const ParticleCollider>(solid.ToMesh());
}

std::shared_ptr<const ParticleCollider> ParticleCollider::FromTerrain(const TerrainTessellated& terrain) {
  Mesh surface;
  surface.positions = terrain.mesh.positions;
  for (std::size_t i = 0; i < terrain.mesh.triangles.size(); ++i) {
    if (terrain.mesh.faceIds.empty() || terrain.mesh.faceIds[i] == 0) surface.triangles.push_back(terrain.mesh.triangles[i]);
  }
  return std::make_shared<const ParticleCollider>(surface);
}

std::uint32_t ParticleCollider::Build(std::uint32_t first, std::uint32_t count, int depth) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  BBox box, centroids;
  for (std::uint32_t i = first; i < first + count; ++i) {
    const Tri& t = tris_[i];
    box.Add(t.a);
    box.Add(Vec3(t.a + t.e1));
    box.Add(Vec3(t.a + t.e2));
    centroids.Add(Vec3(t.a + (t.e1 + t.e2) / 3.0));
  }
  nodes_[id].box = box;
  if (count <= kLeafSize || depth > 60) {
    nodes_[id].first = first;
    nodes_[id].count = count;
    return id;
  }
  int axis = 0;
  const Vec3 size = centroids.Size();
  if (size.y() > size[axis]) axis = 1;
  if (size.z() > size[axis]) axis = 2;
  const std::uint32_t mid = first + count / 2;
  std::nth_element(tris_.begin() + first, tris_.begin() + mid, tris_.begin() + first + count,
                   [axis](const Tri& p, const Tri& q) {
                     return (3.0 * p.a + p.e1 + p.e2)[axis] < (3.0 * q.a + q.e1 + q.e2)[axis];
                   });
  const std::uint32_t left = Build(first, mid - first, depth + 1);
  const std::uint32_t right = Build(mid, first + count - mid, depth + 1);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

std::optional<ChordHit> ParticleCollider::FirstHit(const Vec3& a, const Vec3& b) const {
  const Vec3 d = b - a;
  std::optional<ChordHit> best;
  double sBest = 1.0;
  std::uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!SegmentMeetsBox(a, d, sBest, node.box)) continue;
    if (node.count == 0) {
      stack[top++] = node.left;
      stack[top++] = node.right;
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      // Moeller-Trumbore with a slack on the barycentric range.
      const Tri& t = tris_[i];
      const Vec3 p = d.cross(t.e2);
      const double det = t.e1.dot(p);
      if (det == 0.0) continue;  // chord parallel to the plane
      const double inv = 1.0 / det;
      const Vec3 q = a - t.a;
      const double u = q.dot(p) * inv;
      if (u < -kBarycentricSlack || u > 1.0 + kBarycentricSlack) continue;
      const Vec3 r = q.cross(t.e1);
      const double v = d.dot(r) * inv;
      if (v < -kBarycentricSlack || u + v > 1.0 + kBarycentricSlack) continue;
      const double s = t.e2.dot(r) * inv;
      if (s < 0.0 || s > sBest || (best && s == sBest)) continue;
      sBest = s;
      best = ChordHit{s, t.normal};
    }
  }
  return best;
}

}  // namespace gestalt
