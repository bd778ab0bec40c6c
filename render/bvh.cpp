#include "render/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace gestalt {
namespace {

constexpr std::uint32_t kLeafSize = 4;

}  // namespace

TriangleBvh::TriangleBvh(const std::vector<const Mesh*>& objects) {
  std::vector<Vec3> lo, hi, centre;
  for (std::uint32_t o = 0; o < objects.size(); ++o) {
    const Mesh& m = *objects[o];
    m.CheckIndices("TriangleBvh");
    for (std::uint32_t f = 0; f < m.triangles.size(); ++f) {
      const Triangle& t = m.triangles[f];
      const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
      if ((b - a).cross(c - a).squaredNorm() == 0.0) continue;
      tris_.push_back({a, b - a, c - a, o, f});
      lo.push_back(a.cwiseMin(b).cwiseMin(c));
      hi.push_back(a.cwiseMax(b).cwiseMax(c));
      centre.push_back((a + b + c) / 3.0);
    }
  }
  std::vector<std::uint32_t> order(tris_.size());
  std::iota(order.begin(), order.end(), 0u);
  if (order.empty()) return;
  nodes_.reserve(2 * order.size() / kLeafSize + 2);
  // Iterative build: a stack of (node, range).
  struct Job {
    std::uint32_t node, begin, end;
  };
  nodes_.push_back({});
  std::vector<Job> jobs{{0, 0, static_cast<std::uint32_t>(order.size())}};
  while (!jobs.empty()) {
    const Job job = jobs.back();
    jobs.pop_back();
    Vec3 bl = Vec3::Constant(INFINITY), bh = Vec3::Constant(-INFINITY), cl = bl, ch = bh;
    for (std::uint32_t i = job.begin; i < job.end; ++i) {
      bl = bl.cwiseMin(lo[order[i]]);
      bh = bh.cwiseMax(hi[order[i]]);
      cl = cl.cwiseMin(centre[order[i]]);
      ch = ch.cwiseMax(centre[order[i]]);
    }
    Node& n = nodes_[job.node];
    n.lo = bl;
    n.hi = bh;
    const std::uint32_t count = job.end - job.begin;
    int axis = 0;
    (ch - cl).maxCoeff(&axis);
    if (count <= kLeafSize || !(ch[axis] > cl[axis])) {
      n.first = job.begin;
      n.count = count;
      continue;
    }
    const std::uint32_t mid = job.begin + count / 2;
    std::nth_element(order.begin() + job.begin, order.begin() + mid, order.begin() + job.end,
                     [&](std::uint32_t x, std::uint32_t y) { return centre[x][axis] < centre[y][axis]; });
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_[job.node].first = left;
    nodes_[job.node].count = 0;
    nodes_.push_back({});
    nodes_.push_back({});
    jobs.push_back({left, job.begin, mid});
    jobs.push_back({left + 1, mid, job.end});
  }
  std::vector<Tri> sorted(tris_.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = tris_[order[i]];
  tris_ = std::move(sorted);
}

template <bool kAny>
RayHit TriangleBvh::Trace(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const {
  RayHit best;
  if (nodes_.empty()) return best;
  const Vec3 inv(1.0 / direction.x(), 1.0 / direction.y(), 1.0 / direction.z());
  double limit = tMax;
  // The slab test: the ray's parameter range inside the box, against (tMin, limit).
  auto enters = [&](const Node& n) {
    double t0 = tMin, t1 = limit;
    for (int k = 0; k < 3; ++k) {
      double a = (n.lo[k] - origin[k]) * inv[k], b = (n.hi[k] - origin[k]) * inv[k];
      if (std::isnan(a) || std::isnan(b)) {  // the ray runs in the slab's plane: inside iff between
        if (origin[k] < n.lo[k] || origin[k] > n.hi[k]) return false;
        continue;
      }
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 > t1) return false;
    }
    return true;
  };
  std::array<std::uint32_t, 128> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!enters(n)) continue;
    if (n.count == 0) {
      stack[top++] = n.first;
      stack[top++] = n.first + 1;
      continue;
    }
    for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
      const Tri& tr = tris_[i];
      const Vec3 p = direction.cross(tr.e2);
      const double det = tr.e1.dot(p);
      if (det == 0.0) continue;
      const double invDet = 1.0 / det;
      const Vec3 s = origin - tr.a;
      const double u = s.dot(p) * invDet;
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 q = s.cross(tr.e1);
      const double v = direction.dot(q) * invDet;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = tr.e2.dot(q) * invDet;
      if (!(t > tMin && t < limit)) continue;
      best = {t, tr.object, tr.triangle, u, v};
      if (kAny) return best;
      limit = t;
    }
  }
  return best;
}

RayHit TriangleBvh::Closest(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const {
  return Trace<false>(origin, direction, tMin, tMax);
}

bool TriangleBvh::Any(const Vec3& origin, const Vec3& direction, double tMin, double tMax) const {
  return Trace<true>(origin, direction, tMin, tMax).Hit();
}

}  // namespace gestalt
