// Hidden-line removal time against triangle count (sphere and torus at ~10k, 100k, 1M
// triangles), with the growth exponent between sizes (1 = linear, 2 = quadratic) and the SVG
// size. Run: build/bench/bench_render_hlr [--max 1000000]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "io/svg_writer.h"
#include "kernel/mesh/primitives.h"
#include "render/hidden_line.h"

namespace {

using namespace gestalt;

// A tessellation with about `target` triangles (the count scales as 1 / chordal tolerance).
Mesh WithTriangles(bool torus, double target) {
  auto make = [&](double tol) {
    return torus ? Torus(1.0, 0.4, Tolerance::Chordal(tol)).mesh : Sphere(1.0, Tolerance::Chordal(tol)).mesh;
  };
  double tol = 1e-3;
  Mesh m = make(tol);
  for (int i = 0; i < 3; ++i) {
    tol *= m.TriangleCount() / target;
    m = make(tol);
  }
  return m;
}

double Seconds(const std::chrono::steady_clock::time_point& t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  double maxTriangles = 1e6;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--max") == 0) maxTriangles = std::atof(argv[i + 1]);
  Camera camera = Camera::LookAt({4, -6, 3.5}, {0, 0, 0}, {0, 0, 1});
  camera.Orthographic(1.8, 1.8, 0.1, 30).Viewport(1920, 1080);
  std::printf("%-7s %10s %10s %10s %10s %12s %8s\n", "shape", "triangles", "segments", "time_s", "growth",
              "svg_bytes", "runs");
  for (bool torus : {false, true}) {
    double prevN = 0, prevT = 0;
    for (double target : {1e4, 1e5, 1e6}) {
      if (target > maxTriangles) break;
      const Mesh mesh = WithTriangles(torus, target);
      const int runs = target < 5e5 ? 3 : 1;
      double best = 1e300;
      std::vector<ScreenSegment> segs;
      HiddenLineOptions opt;
      for (int r = 0; r < runs; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        segs = HiddenLineSegments({&mesh}, camera, opt);
        best = std::min(best, Seconds(t0));
      }
      const Drawing d = SegmentsToDrawing(segs, camera.Width(), camera.Height(), 1);
      const std::size_t svgBytes = SvgString(d).size();
      const double n = static_cast<double>(mesh.TriangleCount());
      char growth[32] = "-";
      if (prevN > 0) std::snprintf(growth, sizeof growth, "%.2f", std::log(best / prevT) / std::log(n / prevN));
      std::printf("%-7s %10zu %10zu %10.4f %10s %12zu %8d\n", torus ? "torus" : "sphere", mesh.TriangleCount(),
                  segs.size(), best, growth, svgBytes, runs);
      prevN = n;
      prevT = best;
    }
  }
  return 0;
}
