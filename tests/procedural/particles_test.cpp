// Particle systems (kernel/procedural/particles.h): the integrator against the exact ballistic
// path and RK4's own closed form, frames computed alone bitwise equal, collisions never inside.
#include "kernel/procedural/particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "kernel/core/transform.h"
#include "kernel/mesh/primitives.h"
#include "kernel/procedural/particle_collider.h"
#include "kernel/procedural/particle_geometry.h"
#include "kernel/procedural/terrain.h"

namespace gestalt {
namespace {

ParticleEmitter Burst(int count, Vec3 center, Vec3 direction, double speed, double lifetime) {
  ParticleEmitter e;
  e.burst = count;
  e.center = center;
  e.direction = direction;
  e.speed = speed;
  e.lifetime = lifetime;
  return e;
}

TEST(Particles, WithoutDragTheRk4PathIsTheParabola) {
  // Given one particle thrown at 45 degrees under gravity only
  ParticleSystemOptions o;
  o.emitters = {Burst(1, {1, 2, 3}, {1, 0, 1}, 10.0, 5.0)};
  o.step = 0.01;
  const ParticleSystem s(o);
  // When it is evaluated at times on and between the steps
  for (double t : {0.0, 0.01, 0.5, 1.234, 2.0, 4.99}) {
    const auto st = s.At(0, 0, t);
    ASSERT_TRUE(st);
    // Then it is x0 + v0 t + g t^2 / 2 to rounding (RK4 is exact for a quadratic path)
    const double c = 10.0 / std::sqrt(2.0);
    const Vec3 exact(1 + c * t, 2, 3 + c * t - 0.5 * 9.81 * t * t);
    EXPECT_LT((st->position - exact).norm(), 1e-12 * (1 + exact.norm())) << t;
    EXPECT_LT((st->velocity - Vec3(c, 0, c - 9.81 * t)).norm(), 1e-12 * 20) << t;
  }
  // and it is dead from its lifetime on
  EXPECT_FALSE(s.At(0, 0, 5.0));
  EXPECT_FALSE(s.At(0, 0, -0.1));
}

TEST(Particles, WithDragTheVelocityIsRk4sStabilityPolynomialAndConvergesAtOrderFour) {
  // Given linear drag k in a uniform wind: v' = g - k (v - w), exact v = v_inf + (v0 - v_inf) e^(-k t)
  ParticleSystemOptions o;
  o.emitters = {Burst(1, {0, 0, 0}, {1, 0, 0}, 20.0, 10.0)};
  o.forces.drag = 1.5;
  o.forces.wind = {0, 3, 0};
  const Vec3 v0(20, 0, 0), vInf = o.forces.wind + o.forces.gravity / o.forces.drag;
  const double t = 2.0;
  double previousError = 0.0;
  for (int n : {16, 32, 64}) {  // steps 1/8, 1/16, 1/32: t is exactly n steps
    o.step = t / n;
    const ParticleSystem s(o);
    const ParticleState st = *s.At(0, 0, t);
    // Then the velocity is v_inf + (v0 - v_inf) R(z)^n, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, z = -k h
    const double z = -o.forces.drag * o.step;
    const double r = 1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24;
    const Vec3 rk4 = vInf + std::pow(r, n) * (v0 - vInf);
    EXPECT_LT((st.velocity - rk4).norm(), 1e-12 * v0.norm()) << n;
    // and the position's error against the exact path falls like h^4
    const double exactDecay = std::exp(-o.forces.drag * t);
    const Vec3 exactPos = t * vInf + (1 - exactDecay) / o.forces.drag * (v0 - vInf);
    EXPECT_LT((BallisticState({Vec3::Zero(), v0}, o.forces, t).position - exactPos).norm(), 1e-12 * exactPos.norm());
    const double error = (st.position - exactPos).norm();
    EXPECT_LT(error, 1e-3) << n;
    if (previousError > 0) {
      EXPECT_GT(previousError / error, 14.0) << n;
      EXPECT_LT(previousError / error, 18.0) << n;
    }
    previousError = error;
  }
}

ParticleSystemOptions Spray(std::uint64_t seed) {
  ParticleEmitter e;
  e.shape = EmitterShape::kDisc;
  e.center = {0, 0, 2};
  e.radius = 0.3;
  e.rate = 400;
  e.start = 0;
  e.stop = 2;
  e.spread = 0.6;
  e.speed = 3;
  e.speedJitter = 0.3;
  e.lifetime = 1.5;
  e.lifetimeJitter = 0.3;
  ParticleSystemOptions o;
  o.emitters = {e};
  o.forces.drag = 0.5;
  o.forces.swirl = 0.7;
  o.seed = seed;
  return o;
}

bool BitwiseEqual(const ParticleFrame& a, const ParticleFrame& b) {
  if (a.particles.size() != b.particles.size()) return false;
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    const Particle &p = a.particles[i], &q = b.particles[i];
    if (p.emitter != q.emitter || p.index != q.index || p.state.position != q.state.position ||
        p.state.velocity != q.state.velocity || p.streak != q.streak || p.age != q.age) {
      return false;
    }
  }
  return true;
}

TEST(Particles, AFrameComputedAloneIsBitwiseTheSame) {
  // Given a spray with drag, a vortex and jittered start values
  const ParticleSystem s(Spray(7));
  const ParticleFrame alone = s.Frame(1.3, 0.05);
  // When the same frame is computed after others, by another system of the same options
  for (double t : {0.2, 0.9, 2.5}) (void)s.Frame(t, 0.05);
  const ParticleSystem again(Spray(7));
  // Then it is bitwise equal, and every particle equals its own evaluation alone
  EXPECT_TRUE(BitwiseEqual(alone, s.Frame(1.3, 0.05)));
  EXPECT_TRUE(BitwiseEqual(alone, again.Frame(1.3, 0.05)));
  ASSERT_GT(alone.particles.size(), 300u);
  for (std::size_t i = 0; i < alone.particles.size(); i += 37) {
    const Particle& p = alone.particles[i];
    const auto st = s.At(p.emitter, p.index, 1.3);
    ASSERT_TRUE(st);
    EXPECT_EQ(st->position, p.state.position);
    EXPECT_EQ(st->velocity, p.state.velocity);
    // and its streak runs from its state at t - shutter to its state now
    ASSERT_GE(p.streak.size(), 2u);
    EXPECT_EQ(p.streak.back(), p.state.position);
    if (p.age > 0.05) {
      EXPECT_LT((p.streak.front() - s.At(p.emitter, p.index, 1.3 - 0.05)->position).norm(), 1e-12);
    }
  }
  // A frame holds exactly the particles born in (t - lifetime, t]
  std::size_t alive = 0;
  for (std::uint64_t k = 0; k < s.Count(0); ++k) {
    const ParticleBirth b = s.Birth(0, k);
    alive += (b.time <= 1.3 && 1.3 < b.time + b.lifetime) ? 1 : 0;
  }
  EXPECT_EQ(alive, alone.particles.size());
  // Another seed gives other particles
  EXPECT_FALSE(BitwiseEqual(alone, ParticleSystem(Spray(8)).Frame(1.3, 0.05)));
}

TEST(Particles, EmittersPlaceAndAimWithinTheirShapes) {
  // Given a disc, a box and a surface emitter with a 20 degree cone
  const double spread = 20.0 * std::numbers::pi / 180.0;
  ParticleEmitter disc = Burst(500, {1, 1, 1}, {0, 1, 1}, 2.0, 1.0);
  disc.shape = EmitterShape::kDisc;
  disc.radius = 0.5;
  disc.spread = spread;
  ParticleEmitter box = Burst(500, {0, 0, 5}, {0, 0, 1}, 1.0, 1.0);
  box.shape = EmitterShape::kBox;
  box.halfExtent = {1, 2, 3};
  ParticleEmitter surface = Burst(500, {0, 0, 0}, {0, 0, 1}, 1.0, 1.0);
  surface.shape = EmitterShape::kSurface;
  surface.surface = Box({2, 2, 2}, true);
  surface.spread = spread;
  ParticleSystemOptions o;
  o.emitters = {disc, box, surface};
  const ParticleSystem s(o);
  const Vec3 axis = Vec3(0, 1, 1).normalized();
  for (std::uint64_t k = 0; k < 500; ++k) {
    const ParticleBirth d = s.Birth(0, k);
    const Vec3 r = d.state.position - disc.center;
    EXPECT_LT(std::abs(r.dot(axis)), 1e-12);
    EXPECT_LE(r.norm(), 0.5 + 1e-12);
    EXPECT_LE(std::acos(std::min(1.0, d.state.velocity.normalized().dot(axis))), spread + 1e-9);
    EXPECT_EQ(d.time, 0.0);
    const Vec3 b = s.Birth(1, k).state.position - box.center;
    EXPECT_TRUE(std::abs(b.x()) <= 1 && std::abs(b.y()) <= 2 && std::abs(b.z()) <= 3);
    // a surface particle lies on the cube's boundary and leaves within the cone of its face normal
    const ParticleBirth f = s.Birth(2, k);
    const Vec3 p = f.state.position;
    EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 1.0, 1e-12);
    int face = 0;
    p.cwiseAbs().maxCoeff(&face);
    const Vec3 normal = Vec3::Unit(face) * (p[face] > 0 ? 1.0 : -1.0);
    EXPECT_LE(std::acos(std::min(1.0, f.state.velocity.normalized().dot(normal))), spread + 1e-9);
  }
}

