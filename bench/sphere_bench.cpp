// Sphere tessellation against OpenSCAD's UV sphere: for a unit sphere at chordal tolerances
// 1e-1 .. 1e-5, our triangle count, reported bound, measured deviation (both ways, sampled:
// kernel/mesh/deviation.h) and time; beside it the smallest OpenSCAD $fn whose sphere meets
// the same measured deviation, its triangle count and measured deviation, and the ratio of
// the triangle counts. Run: build/bench/bench_sphere
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "kernel/mesh/deviation.h"
#include "kernel/mesh/internal/geodesic.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"

using namespace gestalt;

namespace {

// The exact deviation of an inscribed convex polyhedron (the search uses it; the table
// reports the sampled measurement of the one found).
double ExactSag(const Mesh& m) { return internal::MaxInscribedSag(m, 1.0).sag; }

// The smallest $fn whose OpenSCAD sphere deviates at most `target`: from the estimate
// pi / sqrt(target) upward to the first that meets it, then down while smaller ones still do
// (checking a few more below, as the deviation is not monotone between odd and even $fn).
int SmallestFn(double target) {
  int fn = std::max(3, int(std::floor(3.0 / std::sqrt(target))));
  while (ExactSag(OpenScadSphere(1.0, {double(fn)})) > target) ++fn;
  for (int k = fn - 1; k >= std::max(3, fn - 8); --k) {
    if (ExactSag(OpenScadSphere(1.0, {double(k)})) <= target) fn = k;
  }
  return fn;
}

}  // namespace

int main() {
  std::printf("%-8s %10s %12s %12s %9s | %6s %10s %12s | %6s\n", "tol", "triangles", "bound", "measured", "time ms",
              "$fn", "triangles", "measured", "ratio");
  for (double tol : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    // Best of a few runs for the time.
    double ms = 1e300;
    Tessellated t;
    for (int run = 0; run < (tol < 1e-4 ? 2 : 5); ++run) {
      const auto start = std::chrono::steady_clock::now();
      t = Sphere(1.0, Tolerance::Chordal(tol));
      ms = std::min(ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    DeviationOptions options;
    options.surfaceSamplesPerTriangle = tol < 1e-4 ? 4.0 : 12.0;
    const ExactSurface sphere = SphereSurface(1.0);
    const double measured = MeasureDeviation(t.mesh, sphere, options).Max();
    const int fn = SmallestFn(measured);
    const Mesh scad = OpenScadSphere(1.0, {double(fn)});
    const double scadMeasured = MeasureDeviation(scad, sphere, options).Max();
    std::printf("%-8.0e %10zu %12.4e %12.4e %9.2f | %6d %10zu %12.4e | %6.2f\n", tol, t.mesh.TriangleCount(),
                t.chordalError, measured, ms, fn, scad.TriangleCount(), scadMeasured,
                double(scad.TriangleCount()) / double(t.mesh.TriangleCount()));
  }
  return 0;
}
