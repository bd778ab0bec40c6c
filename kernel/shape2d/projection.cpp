#include "kernel/shape2d/projection.h"

#include <map>
#include <utility>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

using Edge = std::pair<std::uint32_t, std::uint32_t>;

Edge Key(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

// The section by z = 0 with vertices at z = 0 on the side `zeroAbove` says.
std::vector<Contour2d> Section(const Mesh& m, bool zeroAbove) {
  auto above = [&](std::uint32_t v) { return zeroAbove ? m.positions[v].z() >= 0.0 : m.positions[v].z() > 0.0; };
  auto crossing = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = m.positions[a], &q = m.positions[b];
    if (p.z() == 0.0) return Vec2(p.x(), p.y());
    if (q.z() == 0.0) return Vec2(q.x(), q.y());
    const double t = p.z() / (p.z() - q.z());
    return Vec2(p.x() + t * (q.x() - p.x()), p.y() + t * (q.y() - p.y()));
  };
  // Each crossing triangle gives a segment from the edge it leaves the upper side by to the
  // edge it enters it by; with the solid outward, that runs counter-clockwise around the inside.
  std::map<Edge, Edge> next;
  for (const Triangle& t : m.triangles) {
    Edge from{0, 0}, to{0, 0};
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (above(a) && !above(b)) from = Key(a, b), found |= 1;
      if (!above(a) && above(b)) to = Key(a, b), found |= 2;
    }
    if (found == 3) next[from] = to;
  }
  std::vector<Contour2d> loops;
  while (!next.empty()) {
    Contour2d loop;
    Edge e = next.begin()->first;
    for (;;) {
      auto it = next.find(e);
      if (it == next.end()) break;  // open only for a mesh that is not closed
      loop.push_back(crossing(e.first, e.second));
      e = it->second;
      next.erase(it);
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace

Shape2d Projection(const Solid& solid, bool cut, const Grid2d& grid) {
  const Mesh& m = solid.ToMesh();
  if (m.Empty()) return {};
  if (cut) {
    // Crossing the plane transversally, both sections are the same loops: those, unsnapped,
    // vertex for vertex what OpenSCAD's Nef cut gives.
    bool onPlane = false;
    for (const Vec3& p : m.positions) onPlane |= p.z() == 0.0;
    if (!onPlane) return Shape2d(Section(m, true));
    std::vector<Contour2d> both = Section(m, true);
    for (Contour2d& c : Section(m, false)) both.push_back(std::move(c));
    return Shape2d(std::move(both)).Normalized(grid);
  }
  std::vector<Contour2d> shadow;
  for (const Triangle& t : m.triangles) {
    Contour2d c;
    for (std::uint32_t v : t) c.emplace_back(m.positions[v].x(), m.positions[v].y());
    const double area = (c[1] - c[0]).x() * (c[2] - c[0]).y() - (c[1] - c[0]).y() * (c[2] - c[0]).x();
    if (area == 0.0) continue;
    if (area < 0.0) std::swap(c[1], c[2]);
    shadow.push_back(std::move(c));
  }
  return Shape2d(std::move(shadow)).Normalized(grid);
}

}  // namespace gestalt
