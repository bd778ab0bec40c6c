// Particle systems (lecture 8.3.3): a set of particles that change under physical rules over
// time, are born from emitters and die after their lifetime; a dying particle may give birth to
// new ones (a firework's shell bursting into stars).
//
// Reproducible by construction (DESIGN.md, "Numbers"): particle k of emitter e has every start
// value (birth time, position, direction, speed, lifetime) from a hash of (seed, e, k, attribute),
// and its path is integrated from its own birth with steps on its own clock. So the state of
// any particle at any time is a pure function of (options, e, k, t): a frame is computed alone,
// without the frames before it, and is bitwise the same in any order, on any thread.
//
// Motion: x' = v, v' = a(x, v) = gravity - drag (v - wind(x)), the wind field
// wind(x) = wind + swirl · (e_z x (x - swirlCenter)) (a uniform wind plus a vortex about the
// vertical axis). The integrator is the classical fourth-order Runge-Kutta method (RK4) with the
// fixed step `step`: global error O(step^4). Without drag the exact path is a parabola, which
// RK4 reproduces to rounding (its stages integrate polynomials of degree <= 4 exactly); with
// drag and a uniform wind the exact path is BallisticState below, and RK4's velocity is exactly
// v_inf + (v0 - v_inf) R(-drag step)^n with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24 (the stability
// polynomial), against the exact factor e^(-drag t). Measured in docs/BENCHMARKS.md.
//
// Collisions (colliders.h): each step's chord p0 -> p1 is tested against the colliders' triangles;
// at the first hit the particle is put on the chord just before the hit point, its velocity
// there (interpolated along the step) is reflected: the normal part times -restitution, the
// tangential part times (1 - friction), and the rest of the step is integrated from there (at
// most kMaxBouncesPerStep times; then the particle rests for the rest of the step). Every
// position a particle ever takes is on the free side of the chord's first crossing, so a
// particle that starts outside a closed collider never enters it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "kernel/core/vec.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

class ParticleCollider;  // kernel/procedural/particle_collider.h

enum class EmitterShape {
  kPoint,    // at `center`
  kDisc,     // uniform on the disc of `radius` about `center`, perpendicular to `direction`
  kBox,      // uniform in the box center ± halfExtent
  kSurface,  // uniform (by area) on the triangles of `surface`; directions about each face normal
};

struct ParticleEmitter {
  EmitterShape shape = EmitterShape::kPoint;
  Vec3 center = Vec3::Zero();
  double radius = 0.0;                 // kDisc
  Vec3 halfExtent = Vec3::Zero();      // kBox
  Mesh surface;                        // kSurface (at least one triangle of positive area)
  // Emission: `rate` particles per second over [start, stop), particle k born at
  // start + (k + u_k) / rate with u_k in [0, 1) from the hash (stratified); or, with burst > 0,
  // `burst` particles all at `start`.
  double rate = 100.0;
  double start = 0.0;
  double stop = 1.0;
  int burst = 0;
  // A child emitter (parent >= 0, the index of an earlier emitter that has no parent itself):
  // every particle of the parent, when it dies, gives `burst` particles at its place of death,
  // each with the parent's velocity there plus its own; rate, start, stop and the place are
  // then unused.
  int parent = -1;
  // Start velocity: speed · (1 + speedJitter · r) along a direction uniform on the spherical cap
  // of half-angle `spread` (radians) about `direction` (about the face normal for kSurface),
  // plus `baseVelocity`. r in [-1, 1) from the hash.
  Vec3 direction = Vec3::UnitZ();
  double spread = 0.0;
  double speed = 1.0;
  double speedJitter = 0.0;            // in [0, 1]
  Vec3 baseVelocity = Vec3::Zero();
  double lifetime = 1.0;               // seconds (> 0), times (1 + lifetimeJitter · r)
  double lifetimeJitter = 0.0;         // in [0, 1)
};

struct ParticleForces {
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
  double drag = 0.0;                   // linear drag coefficient (1/s, >= 0)
  Vec3 wind = Vec3::Zero();            // the uniform part of the wind field
  double swirl = 0.0;                  // angular speed (rad/s) of the vortex part
  Vec3 swirlCenter = Vec3::Zero();
};