TEST(Particles, RateEmittersCountAndStratifyBirths) {
  ParticleEmitter e;
  e.rate = 250;
  e.start = 1.0;
  e.stop = 3.0;
  ParticleSystemOptions o;
  o.emitters = {e};
  const ParticleSystem s(o);
  ASSERT_EQ(s.Count(0), 500u);
  for (std::uint64_t k = 0; k < 500; ++k) {
    const double t = s.Birth(0, k).time;
    EXPECT_GE(t, 1.0 + k / 250.0);
    EXPECT_LT(t, 1.0 + (k + 1) / 250.0 + 1e-12);
  }
}

TEST(Particles, ChildrenStartWhereTheirParentDies) {
  // Given shells that burst into 10 stars each
  ParticleEmitter shells = Burst(3, {0, 0, 0}, {0, 0, 1}, 20.0, 1.0);
  shells.spread = 0.3;
  ParticleEmitter stars = Burst(10, {0, 0, 0}, {0, 0, 1}, 5.0, 0.8);
  stars.parent = 0;
  stars.spread = std::numbers::pi;
  ParticleSystemOptions o;
  o.emitters = {shells, stars};
  const ParticleSystem s(o);
  EXPECT_EQ(s.Count(1), 30u);
  // Then at the parent's death the children start at its last place, moving with it plus their own speed
  for (std::uint64_t k = 0; k < 30; ++k) {
    const ParticleBirth parent = s.Birth(0, k / 10);
    const double death = parent.time + parent.lifetime;
    EXPECT_FALSE(s.At(1, k, death - 1e-9));
    const ParticleState deathState = BallisticState(parent.state, o.forces, death);
    const ParticleState child = *s.At(1, k, death);
    EXPECT_LT((child.position - deathState.position).norm(), 1e-12 * 30);
    EXPECT_NEAR((child.velocity - deathState.velocity).norm(), 5.0, 1e-9);
  }
  const ParticleFrame f = s.Frame(1.5);
  EXPECT_EQ(f.particles.size(), 30u);
  for (const Particle& p : f.particles) EXPECT_EQ(p.emitter, 1u);
}

