// z-buffer throughput at 1920 x 1080: a UV sphere of 10k, 100k and 1M triangles filling most of
// the frame, drawn with each shading. Prints a table (docs/BENCHMARKS.md quotes it).
//   bench_render_raster [--quick]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "render/framing.h"
#include "render/zbuffer.h"

namespace {

using namespace gestalt;

Mesh UvSphere(int rings, int segments) {
  Mesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = std::numbers::pi * i / rings, phi = 2 * std::numbers::pi * j / segments;
      m.positions.push_back({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  m.normals = m.positions;
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = i * segments + j, b = i * segments + (j + 1) % segments;
      m.triangles.push_back({a, a + segments, b + segments});
      m.triangles.push_back({a, b + segments, b});
    }
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const Vec3 view = ViewDirection(StandardView::kIso);
  BBox bounds;
  bounds.Add(Vec3(-1, -1, -1));
  bounds.Add(Vec3(1, 1, 1));
  const Camera camera = FrameBox(bounds, view, 1920, 1080);
  const Lighting lighting = Lighting::Headlight(view, UpForViewDirection(view));
  std::printf("z-buffer, 1920 x 1080, UV sphere filling the frame height, one thread\n");
  std::printf("%10s  %10s  %10s  %10s  %10s\n", "triangles", "ids only", "flat", "Gouraud", "Phong");
  for (int rings : {50, 158, 500}) {
    if (quick && rings > 158) break;
    const Mesh sphere = UvSphere(rings, 2 * rings);
    std::printf("%10zu", sphere.TriangleCount());
    for (Shading shading : {Shading::kNone, Shading::kFlat, Shading::kGouraud, Shading::kPhong}) {
      double best = INFINITY;
      for (int rep = 0; rep < 3; ++rep) {
        const auto t0 = std::chrono::steady_clock::now();
        ZBuffer z(camera, {.keepColor = shading != Shading::kNone});
        z.Draw(sphere, lighting, {.shading = shading});
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::printf("  %8.1f ms", best * 1e3);
    }
    std::printf("\n");
  }
  return 0;
}
