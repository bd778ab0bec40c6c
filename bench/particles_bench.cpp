// Particle systems (kernel/procedural/particles.h): particle-steps per second for one frame of
// 10k and 1M particles (with and without a collider), and the RK4 integrator's error against
// the exact path under gravity and linear drag per step size. Prints tables (docs/BENCHMARKS.md).
//   bench_particles [--quick]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>

#include "kernel/procedural/particle_collider.h"
#include "kernel/procedural/particles.h"

namespace {

using namespace gestalt;
using Clock = std::chrono::steady_clock;

ParticleSystemOptions Cloud(int count) {
  ParticleEmitter e;
  e.shape = EmitterShape::kDisc;
  e.center = {0, 0, 1};
  e.radius = 0.5;
  e.burst = count;
  e.spread = 0.8;
  e.speed = 4;
  e.speedJitter = 0.2;
  e.lifetime = 10;
  ParticleSystemOptions o;
  o.emitters = {e};
  o.forces.drag = 0.3;
  o.forces.swirl = 0.5;
  o.step = 1.0 / 240;
  return o;
}

void Throughput(bool quick) {
  Mesh ground;
  ground.positions = {{-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0}};
  ground.triangles = {{0, 1, 2}, {0, 2, 3}};
  const auto collider = std::make_shared<const ParticleCollider>(ground);
  std::printf("one frame at t = 0.5 s (120 RK4 steps of 1/240 s per particle, disc burst, drag and swirl)\n");
  std::printf("%-10s %-10s %12s %10s %16s\n", "particles", "collider", "steps", "time s", "steps / s");
  for (int count : {10000, 1000000}) {
    if (quick && count > 10000) continue;
    for (bool withGround : {false, true}) {
      const ParticleSystem s(Cloud(count), withGround ? std::vector<std::shared_ptr<const ParticleCollider>>{collider}
                                                      : std::vector<std::shared_ptr<const ParticleCollider>>{});
      double best = 1e300;
      std::uint64_t steps = 0;
      for (int r = 0; r < (count > 10000 ? 1 : 3); ++r) {
        const auto t0 = Clock::now();
        const ParticleFrame f = s.Frame(0.5);
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
        steps = f.steps;
      }
      std::printf("%-10d %-10s %12llu %10.3f %16.3g\n", count, withGround ? "ground" : "none",
                  static_cast<unsigned long long>(steps), best, static_cast<double>(steps) / best);
    }
  }
}

void IntegratorError() {
  ParticleEmitter e;
  e.burst = 1;
  e.direction = {1, 0, 1};
  e.speed = 20;
  e.lifetime = 100;
  ParticleSystemOptions o;
  o.emitters = {e};
  o.forces.drag = 1.0;
  o.forces.wind = {0, 3, 0};
  const double t = 2.0;
  const ParticleState start{Vec3::Zero(), 20.0 * Vec3(1, 0, 1).normalized()};
  const ParticleState exact = BallisticState(start, o.forces, t);
  std::printf("\nRK4 against the exact path, t = 2 s, v0 = 20 m/s at 45 deg, drag 1 /s, wind 3 m/s\n");
  std::printf("%-10s %14s %14s %8s\n", "step s", "position err", "velocity err", "ratio");
  double previous = 0;
  for (double h : {1.0 / 8, 1.0 / 16, 1.0 / 32, 1.0 / 64, 1.0 / 128, 1.0 / 240}) {
    o.step = h;
    const ParticleState st = *ParticleSystem(o).At(0, 0, t);
    const double ep = (st.position - exact.position).norm(), ev = (st.velocity - exact.velocity).norm();
    std::printf("%-10.5g %14.3e %14.3e %8.2f\n", h, ep, ev, previous > 0 ? previous / ep : 0.0);
    previous = ep;
  }
  o.forces.drag = 0.0;
  o.step = 1.0 / 240;
  const ParticleState noDrag = *ParticleSystem(o).At(0, 0, t);
  std::printf("without drag (parabola), step 1/240: position error %.3e m\n",
              (noDrag.position - BallisticState(start, o.forces, t).position).norm());
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  Throughput(quick);
  IntegratorError();
  return 0;
}
