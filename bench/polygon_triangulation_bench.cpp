// Triangles per second of the fast engine's polygon triangulation
// (kernel/csg/fast/polygon_triangulation.h), per loop size, in a tilted plane. Prints a table.
//   bench_polygon_triangulation [seconds per row, default 0.3]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "kernel/csg/fast/polygon_triangulation.h"

namespace {

using namespace gestalt;
using Clock = std::chrono::steady_clock;
using Loops = std::vector<std::vector<std::uint32_t>>;

struct Case {
  std::vector<Vec3> positions;
  Loops loops;
};

const Vec3 kNormal = Vec3(0.3, -0.5, 0.8).normalized();

Vec3 InPlane(double x, double y) {
  const Vec3 u = kNormal.unitOrthogonal();
  const Vec3 v = kNormal.cross(u);
  return Vec3(12.5, -3.0, 7.0) + x * u + y * v;
}

// A star-shaped loop of n vertices (radius 0.5..1 around c, scaled by r), counter-clockwise
// or clockwise, appended to `c`.
void AddStar(Case& c, std::mt19937_64& rng, int n, double cx, double cy, double r, bool clockwise) {
  std::uniform_real_distribution<double> jitter(0.0, 0.8), radius(0.5, 1.0);
  std::vector<std::uint32_t> loop;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * (i + jitter(rng)) / n * (clockwise ? -1 : 1);
    const double rr = r * radius(rng);
    loop.push_back(static_cast<std::uint32_t>(c.positions.size()));
    c.positions.push_back(InPlane(cx + rr * std::cos(t), cy + rr * std::sin(t)));
  }
  c.loops.push_back(loop);
}

// A circle of n vertices (a cut by a cylinder), clockwise as a hole, inside a square.
Case CylinderCut(int n) {
  Case c;
  c.loops.push_back({0, 1, 2, 3});
  for (const auto& [x, y] : {std::pair{-2.0, -2.0}, {2.0, -2.0}, {2.0, 2.0}, {-2.0, 2.0}}) {
    c.positions.push_back(InPlane(x, y));
  }
  std::vector<std::uint32_t> hole;
  for (int i = 0; i < n; ++i) {
    const double t = -2 * std::numbers::pi * i / n;
    hole.push_back(static_cast<std::uint32_t>(c.positions.size()));
    c.positions.push_back(InPlane(std::cos(t), std::sin(t)));
  }
  c.loops.push_back(hole);
  return c;
}

// A triangle whose long edge carries n - 3 rounded collinear points (a split input edge).
Case CollinearRun(int n) {
  Case c;
  std::vector<std::uint32_t> loop;
  for (int i = 0; i <= n - 2; ++i) {
    loop.push_back(static_cast<std::uint32_t>(c.positions.size()));
    c.positions.push_back(InPlane(0.1 + 7.2 * i / (n - 2), 0.3 + 2.6 * i / (n - 2)));
  }
  loop.push_back(static_cast<std::uint32_t>(c.positions.size()));
  c.positions.push_back(InPlane(3.0, 6.0));
  c.loops.push_back(loop);
  return c;
}

// Runs the cases round robin for `seconds`; prints calls/s, triangles/s and ns per triangle.
void Row(const std::string& name, const std::vector<Case>& cases, double seconds) {
  std::size_t calls = 0, triangles = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (const Case& c : cases) {
      triangles += internal::TriangulateLoops(c.positions, c.loops, kNormal, 1e-9).size();
      ++calls;
    }
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  std::printf("%-26s %12.0f %14.0f %10.1f\n", name.c_str(), calls / elapsed, triangles / elapsed,
              1e9 * elapsed / triangles);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 0.3;
  std::mt19937_64 rng(42);
  std::printf("%-26s %12s %14s %10s\n", "case", "calls/s", "triangles/s", "ns/tri");
  for (const int n : {3, 4, 8, 32, 256, 4096}) {
    std::vector<Case> cases(n <= 32 ? 64 : 4);
    for (Case& c : cases) AddStar(c, rng, n, 0, 0, 10, false);
    Row("star n=" + std::to_string(n), cases, seconds);
  }
  for (const int n : {32, 256}) {
    std::vector<Case> cases(16);
    for (Case& c : cases) {
      AddStar(c, rng, n, 0, 0, 10, false);
      for (int h = 0; h < 4; ++h)
        AddStar(c, rng, 8, -2.0 + 4.0 * (h % 2), -2.0 + 4.0 * (h / 2), 1.2, true);
    }
    Row("star n=" + std::to_string(n) + " + 4 holes of 8", cases, seconds);
  }
  for (const int n : {256, 4096})
    Row("square - circle n=" + std::to_string(n), {CylinderCut(n)}, seconds);
  for (const int n : {8, 32})
    Row("collinear run n=" + std::to_string(n), {CollinearRun(n)}, seconds);
  return 0;
}
