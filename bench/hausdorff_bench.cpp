// Benchmark: bounded-error symmetric Hausdorff distance on ~100k-triangle meshes, against
// CGAL's Polygon_mesh_processing on the same data.
//
//   bench_hausdorff [--triangles N] [--skip-cgal-bounded]
//
// Pairs: an icosphere vs a UV sphere of radius 1 (differently tessellated), and an icosphere
// vs a copy scaled by 1.001 and moved by 0.002 along x. For each pair and each relative
// error (1e-4, 1e-5 of the bbox diagonal) it prints: method, time, value, bound, where bound
// is what the method guarantees about |value - exact| (gestalt: half its bracket; CGAL's
// bounded-error function, serial (its Parallel_tag needs METIS and is "not implemented" in
// 5.5): the error_bound it was given, the same half-width; CGAL's sampled
// approximation: none, it is a lower estimate). A second table compares the closest-point
// queries of gestalt's BVH (PointDistances) with CGAL's AABB_tree on the same points.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "kernel/mesh/primitives.h"
#include "kernel/core/transform.h"
#include "kernel/mesh/hausdorff.h"

namespace {

using gestalt::Mesh;
using gestalt::UvSphere;
using gestalt::Vec3;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

constexpr double kPi = std::numbers::pi;

double Seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Icosahedron with each face cut into f^2 triangles, projected onto the sphere: 20 f^2
// triangles, shared edge points welded through a map on their integer coordinates.
Mesh Icosphere(double r, int f) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  const Vec3 corners[12] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                            {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                            {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  Mesh m;
  std::map<std::tuple<long, long, long>, std::uint32_t> index;  // exact key: f * barycentric
  for (const auto& face : faces) {
    std::vector<std::uint32_t> ids;
    for (int i = 0; i <= f; ++i) {
      for (int j = 0; j + i <= f; ++j) {
        const int k = f - i - j;
        // Key on the integer weights of the three icosahedron corners (order independent).
        std::array<std::pair<int, int>, 3> w = {{{face[0], i}, {face[1], j}, {face[2], k}}};
        std::sort(w.begin(), w.end());
        const long key0 = w[0].first * 1000000L + w[0].second, key1 = w[1].first * 1000000L + w[1].second,
                   key2 = w[2].first * 1000000L + w[2].second;
        const auto [it, inserted] = index.try_emplace({key0, key1, key2}, static_cast<std::uint32_t>(m.positions.size()));
        if (inserted) {
          const Vec3 p = (i * corners[face[0]] + j * corners[face[1]] + k * corners[face[2]]) / f;
          m.positions.push_back(r * p.normalized());
        }
        ids.push_back(it->second);
      }
    }
    // Row i holds f - i + 1 points; (i, j) is at offset(i) + j.
    auto at = [&](int i, int j) { return ids[static_cast<std::size_t>(i * (f + 1) - i * (i - 1) / 2 + j)]; };
    for (int i = 0; i < f; ++i) {
      for (int j = 0; j + i < f; ++j) {
        m.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < f) m.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return m;
}

CgalMesh ToCgal(const Mesh& m) {
  CgalMesh out;
  std::vector<CgalMesh::Vertex_index> v;
  v.reserve(m.positions.size());
  for (const Vec3& p : m.positions) v.push_back(out.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  for (const auto& t : m.triangles) {
    if (out.add_face(v[t[0]], v[t[1]], v[t[2]]) == CgalMesh::null_face()) {
      std::fprintf(stderr, "bench_hausdorff: a triangle did not fit the halfedge structure\n");
      std::exit(1);
    }
  }
  return out;
}

double Diagonal(const Mesh& a, const Mesh& b) {
  gestalt::BBox box = a.Bounds();
  box.Add(b.Bounds());
  return box.Diagonal();
}

void Row(const char* method, double seconds, double value, const std::string& bound) {
  std::printf("| %-38s | %9.3f | %.9f | %-22s |\n", method, seconds, value, bound.c_str());
}

std::string Fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

void ComparePair(const char* name, const Mesh& a, const Mesh& b, bool cgalBounded) {
  const CgalMesh ca = ToCgal(a), cb = ToCgal(b);
  const double diag = Diagonal(a, b);
  std::printf("\n### %s: %zu vs %zu triangles, bbox diagonal %.4f\n\n", name, a.TriangleCount(), b.TriangleCount(), diag);
  std::printf("| %-38s | %9s | %-11s | %-22s |\n", "method", "time (s)", "value", "bound on |value-exact|");
  std::printf("|%s|%s|%s|%s|\n", std::string(40, '-').c_str(), std::string(11, '-').c_str(), std::string(13, '-').c_str(),
              std::string(24, '-').c_str());
  for (double rel : {1e-4, 1e-5}) {
    gestalt::HausdorffResult r;
    double best = 1e300;
    for (int rep = 0; rep < 3; ++rep) best = std::min(best, Seconds([&] { r = gestalt::SymmetricHausdorff(a, b, {.relativeError = rel}); }));
    const std::string label = "gestalt SymmetricHausdorff rel " + Fmt("%.0e", rel);
    Row(label.c_str(), best, r.value(),
        Fmt("%.2e", r.bound()) + (r.converged ? "" : " (not conv.)") + Fmt(" [%.0f k sub]", r.refinements / 1000.0));
    if (cgalBounded) {
      const double errorBound = 0.5 * rel * diag;  // the same guarantee on |value - exact|
      double v = 0.0;
      const double s = Seconds([&] { v = PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(ca, cb, errorBound); });
      const std::string cl = "CGAL bounded_error_symmetric rel " + Fmt("%.0e", rel);
      Row(cl.c_str(), s, v, Fmt("%.2e (claimed)", errorBound));
    }
  }
  // The sampling approximation: about 1M points per mesh (vertices, edges and faces).
  const double area = 4 * kPi;  // both meshes are close to a unit sphere
  double v = 0.0;
  const double s = Seconds([&] {
    v = PMP::approximate_symmetric_Hausdorff_distance<CGAL::Parallel_if_available_tag>(
        ca, cb, CGAL::parameters::number_of_points_per_area_unit(1e6 / area).random_seed(1),
        CGAL::parameters::number_of_points_per_area_unit(1e6 / area).random_seed(1));
  });
  Row("CGAL approximate_symmetric (~1M samples)", s, v, "none (lower estimate)");
}

void CompareQueries(const Mesh& target, std::size_t count) {
  // Points near the surface (radius 0.95 .. 1.05), where Hausdorff queries are: a point deep
  // inside a closed mesh is nearly equidistant from everything and visits every leaf.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.95, 1.05);
  std::vector<Vec3> points(count);
  for (Vec3& p : points) p = Vec3(u(rng), u(rng), u(rng)).normalized() * radius(rng);
  std::vector<double> ours;
  const double sOurs = Seconds([&] { ours = gestalt::PointDistances(points, target); });

  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<K::Triangle_3>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  std::vector<K::Triangle_3> soup;
  for (const auto& t : target.triangles) {
    auto P = [&](std::uint32_t i) { return K::Point_3(target.positions[i].x(), target.positions[i].y(), target.positions[i].z()); };
    soup.emplace_back(P(t[0]), P(t[1]), P(t[2]));
  }
  std::vector<double> theirs(count);
  const double sCgal = Seconds([&] {
    Tree tree(soup.begin(), soup.end());
    tree.build();
    tree.accelerate_distance_queries();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        theirs[i] = std::sqrt(tree.squared_distance(K::Point_3(points[i].x(), points[i].y(), points[i].z())));
      }
    });
  });
  double maxDiff = 0.0;
  for (std::size_t i = 0; i < count; ++i) maxDiff = std::max(maxDiff, std::abs(ours[i] - theirs[i]));
  std::printf("\n### Closest-point queries: %zu random points at radius 0.95-1.05 to %zu triangles (build + queries, TBB)\n\n",
              count, target.TriangleCount());
  std::printf("| %-34s | %9s |\n|%s|%s|\n", "structure", "time (s)", std::string(36, '-').c_str(), std::string(11, '-').c_str());
  std::printf("| %-34s | %9.3f |\n| %-34s | %9.3f |\n", "gestalt BVH (PointDistances)", sOurs, "CGAL AABB_tree + kd-tree hints", sCgal);
  std::printf("\nlargest difference of the distances: %.3g\n", maxDiff);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // rows appear as they are measured
  std::size_t triangles = 100'000;
  bool cgalBounded = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--triangles") && i + 1 < argc) {
      triangles = std::strtoull(argv[++i], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--skip-cgal-bounded")) {
      cgalBounded = false;
    } else {
      std::fprintf(stderr, "usage: bench_hausdorff [--triangles N] [--skip-cgal-bounded]\n");
      return 2;
    }
  }
  // Icosphere: 20 f^2 triangles; UV sphere: 2 s (r - 1) triangles with s = 2 r.
  const int f = std::max(1, static_cast<int>(std::lround(std::sqrt(triangles / 20.0))));
  const int rings = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
  const Mesh ico = Icosphere(1.0, f);
  const Mesh uv = UvSphere(1.0, 2 * rings, rings);
  const Mesh moved = ico.Transformed(gestalt::Transform::Translate({0.002, 0, 0}) * gestalt::Transform::Scale({1.001, 1.001, 1.001}));
  ComparePair("icosphere vs UV sphere (r = 1)", ico, uv, cgalBounded);
  ComparePair("icosphere vs itself scaled 1.001, moved 0.002", ico, moved, cgalBounded);
  CompareQueries(ico, 1'000'000);
  return 0;
}
