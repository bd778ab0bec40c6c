#include "kernel/surface/internal/caps.h"

#include <map>
#include <unordered_map>

#include "kernel/core/error.h"

namespace gestalt::internal {

void EarClip(Mesh& mesh, const std::vector<std::uint32_t>& loop, std::uint32_t faceId) {
  if (loop.size() < 3) return;
  Vec3 n = Vec3::Zero();
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = mesh.positions[loop[i]];
    const Vec3& b = mesh.positions[loop[(i + 1) % loop.size()]];
    n += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (!(n.norm() > 0.0)) throw GeometryError("cap: the boundary loop encloses no area");
  n.normalize();
  const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<Vec2> p;
  for (std::uint32_t v : loop) p.emplace_back(mesh.positions[v].dot(e1), mesh.positions[v].dot(e2));
  std::vector<std::size_t> idx(loop.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  auto cross = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  std::size_t guard = 0;
  while (idx.size() > 3) {
    bool clipped = false;
    // Prefer the ear with the best shape (largest minimum angle proxy): take the first convex
    // ear that contains no other vertex, scanning from a rotating start.
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i0 = idx[(k + idx.size() - 1) % idx.size()], i1 = idx[k], i2 = idx[(k + 1) % idx.size()];
      const double c = cross(p[i0], p[i1], p[i2]);
      if (c <= 0.0) continue;  // reflex or degenerate
      bool inside = false;
      for (std::size_t j : idx) {
        if (j == i0 || j == i1 || j == i2) continue;
        if (p[j] == p[i0] || p[j] == p[i1] || p[j] == p[i2]) continue;
        if (cross(p[i0], p[i1], p[j]) >= 0.0 && cross(p[i1], p[i2], p[j]) >= 0.0 && cross(p[i2], p[i0], p[j]) >= 0.0) {
          inside = true;
          break;
        }
      }
      if (inside) continue;
      mesh.triangles.push_back({loop[i0], loop[i1], loop[i2]});
      if (mesh.faceIds.size() + 1 == mesh.triangles.size()) mesh.faceIds.push_back(faceId);
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) {
      // Only degenerate (collinear) ears remain: drop a collinear vertex if there is one.
      bool dropped = false;
      for (std::size_t k = 0; k < idx.size() && !dropped; ++k) {
        const std::size_t i0 = idx[(k + idx.size() - 1) % idx.size()], i1 = idx[k], i2 = idx[(k + 1) % idx.size()];
        if (cross(p[i0], p[i1], p[i2]) == 0.0) {
          idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
          dropped = true;
        }
      }
      if (!dropped || ++guard > loop.size()) throw GeometryError("cap: the boundary loop is not a simple polygon");
    }
  }
  if (cross(p[idx[0]], p[idx[1]], p[idx[2]]) != 0.0) {
    mesh.triangles.push_back({loop[idx[0]], loop[idx[1]], loop[idx[2]]});
    if (mesh.faceIds.size() + 1 == mesh.triangles.size()) mesh.faceIds.push_back(faceId);
  }
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> BoundaryEdges(const Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++count[std::minmax(a, b)];
    }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (count[std::minmax(a, b)] == 1) out.emplace_back(a, b);
    }
  return out;
}

std::vector<std::vector<std::uint32_t>> ReversedBoundaryChains(
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  // Reversed: b -> a.
  std::unordered_map<std::uint32_t, std::uint32_t> next;
  std::unordered_map<std::uint32_t, int> indeg;
  for (const auto& [a, b] : edges) {
    next[b] = a;
    ++indeg[a];
  }
  std::vector<std::vector<std::uint32_t>> out;
  std::unordered_map<std::uint32_t, bool> used;
  // Open chains first (start where nothing comes in).
  for (const auto& [a, b] : edges) {
    if (indeg.count(b) || used[b]) continue;
    std::vector<std::uint32_t> c{b};
    used[b] = true;
    std::uint32_t x = b;
    while (next.count(x) && !used[next[x]]) {
      x = next[x];
      used[x] = true;
      c.push_back(x);
    }
    out.push_back(std::move(c));
  }
  for (const auto& [a, b] : edges) {
    if (used[b]) continue;
    std::vector<std::uint32_t> c{b};
    used[b] = true;
    std::uint32_t x = b;
    while (next.count(x) && !used[next[x]]) {
      x = next[x];
      used[x] = true;
      c.push_back(x);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace gestalt::internal