// True when p is strictly inside the box center ± half in the frame of `localFromWorld`.
bool InsideBox(const Vec3& p, const Transform& localFromWorld, const Vec3& half) {
  const Vec3 q = localFromWorld.Point(p);
  return std::abs(q.x()) < half.x() && std::abs(q.y()) < half.y() && std::abs(q.z()) < half.z();
}

TEST(Particles, CollisionsNeverPenetrateASolid) {
  // Given a rain of fast particles onto a tilted box, with restitution and friction
  const Vec3 half(1.0, 0.7, 0.5);
  const Transform worldFromLocal = Transform::Translate({0.2, -0.1, 0.0}) *
                                   Transform::Rotate(0.6, Vec3(1, 2, 0.5));
  const Mesh box = Box(2 * half, true).Transformed(worldFromLocal);
  ParticleEmitter rain;
  rain.shape = EmitterShape::kBox;
  rain.center = {0, 0, 3};
  rain.halfExtent = {1.5, 1.5, 0.2};
  rain.direction = {0.1, 0.2, -1};
  rain.spread = 0.4;
  rain.speed = 8.0;
  rain.rate = 3000;
  rain.stop = 0.5;
  rain.lifetime = 2.0;
  ParticleSystemOptions o;
  o.emitters = {rain};
  o.restitution = 0.6;
  o.friction = 0.1;
  o.step = 1.0 / 60;  // long steps: chords of 0.15 against a box of 1
  const ParticleSystem s(o, {std::make_shared<const ParticleCollider>(box)});
  const Transform localFromWorld = worldFromLocal.Inverse();
  // When frames are taken all along
  std::size_t checked = 0, bounced = 0;
  for (int f = 1; f <= 100; ++f) {
    const ParticleFrame frame = s.Frame(f * 0.013, 0.013);
    for (const Particle& p : frame.particles) {
      // Then no position and no streak point is ever inside the box
      ASSERT_FALSE(InsideBox(p.state.position, localFromWorld, half)) << "frame " << f << " particle " << p.index;
      for (const Vec3& q : p.streak) ASSERT_FALSE(InsideBox(q, localFromWorld, half));
      ++checked;
      bounced += p.state.velocity.z() > 0 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 50000u);
  EXPECT_GT(bounced, 1000u);  // and many particles did bounce off it
}

TEST(Particles, ADroppedParticleBouncesToRestitutionSquaredTimesItsHeight) {
  // Given a particle dropped from height 2 onto the plane z = 0 with restitution e = 0.6
  Mesh plane;
  plane.positions = {{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}};
  plane.triangles = {{0, 1, 2}, {0, 2, 3}};
  const double e = 0.6, h0 = 2.0, g = 9.81;
  double previousError = 0.0;
  for (double step : {1.0 / 120, 1.0 / 480}) {
    ParticleSystemOptions o;
    o.emitters = {Burst(1, {0, 0, h0}, {0, 0, 1}, 0.0, 3.0)};
    o.restitution = e;
    o.step = step;
    const ParticleSystem s(o, {std::make_shared<const ParticleCollider>(plane)});
    // When its height is sampled finely after the bounce (impact at sqrt(2 h0 / g) = 0.639 s)
    const double impact = std::sqrt(2 * h0 / g);
    double apex = 0.0;
    for (double t = impact + 0.01; t < impact + 2 * e * std::sqrt(2 * h0 / g) - 0.01; t += 1e-4) {
      apex = std::max(apex, s.At(0, 0, t)->position.z());
    }
    // Then it rises to e^2 h0 (the chord's linear velocity interpolation is first order in the step)
    const double error = std::abs(apex - e * e * h0);
    EXPECT_LT(error, 0.02 * e * e * h0) << step;
    if (previousError > 0) {
      EXPECT_LT(error, previousError / 2.5);
    }
    previousError = error;
  }
}

TEST(Particles, CollisionsNeverGoBelowAHeightField) {
  // Given a fractal terrain tile and particles thrown at it from above
  TerrainOptions to;
  to.cellSize = 4.0;
  to.amplitude = 0.8;
  to.seed = 3;
  const FractalTerrain terrain(to);
  const TerrainTessellated tile = terrain.TessellateLevel({{-4, -4}, {4, 4}}, 3, {.solid = true});
  ParticleEmitter e;
  e.shape = EmitterShape::kDisc;
  e.center = {0, 0, 3};
  e.radius = 1.5;
  e.direction = {0.3, 0, 1};
  e.spread = 1.0;
  e.speed = 3;
  e.rate = 2000;
  e.stop = 0.5;
  e.lifetime = 2.5;
  ParticleSystemOptions o;
  o.emitters = {e};
  o.restitution = 0.4;
  const ParticleSystem s(o, {ParticleCollider::FromTerrain(tile)});
  // The surface's height at (x, y): the triangle of faceId 0 whose projection holds the point
  const Mesh& m = tile.mesh;
  auto heightAt = [&](const Vec2& p, double& h) {
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
      if (m.faceIds[i] != 0) continue;
      const Vec3 &a = m.positions[m.triangles[i][0]], &b = m.positions[m.triangles[i][1]], &c = m.positions[m.triangles[i][2]];
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      const double u = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
      const double v = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
      if (u >= 0 && v >= 0 && u + v <= 1) {
        h = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
        return true;
      }
    }
    return false;
  };
  std::size_t checked = 0;
  for (int f = 1; f <= 25; ++f) {
    for (const Particle& p : s.Frame(f * 0.1).particles) {
      double h = 0;
      if (!heightAt(p.state.position.head<2>(), h)) continue;  // off the tile
      // Then every particle over the tile is above its surface
      ASSERT_GE(p.state.position.z(), h - 1e-12) << "frame " << f << " particle " << p.index;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000u);
}

TEST(Particles, InstancedGeometryHasASpherePerParticle) {
  const ParticleSystem s(Spray(1));
  const ParticleFrame f = s.Frame(1.0, 0.02);
  const Tessellated one = Sphere(0.01, Tolerance::Chordal(0.002));
  const Tessellated spheres = ParticleSpheres(f, 0.01, Tolerance::Chordal(0.002));
  EXPECT_EQ(spheres.mesh.TriangleCount(), one.mesh.TriangleCount() * f.particles.size());
  EXPECT_EQ(spheres.chordalError, one.chordalError);
  const Tessellated tubes = ParticleTubes(f, 0.005, Tolerance::Chordal(0.001));
  EXPECT_GT(tubes.mesh.TriangleCount(), f.particles.size());
}

TEST(Particles, BadOptionsAreRefusedWithTheirName) {
  ParticleSystemOptions o;
  o.emitters = {Burst(1, {0, 0, 0}, {0, 0, 0}, 1, 1)};
  EXPECT_THROW({ ParticleSystem s(o); }, InvalidInput);
  o.emitters = {Burst(1, {0, 0, 0}, {0, 0, 1}, 1, -1)};
  try {
    ParticleSystem s(o);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("emitter 0: lifetime"), std::string::npos) << e.what();
  }
  o.emitters = {Burst(1, {0, 0, 0}, {0, 0, 1}, 1, 1)};
  o.step = 0;
  EXPECT_THROW({ ParticleSystem s(o); }, InvalidInput);
  o.step = 0.01;
  o.restitution = 1.5;
  EXPECT_THROW({ ParticleSystem s(o); }, InvalidInput);
  o.restitution = 0.5;
  ParticleEmitter child = Burst(5, {0, 0, 0}, {0, 0, 1}, 1, 1);
  child.parent = 1;  // not an earlier emitter
  o.emitters.push_back(child);
  EXPECT_THROW({ ParticleSystem s(o); }, InvalidInput);
  o.emitters.pop_back();
  ParticleEmitter huge;
  huge.rate = 1e9;
  huge.stop = 1e3;
  o.emitters = {huge};
  EXPECT_THROW({ ParticleSystem s(o); }, InvalidInput);  // more than 2^28 particles
  const ParticleSystem fine(ParticleSystemOptions{});
  EXPECT_THROW(fine.Frame(std::nan(""), 0), InvalidInput);
  EXPECT_THROW(ParticleCollider(Mesh{}), InvalidInput);
}

}  // namespace
}  // namespace gestalt
