// The canonical order of a mesh (canonical_order.h).
#include "kernel/csg/internal/canonical_order.h"

#include <algorithm>
#include <tuple>

namespace gestalt::internal {

std::vector<std::uint32_t> CanonicalizeOrder(Mesh& m, std::vector<char>* moved) {
  const std::size_t n = m.positions.size();
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  auto less = [](const Vec3& p, const Vec3& q) { return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z()); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return less(m.positions[a], m.positions[b]) || (m.positions[a] == m.positions[b] && a < b);
  });
  std::vector<char> twin(n, 0);
  bool anyTwin = false;
  for (std::size_t k = 1; k < n; ++k)
    if (m.positions[order[k]] == m.positions[order[k - 1]]) {
      twin[order[k]] = twin[order[k - 1]] = 1;
      anyTwin = true;
    }
  if (anyTwin) {
    std::vector<std::vector<Vec3>> neighbours(n);
    for (const Triangle& t : m.triangles)
      for (int c = 0; c < 3; ++c)
        if (twin[t[c]]) {
          neighbours[t[c]].push_back(m.positions[t[(c + 1) % 3]]);
          neighbours[t[c]].push_back(m.positions[t[(c + 2) % 3]]);
        }
    for (std::vector<Vec3>& v : neighbours) std::sort(v.begin(), v.end(), less);
    for (std::size_t i = 0; i < n;) {
      std::size_t j = i + 1;
      while (j < n && m.positions[order[j]] == m.positions[order[i]]) ++j;
      std::stable_sort(order.begin() + i, order.begin() + j, [&](std::uint32_t a, std::uint32_t b) {
        return std::lexicographical_compare(neighbours[a].begin(), neighbours[a].end(), neighbours[b].begin(), neighbours[b].end(), less);
      });
      i = j;
    }
  }
  std::vector<std::uint32_t> index(n);
  std::vector<Vec3> positions(n);
  std::vector<char> movedSorted(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    index[order[k]] = k;
    positions[k] = m.positions[order[k]];
    if (moved) movedSorted[k] = (*moved)[order[k]];
  }
  m.positions = std::move(positions);
  if (moved) *moved = std::move(movedSorted);
  std::vector<std::tuple<Triangle, std::uint32_t, std::uint32_t>> faces(m.triangles.size());
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f) {
    Triangle t = {index[m.triangles[f][0]], index[m.triangles[f][1]], index[m.triangles[f][2]]};
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};  // same orientation
    faces[f] = {t, m.faceIds.empty() ? 0u : m.faceIds[f], f};
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::uint32_t> from(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    m.triangles[f] = std::get<0>(faces[f]);
    if (!m.faceIds.empty()) m.faceIds[f] = std::get<1>(faces[f]);
    from[f] = std::get<2>(faces[f]);
  }
  return from;
}


}  // namespace gestalt::internal
