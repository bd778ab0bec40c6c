// Mesh level of detail (kernel/mesh/simplify.h): triangles against the proven Hausdorff bound for
// the teapot, a sphere and a torus, beside uniform re-tessellation of the exact shape at the
// same bound where there is one (the primitives' chordal bound). Prints a table (BENCHMARKS.md).
//   bench_simplify [teapot.bpt]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/bpt_reader.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/simplify.h"

namespace {

using namespace gestalt;

void Row(const char* name, const Mesh& input, double tol, long uniform) {
  const auto t0 = std::chrono::steady_clock::now();
  const SimplifyResult r = Simplify(input, {.tolerance = tol});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-22s %8zu %8.0e %8zu %12.4e %12.4e %6d %6s %8.2f %10s\n", name, input.TriangleCount(), tol,
              r.mesh.TriangleCount(), r.hausdorffUpper, r.hausdorffLower, r.rounds, r.valid ? "yes" : "no", s,
              uniform > 0 ? std::to_string(uniform).c_str() : "-");
}

}  // namespace

int main(int argc, char** argv) {
  std::string teapot = argc > 1 ? argv[1] : std::string(GESTALT_SHARED_DATA) + "/teapot.bpt";
  if (!std::filesystem::exists(teapot)) teapot = "/work/shared/data/teapot.bpt";
  std::printf("%-22s %8s %8s %8s %12s %12s %6s %6s %8s %10s\n", "input", "tris", "tol", "result", "proven <=",
              "attained", "rounds", "closed", "time s", "uniform");
  const Mesh pot = ReadBptAsMesh(teapot, Tolerance::Chordal(1e-3));
  for (double tol : {1e-2, 3e-2, 1e-1}) Row("teapot (1e-3 patches)", pot, tol, 0);
  const Tessellated sphere = Sphere(1.0, Tolerance::Chordal(1e-4));
  for (double tol : {1e-3, 1e-2}) {
    Row("sphere r=1 (1e-4)", sphere.mesh, tol,
        static_cast<long>(Sphere(1.0, Tolerance::Chordal(tol - sphere.chordalError)).mesh.TriangleCount()));
  }
  const Tessellated torus = Torus(1.0, 0.3, Tolerance::Chordal(2e-4));
  for (double tol : {1e-3, 1e-2}) {
    Row("torus 1/0.3 (2e-4)", torus.mesh, tol,
        static_cast<long>(Torus(1.0, 0.3, Tolerance::Chordal(tol - torus.chordalError)).mesh.TriangleCount()));
  }
  return 0;
}
