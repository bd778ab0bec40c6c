// Evaluations per second of the curve evaluators, and the sphere by revolution beside the
// sphere primitive at the same measured error (issue 3's benchmarks). Prints two tables.
//   bench_curve_eval
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "kernel/curve/bezier.h"
#include "kernel/curve/bspline.h"
#include "kernel/curve/conic.h"
#include "kernel/curve/draw.h"
#include "kernel/mesh/deviation.h"
#include "kernel/mesh/primitives.h"
#include "kernel/surface/revolve.h"

namespace {

using namespace gestalt;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }

// Best of three runs of f, which does `count` evaluations; returns evaluations per second.
template <class F>
double Rate(std::size_t count, F&& f) {
  double best = 1e300;
  for (int run = 0; run < 3; ++run) {
    const auto t = Clock::now();
    f();
    best = std::min(best, Seconds(t));
  }
  return count / best;
}

volatile double sink = 0;

void EvaluatorTable() {
  std::printf("evaluations per second (3D points, best of 3)\n");
  std::printf("degree  de Casteljau    Horner    fwd differences  de Boor (clamped, 8 spans)\n");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {3, 5, 10}) {
    std::vector<Point<3>> pts(n + 1);
    for (auto& p : pts) p = Point<3>(u(rng), u(rng), u(rng));
    const Bezier<3> b(pts);
    const int samples = 200000;
    const double casteljau = Rate(samples, [&] {
      for (int i = 0; i <= samples; ++i) sink = sink + b.Evaluate(double(i) / samples).x();
    });
    const double horner = Rate(samples + 1, [&] {
      sink = sink + SampleUniform(b, samples, UniformMethod::kHorner).back().x();
    });
    const double forward = Rate(samples + 1, [&] {
      sink = sink + SampleUniform(b, samples, UniformMethod::kForwardDifferences).back().x();
    });
    std::vector<Point<3>> cps(n + 8);
    for (auto& p : cps) p = Point<3>(u(rng), u(rng), u(rng));
    const BSpline<3> s = BSpline<3>::Clamped(n, cps);
    const auto [lo, hi] = s.Domain();
    const double deboor = Rate(samples, [&] {
      for (int i = 0; i <= samples; ++i) sink = sink + s.Evaluate(lo + (hi - lo) * i / samples).x();
    });
    std::printf("%4d    %10.3g  %10.3g  %12.3g      %10.3g\n", n, casteljau, horner, forward, deboor);
  }
}

void SphereTable() {
  std::printf("\nunit sphere: revolution of the exact NURBS half circle vs the sphere primitive\n");
  std::printf("tolerance   revolve: triangles  measured     time s | primitive: triangles  measured     time s\n");
  const Nurbs<2> half = CircularArc(Vec2(0, 0), 1.0, -std::numbers::pi / 2, std::numbers::pi / 2);
  for (double tol : {1e-2, 1e-3, 1e-4}) {
    auto t = Clock::now();
    RevolveOptions o;
    o.tolerance = Tolerance::Chordal(tol);
    const Tessellated rev = Revolve(half, o);
    const double tr = Seconds(t);
    t = Clock::now();
    const Tessellated prim = Sphere(1.0, Tolerance::Chordal(tol));
    const double tp = Seconds(t);
    const Deviation dr = MeasureDeviation(rev.mesh, SphereSurface(1.0));
    const Deviation dp = MeasureDeviation(prim.mesh, SphereSurface(1.0));
    std::printf("%-9.0e   %10zu        %.3e   %.4f | %10zu          %.3e   %.4f\n", tol, rev.mesh.TriangleCount(),
                std::max(dr.meshToSurface, dr.surfaceToMesh), tr, prim.mesh.TriangleCount(),
                std::max(dp.meshToSurface, dp.surfaceToMesh), tp);
  }
}

}  // namespace

int main() {
  EvaluatorTable();
  SphereTable();
  return 0;
}
