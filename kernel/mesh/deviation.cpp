#include "kernel/mesh/deviation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5): the
// Voronoi regions of the vertices, then of the edges, then the face.
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double BoxDistanceSquared(const BBox& box, const Vec3& p) {
  const Vec3 d = (box.min - p).cwiseMax(p - box.max).cwiseMax(Vec3::Zero());
  return d.squaredNorm();
}

// A bounding-volume hierarchy over the triangles, for nearest-point queries.
class TriangleTree {
 public:
  explicit TriangleTree(const Mesh& mesh) : mesh_(mesh) {
    order_.resize(mesh.triangles.size());
    std::iota(order_.begin(), order_.end(), 0u);
    centroids_.reserve(order_.size());
    for (const Triangle& t : mesh.triangles) {
      centroids_.push_back((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0);
    }
    nodes_.reserve(2 * order_.size() / kLeafSize + 2);
    nodes_.emplace_back();
    BuildInto(0, 0, static_cast<std::uint32_t>(order_.size()));
  }

  double Distance(const Vec3& p) const {
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (BoxDistanceSquared(node.box, p) >= best) continue;
      if (node.count > 0) {
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
          const Triangle& t = mesh_.triangles[order_[k]];
          const Vec3 q = ClosestPointOnTriangle(p, mesh_.positions[t[0]], mesh_.positions[t[1]], mesh_.positions[t[2]]);
          best = std::min(best, (q - p).squaredNorm());
        }
        continue;
      }
      // Visit the nearer child first (pushed last).
      const std::uint32_t l = node.first, r = node.first + 1;
      const double dl = BoxDistanceSquared(nodes_[l].box, p), dr = BoxDistanceSquared(nodes_[r].box, p);
      if (dl < dr) {
        if (dr < best) stack[top++] = r;
        if (dl < best) stack[top++] = l;
      } else {
        if (dl < best) stack[top++] = l;
        if (dr < best) stack[top++] = r;
      }
    }
    return std::sqrt(best);
  }

 private:
  static constexpr std::uint32_t kLeafSize = 4;
  struct Node {
    BBox box;
    std::uint32_t first = 0;  // leaf: first index into order_; inner: index of the left child
    std::uint32_t count = 0;  // triangles in a leaf; 0 for an inner node
  };

  void BuildInto(std::uint32_t slot, std::uint32_t begin, std::uint32_t end) {
    BBox box;
    for (std::uint32_t k = begin; k < end; ++k) {
      for (std::uint32_t v : mesh_.triangles[order_[k]]) box.Add(mesh_.positions[v]);
    }
    nodes_[slot].box = box;
    if (end - begin <= kLeafSize) {
      nodes_[slot].first = begin;
      nodes_[slot].count = end - begin;
      return;
    }
    int axis = 0;
    box.Size().maxCoeff(&axis);
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return centroids_[a][axis] < centroids_[b][axis]; });
    // Children are allocated consecutively: reserve both slots before recursing.
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    BuildInto(left, begin, mid);
    BuildInto(left + 1, mid, end);
    nodes_[slot].first = left;
    nodes_[slot].count = 0;
  }

  const Mesh& mesh_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> centroids_;
  std::vector<Node> nodes_;
};

// A sample and its value, for picking the worst ones to refine.
struct Candidate {
  double value = -1.0;
  std::size_t where = 0;  // triangle (mesh to surface) or patch (surface to mesh)
  double s = 0.0, t = 0.0;  // barycentric (b1, b2) or parameters (u, v)
  double step = 0.0;
};

// Local maximisation by compass search: try the eight neighbours at the current step, move
// to the best improvement, else halve the step. `f` returns -inf outside the domain.
template <class F>
Candidate Refine(Candidate c, const F& f) {
  static constexpr int kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (int iteration = 0; iteration < 200 && c.step > 1e-7; ++iteration) {
    Candidate best = c;
    for (const auto& d : kDirs) {
      const double s = c.s + d[0] * c.step, t = c.t + d[1] * c.step;
      const double v = f(c.where, s, t);
      if (v > best.value) best = {v, c.where, s, t, c.step};
    }
    if (best.value > c.value) {
      c = best;
    } else {
      c.step *= 0.5;
    }
  }
  return c;
}

