#include "kernel/mesh/internal/triangle_bvh.h"

namespace gestalt::internal {
namespace {

constexpr std::size_t kLeafSize = 4;
constexpr int kMaxDepth = 64;  // median splits: depth <= log2(2^32 / kLeafSize) + 1

}  // namespace

TriangleBvh::TriangleBvh(const Mesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<std::uint32_t> order(n);
  std::vector<Vec3> centroids(n);
  for (std::size_t i = 0; i < n; ++i) {
    order[i] = static_cast<std::uint32_t>(i);
    const Triangle& t = mesh.triangles[i];
    centroids[i] = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
  }
  nodes_.reserve(2 * (n / kLeafSize + 1));
  Build(mesh, order, centroids, 0, n);
  tris_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Triangle& t = mesh.triangles[order[i]];
    TriangleRecord& r = tris_[i];
    r.a = mesh.positions[t[0]];
    r.b = mesh.positions[t[1]];
    r.c = mesh.positions[t[2]];
    r.n = (r.b - r.a).cross(r.c - r.a);
    r.nn = r.n.squaredNorm();
    r.v[0] = t[0];
    r.v[1] = t[1];
    r.v[2] = t[2];
  }
}

std::uint32_t TriangleBvh::Build(const Mesh& mesh, std::vector<std::uint32_t>& order, const std::vector<Vec3>& centroids,
                                 std::size_t begin, std::size_t end) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  BBox box, cbox;
  for (std::size_t i = begin; i < end; ++i) {
    for (std::uint32_t v : mesh.triangles[order[i]]) box.Add(mesh.positions[v]);
    cbox.Add(centroids[order[i]]);
  }
  nodes_[id].lo = box.min;
  nodes_[id].hi = box.max;
  if (end - begin <= kLeafSize) {
    nodes_[id].index = static_cast<std::uint32_t>(begin);
    nodes_[id].count = static_cast<std::uint32_t>(end - begin);
    return id;
  }
  int axis = 0;
  cbox.Size().maxCoeff(&axis);
  const std::size_t mid = begin + (end - begin) / 2;  // coincident centroids still split evenly
  std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(mid),
                   order.begin() + static_cast<std::ptrdiff_t>(end),
                   [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
  Build(mesh, order, centroids, begin, mid);
  nodes_[id].index = Build(mesh, order, centroids, mid, end);
  return id;
}

namespace {

double BoxSquaredDistance(const Vec3& lo, const Vec3& hi, const Vec3& p) {
  const Vec3 below = (lo - p).cwiseMax(0.0);
  const Vec3 above = (p - hi).cwiseMax(0.0);
  return (below + above).squaredNorm();
}

}  // namespace

// Depth-first, nearer child first; a subtree is skipped when its box is not strictly nearer
// than the best triangle so far.
ClosestHit TriangleBvh::Closest(const Vec3& p, ClosestHit best) const {
  std::uint32_t stack[kMaxDepth];
  double stackD2[kMaxDepth];
  int top = 0;
  std::uint32_t node = 0;
  if (BoxSquaredDistance(nodes_[0].lo, nodes_[0].hi, p) >= best.d2) return best;
  for (;;) {
    const Node& nd = nodes_[node];
    if (nd.count > 0) {
      for (std::uint32_t i = nd.index; i < nd.index + nd.count; ++i) {
        const double d2 = SquaredDistanceToTriangle(p, tris_[i]);
        if (d2 < best.d2) best = {d2, i};
      }
    } else {
      std::uint32_t nearChild = node + 1, farChild = nd.index;
      double nearD2 = BoxSquaredDistance(nodes_[nearChild].lo, nodes_[nearChild].hi, p);
      double farD2 = BoxSquaredDistance(nodes_[farChild].lo, nodes_[farChild].hi, p);
      if (farD2 < nearD2) {
        std::swap(nearChild, farChild);
        std::swap(nearD2, farD2);
      }
      if (nearD2 < best.d2) {
        if (farD2 < best.d2) {
          stack[top] = farChild;
          stackD2[top] = farD2;
          ++top;
        }
        node = nearChild;
        continue;
      }
    }
    for (;;) {  // the next subtree that can still hold a closer triangle
      if (top == 0) return best;
      --top;
      if (stackD2[top] < best.d2) {
        node = stack[top];
        break;
      }
    }
  }
}

}  // namespace gestalt::internal
