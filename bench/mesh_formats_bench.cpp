// Write and read time and file size of every mesh format on a 1M-triangle UV sphere with unit
// normals (STL, PLY, 3MF and OBJ drop the normals; glTF and Draco keep them). Best of `runs`;
// files in a temporary directory (page cache: this measures the formatters and parsers).
//
//   bench_mesh_formats [runs]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/mesh/primitives.h"

namespace {

using gestalt::Mesh;

template <typename F>
double BestSeconds(int runs, F&& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

struct Case {
  const char* label;
  const char* extension;
  gestalt::MeshWriteOptions options;
};

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
  Mesh sphere = gestalt::UvSphere(1.0, 1000, 501);
  for (const gestalt::Vec3& p : sphere.positions) sphere.normals.push_back(p.normalized());
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gestalt_bench_formats";
  std::filesystem::create_directories(dir);
  const std::vector<Case> cases = {
      {"STL binary", "stl", {}},
      {"PLY binary", "ply", {}},
      {"OBJ", "obj", {}},
      {"3MF", "3mf", {}},
      {"glTF (.gltf)", "gltf", {}},
      {"glTF (.glb)", "glb", {}},
      {"Draco 14 bits", "drc", {.dracoPositionBits = 14}},
      {"Draco 11 bits", "drc", {.dracoPositionBits = 11}},
      {"Draco lossless", "drc", {.dracoPositionBits = 0, .dracoNormalBits = 0}},
  };
  std::printf("UV sphere r=1: %zu vertices, %zu triangles, best of %d\n", sphere.VertexCount(), sphere.TriangleCount(), runs);
  std::printf("%-16s %9s %9s %11s\n", "format", "write s", "read s", "size MB");
  for (const Case& c : cases) {
    const std::string path = (dir / (std::string("sphere.") + c.extension)).string();
    const double write = BestSeconds(runs, [&] { gestalt::WriteMesh(sphere, path, c.options); });
    std::size_t triangles = 0;
    const double read = BestSeconds(runs, [&] { triangles = gestalt::ReadMesh(path).TriangleCount(); });
    if (triangles != sphere.TriangleCount()) std::fprintf(stderr, "%s: read %zu triangles\n", c.label, triangles);
    std::printf("%-16s %9.3f %9.3f %11.2f\n", c.label, write, read, std::filesystem::file_size(path) / 1e6);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