void KeepWorst(std::vector<Candidate>& candidates, std::size_t count) {
  if (candidates.size() > count) {
    std::nth_element(candidates.begin(), candidates.begin() + static_cast<long>(count), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.value > b.value; });
    candidates.resize(count);
  }
}

double SegmentDistance2d(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

double DistanceToMesh(const Mesh& mesh, const Vec3& p) {
  mesh.CheckIndices("DistanceToMesh");
  if (mesh.Empty()) throw InvalidInput("DistanceToMesh: the mesh has no triangles");
  double best = std::numeric_limits<double>::infinity();
  for (const Triangle& t : mesh.triangles) {
    const Vec3 q = ClosestPointOnTriangle(p, mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

double SphereHausdorff(const Mesh& mesh, const Vec3& centre, double r) {
  mesh.CheckIndices("SphereHausdorff");
  if (mesh.Empty()) throw InvalidInput("SphereHausdorff: the mesh has no triangles");
  double d = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    const double nearest = (ClosestPointOnTriangle(centre, a, b, c) - centre).norm();
    d = std::max({d, (a - centre).norm() - r, (b - centre).norm() - r, (c - centre).norm() - r, r - nearest});
  }
  return d;
}

Deviation MeasureDeviation(const Mesh& mesh, const ExactSurface& surface, const DeviationOptions& options) {
  mesh.CheckIndices("MeasureDeviation");
  if (mesh.Empty()) throw InvalidInput("MeasureDeviation: the mesh has no triangles");
  if (!surface.distance || surface.patches.empty()) {
    throw InvalidInput("MeasureDeviation: the surface needs a distance function and at least one patch");
  }
  if (options.triangleSteps < 1 || !(options.surfaceSamplesPerTriangle > 0.0) || options.refineCandidates < 1) {
    throw InvalidInput("MeasureDeviation: sampling options must be positive");
  }
  Deviation result;

  // Mesh to surface: a barycentric grid on each triangle; keep each triangle's worst sample.
  const int k = options.triangleSteps;
  auto meshPoint = [&](std::size_t f, double b1, double b2) {
    const Triangle& t = mesh.triangles[f];
    const Vec3& a = mesh.positions[t[0]];
    return Vec3(a + b1 * (mesh.positions[t[1]] - a) + b2 * (mesh.positions[t[2]] - a));
  };
  auto meshValue = [&](std::size_t f, double b1, double b2) {
    if (b1 < 0.0 || b2 < 0.0 || b1 + b2 > 1.0) return -std::numeric_limits<double>::infinity();
    return surface.distance(meshPoint(f, b1, b2));
  };
  std::vector<Candidate> perTriangle(mesh.triangles.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 256), [&](const auto& range) {
    for (std::size_t f = range.begin(); f != range.end(); ++f) {
      Candidate best{-1.0, f, 0.0, 0.0, 1.0 / k};
      for (int i = 0; i <= k; ++i) {
        for (int j = 0; i + j <= k; ++j) {
          const double v = meshValue(f, double(i) / k, double(j) / k);
          if (v > best.value) best = {v, f, double(i) / k, double(j) / k, 0.5 / k};
        }
      }
      perTriangle[f] = best;
    }
  });
  KeepWorst(perTriangle, options.refineCandidates);
  for (const Candidate& c : perTriangle) {
    const Candidate r = Refine(c, meshValue);
    if (r.value > result.meshToSurface) {
      result.meshToSurface = r.value;
      result.worstMeshPoint = meshPoint(r.where, r.s, r.t);
    }
  }

  // Surface to mesh: a grid on each patch, shaped by its parameter-line lengths and sharing
  // the total by area; keep each grid row's worst sample.
  const TriangleTree tree(mesh);
  double totalArea = 0.0;
  for (const SurfacePatch& p : surface.patches) totalArea += std::max(p.uLength * p.vLength, 0.0);
  const double total = std::max(double(options.minSurfaceSamples),
                                options.surfaceSamplesPerTriangle * double(mesh.triangles.size()));
  auto surfaceValue = [&](std::size_t patch, double u, double v) {
    if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0) return -std::numeric_limits<double>::infinity();
    return tree.Distance(surface.patches[patch].point(u, v));
  };
  std::vector<Candidate> candidates;
  for (std::size_t patch = 0; patch < surface.patches.size(); ++patch) {
    const SurfacePatch& p = surface.patches[patch];
    if (!p.point) throw InvalidInput("MeasureDeviation: patch " + std::to_string(patch) + " has no parametrisation");
    const double share = totalArea > 0.0 ? total * p.uLength * p.vLength / totalArea : total / surface.patches.size();
    const double aspect = p.vLength > 0.0 && p.uLength > 0.0 ? p.uLength / p.vLength : 1.0;
    const int nu = std::max(3, int(std::ceil(std::sqrt(share * aspect))));
    const int nv = std::max(3, int(std::ceil(share / nu)));
    std::vector<Candidate> rows(nu);
    tbb::parallel_for(0, nu, [&](int i) {
      const double u = double(i) / (nu - 1);
      Candidate best{-1.0, patch, u, 0.0, 0.5 / std::min(nu - 1, nv - 1)};
      for (int j = 0; j < nv; ++j) {
        const double v = double(j) / (nv - 1);
        const double value = surfaceValue(patch, u, v);
        if (value > best.value) best = {value, patch, u, v, best.step};
      }
      rows[i] = best;
    });
    candidates.insert(candidates.end(), rows.begin(), rows.end());
  }
  KeepWorst(candidates, options.refineCandidates);
  for (const Candidate& c : candidates) {
    const Candidate r = Refine(c, surfaceValue);
    if (r.value > result.surfaceToMesh) {
      result.surfaceToMesh = r.value;
      result.worstSurfacePoint = surface.patches[r.where].point(r.s, r.t);
    }
  }
  return result;
}

ExactSurface SphereSurface(double r) {
  ExactSurface s;
  s.distance = [r](const Vec3& p) { return std::abs(p.norm() - r); };
  s.patches.push_back({[r](double u, double v) {
                         const double phi = 2.0 * kPi * u, theta = kPi * v;
                         return Vec3(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                                     r * std::cos(theta));
                       },
                       2.0 * kPi * r, kPi * r});
  return s;
}

ExactSurface FrustumSurface(double r1, double r2, double z0, double z1) {
  ExactSurface s;
  // A surface of revolution: the distance in 3D is the distance in the meridian half-plane
  // from (rho, z) to the profile polyline (bottom cap, side, top cap).
  s.distance = [=](const Vec3& p) {
    const Vec2 q(std::hypot(p.x(), p.y()), p.z());
    double d = SegmentDistance2d(q, Vec2(r1, z0), Vec2(r2, z1));
    if (r1 > 0.0) d = std::min(d, SegmentDistance2d(q, Vec2(0.0, z0), Vec2(r1, z0)));
    if (r2 > 0.0) d = std::min(d, SegmentDistance2d(q, Vec2(0.0, z1), Vec2(r2, z1)));
    return d;
  };
  const double rMax = std::max(r1, r2);
  s.patches.push_back({[=](double u, double v) {
                         const double rho = r1 + (r2 - r1) * v, phi = 2.0 * kPi * u;
                         return Vec3(rho * std::cos(phi), rho * std::sin(phi), z0 + (z1 - z0) * v);
                       },
                       2.0 * kPi * rMax, std::hypot(r2 - r1, z1 - z0)});
  auto cap = [](double r, double z) {
    return SurfacePatch{[=](double u, double v) {
                          const double phi = 2.0 * kPi * u;
                          return Vec3(r * v * std::cos(phi), r * v * std::sin(phi), z);
                        },
                        // Area-equivalent lengths: pi r^2 = (2 pi r) * (r / 2).
                        2.0 * kPi * r, 0.5 * r};
  };
  if (r1 > 0.0) s.patches.push_back(cap(r1, z0));
  if (r2 > 0.0) s.patches.push_back(cap(r2, z1));
  return s;
}

ExactSurface TorusSurface(double major, double minor) {
  ExactSurface s;
  s.distance = [=](const Vec3& p) { return std::abs(std::hypot(std::hypot(p.x(), p.y()) - major, p.z()) - minor); };
  s.patches.push_back({[=](double u, double v) {
                         const double phi = 2.0 * kPi * u, theta = 2.0 * kPi * v;
                         const double rho = major + minor * std::cos(theta);
                         return Vec3(rho * std::cos(phi), rho * std::sin(phi), minor * std::sin(theta));
                       },
                       2.0 * kPi * major, 2.0 * kPi * minor});
  return s;
}

}  // namespace gestalt
