#include "kernel/mesh/internal/topology.h"

#include <algorithm>
#include <numeric>

namespace gestalt::internal {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t Find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Unite(std::uint32_t a, std::uint32_t b) { parent[Find(a)] = Find(b); }
};

}  // namespace

EdgeTable BuildEdgeTable(const Mesh& mesh) {
  EdgeTable t;
  t.uses.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& tri = mesh.triangles[f];
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t a = tri[i], b = tri[(i + 1) % 3];
      if (a == b) continue;
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      t.uses.push_back({(std::uint64_t{lo} << 32) | hi, static_cast<std::uint32_t>(f), a < b});
    }
  }
  std::sort(t.uses.begin(), t.uses.end(),
            [](const EdgeUse& x, const EdgeUse& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  for (std::size_t i = 0; i < t.uses.size(); ++i) {
    if (i == 0 || t.uses[i].key != t.uses[i - 1].key) t.start.push_back(static_cast<std::uint32_t>(i));
  }
  t.start.push_back(static_cast<std::uint32_t>(t.uses.size()));
  if (t.uses.empty()) t.start.clear();
  return t;
}

std::vector<std::uint32_t> NonManifoldVertices(const Mesh& mesh) {
  // Incident triangles per vertex (CSR), then union the triangles around v that share a
  // second vertex w (an edge v-w). More than one group: the fans only touch at v.
  const std::size_t n = mesh.positions.size();
  std::vector<std::uint32_t> offset(n + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (std::uint32_t v : t) ++offset[v + 1];
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  std::vector<std::uint32_t> incident(offset[n]);
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (std::uint32_t v : mesh.triangles[f]) incident[fill[v]++] = static_cast<std::uint32_t>(f);

  std::vector<std::uint32_t> result;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes;  // (other vertex, local triangle)
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t begin = offset[v], count = offset[v + 1] - offset[v];
    if (count <= 1) continue;
    spokes.clear();
    for (std::uint32_t i = 0; i < count; ++i) {
      const Triangle& t = mesh.triangles[incident[begin + i]];
      for (std::uint32_t w : t)
        if (w != v) spokes.emplace_back(w, i);
    }
    std::sort(spokes.begin(), spokes.end());
    UnionFind uf(count);
    for (std::size_t k = 1; k < spokes.size(); ++k) {
      if (spokes[k].first == spokes[k - 1].first) uf.Unite(spokes[k].second, spokes[k - 1].second);
    }
    const std::uint32_t root = uf.Find(0);
    for (std::uint32_t i = 1; i < count; ++i) {
      if (uf.Find(i) != root) {
        result.push_back(v);
        break;
      }
    }
  }
  return result;
}

Components TriangleComponents(const Mesh& mesh) {
  UnionFind uf(mesh.positions.size());
  for (const Triangle& t : mesh.triangles) {
    uf.Unite(t[0], t[1]);
    uf.Unite(t[1], t[2]);
  }
  Components c;
  c.ofTriangle.resize(mesh.triangles.size());
  std::vector<std::uint32_t> idOfRoot(mesh.positions.size(), UINT32_MAX);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::uint32_t root = uf.Find(mesh.triangles[f][0]);
    if (idOfRoot[root] == UINT32_MAX) idOfRoot[root] = static_cast<std::uint32_t>(c.count++);
    c.ofTriangle[f] = idOfRoot[root];
  }
  return c;
}

}  // namespace gestalt::internal