// Largest number of collisions resolved within one step of one particle.
inline constexpr int kMaxBouncesPerStep = 4;
// Largest number of particles a system may hold over its whole run (a frame's size is bounded
// by it too); larger systems are refused before anything is allocated.
inline constexpr std::size_t kMaxParticles = std::size_t{1} << 28;
// Largest number of RK4 steps from a particle's birth to any time asked for (lifetime / step).
inline constexpr double kMaxStepsPerLife = 1e7;

struct ParticleSystemOptions {
  std::vector<ParticleEmitter> emitters;
  ParticleForces forces;
  double step = 1.0 / 240.0;           // RK4 step (seconds, > 0)
  double restitution = 0.5;            // normal velocity kept at a bounce, in [0, 1]
  double friction = 0.0;               // tangential velocity lost at a bounce, in [0, 1]
  std::uint64_t seed = 0;
};

// Position and velocity at one instant.
struct ParticleState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
};

// A particle alive at a frame's time.
struct Particle {
  std::uint32_t emitter = 0;
  std::uint64_t index = 0;             // k within its emitter
  ParticleState state;
  double age = 0.0;                    // seconds since birth
  double lifetime = 0.0;
  std::vector<Vec3> streak;            // positions over the shutter, oldest first (empty without)
};

struct ParticleFrame {
  double time = 0.0;
  std::vector<Particle> particles;     // by emitter, then index
  std::uint64_t steps = 0;             // RK4 steps taken to compute it (for benchmarks)
};

// Where and when particle k of an emitter starts.
struct ParticleBirth {
  double time = 0.0;
  double lifetime = 0.0;
  ParticleState state;
};

class ParticleSystem {
 public:
  // Throws InvalidInput naming the emitter and field for a bad option (non-finite, a negative
  // rate, stop < start, a bad parent, an empty surface, ...), or for a system of more than
  // kMaxParticles particles or a lifetime of more than kMaxStepsPerLife steps.
  ParticleSystem(ParticleSystemOptions options, std::vector<std::shared_ptr<const ParticleCollider>> colliders = {});

  const ParticleSystemOptions& Options() const { return options_; }
  // Number of particles emitter e gives over the whole run.
  std::uint64_t Count(std::size_t e) const;
  // Start of particle k of a root emitter (parent < 0); InvalidInput for a child emitter or k
  // out of range.
  ParticleBirth Birth(std::size_t e, std::uint64_t k) const;
  // The state of particle k of emitter e at time t, or nothing if it is not alive then
  // (t before its birth or at / after its death).
  std::optional<ParticleState> At(std::size_t e, std::uint64_t k, double t) const;
  // Every particle alive at time t; with shutter > 0 each carries its streak, its positions over
  // [max(t - shutter, birth), t] at the RK4 steps inside and at both ends. Parallel over
  // particles; the result does not depend on the thread count.
  ParticleFrame Frame(double t, double shutter = 0.0) const;

 private:
  struct Track;
  ParticleBirth RootBirth(std::size_t e, std::uint64_t k) const;
  ParticleBirth ChildBirth(std::size_t e, std::uint64_t k, const ParticleState& parentDeath, double deathTime) const;
  // Integrates from `birth` to time t (birth.time <= t), appending positions at or after
  // `streakFrom` to `streak` when given; returns the state and counts steps.
  ParticleState Integrate(const ParticleBirth& birth, double t, double streakFrom, std::vector<Vec3>* streak,
                          std::uint64_t& steps) const;
  ParticleState Advance(const ParticleState& s, double h) const;  // one step, with collisions
  ParticleState Rk4(const ParticleState& s, double h) const;
  Vec3 Acceleration(const Vec3& x, const Vec3& v) const;
  double MaxLifetime(std::size_t e) const;

  ParticleSystemOptions options_;
  std::vector<std::shared_ptr<const ParticleCollider>> colliders_;
  std::vector<std::vector<double>> surfaceAreas_;  // per kSurface emitter: prefix sums of areas
};

// The exact path under gravity and linear drag in a uniform wind (swirl ignored):
// v(t) = v_inf + (v0 - v_inf) e^(-drag t), v_inf = wind + gravity / drag;
// x(t) = x0 + v_inf t + (v0 - v_inf) (1 - e^(-drag t)) / drag; without drag the parabola
// x0 + v0 t + gravity t^2 / 2. For measuring the integrator; no collisions.
ParticleState BallisticState(const ParticleState& start, const ParticleForces& forces, double t);

}  // namespace gestalt
