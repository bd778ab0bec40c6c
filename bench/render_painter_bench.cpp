// Painter's algorithm time at 1920x1080 against triangle count (sphere and torus at ~10k and
// 100k triangles, optionally more): sorting and splitting (Paint), then drawing the polygons
// into an image (FillPolygon), with the polygon count, splits, reorders and SVG size. The
// z-buffer time of the same mesh is printed beside it for scale.
// Run: build/bench/bench_render_painter [--max 100000]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "io/svg_writer.h"
#include "kernel/mesh/primitives.h"
#include "render/painter.h"
#include "render/raster_lines.h"
#include "render/zbuffer.h"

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

template <typename F>
double Best(int runs, F&& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, Seconds(t0));
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  double maxTriangles = 1e5;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--max") == 0) maxTriangles = std::atof(argv[i + 1]);
  Camera camera = Camera::LookAt({4, -6, 3.5}, {0, 0, 0}, {0, 0, 1});
  camera.Orthographic(1.8, 1.8, 0.1, 30).Viewport(1920, 1080);
  std::printf("painter's algorithm at 1920x1080 (best of 3; 1 run above 500k triangles)\n");
  std::printf("%-7s %10s %10s %8s %9s %10s %10s %10s %12s %10s\n", "shape", "triangles", "polygons", "splits",
              "reorders", "sort_s", "fill_s", "total_s", "svg_bytes", "zbuffer_s");
  for (bool torus : {false, true}) {
    for (double target : {1e4, 1e5, 1e6}) {
      if (target > maxTriangles) break;
      const Mesh mesh = WithTriangles(torus, target);
      const int runs = target < 5e5 ? 3 : 1;
      PainterResult result;
      const double sort = Best(runs, [&] { result = Paint({&mesh}, camera); });
      const double fill = Best(runs, [&] {
        Image image(camera.Width(), camera.Height(), Color{1, 1, 1, 1});
        for (const FilledPolygon& p : result.drawing.polygons) FillPolygon(image, {p.points}, p.fill);
      });
      const std::size_t svgBytes = SvgString(result.drawing).size();
      const Lighting light = Lighting::Headlight({4, -6, 3.5}, {0, 0, 1});
      const double zbuffer = Best(runs, [&] {
        ZBuffer z(camera);
        z.Draw(mesh, light, {.shading = Shading::kPhong});
      });
      std::printf("%-7s %10zu %10zu %8zu %9zu %10.4f %10.4f %10.4f %12zu %10.4f\n", torus ? "torus" : "sphere",
                  mesh.TriangleCount(), result.drawing.polygons.size(), result.splits, result.reorders, sort, fill,
                  sort + fill, svgBytes, zbuffer);
    }
  }
  return 0;
}
