#include "kernel/procedural/internal/particle_emit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/procedural/internal/hash.h"

namespace gestalt::internal {
namespace {

// Distinguishes particle hashes from the terrain's and the L-systems' under the same seed.
constexpr std::uint64_t kParticleTag = 0x7061727469636c65ULL;  // "particle"

// Two unit vectors completing unit `n` to a right-handed orthonormal frame (Frisvad's
// construction with the Duff et al. 2017 sign fix: no branch on a near-zero component).
void Basis(const Vec3& n, Vec3& b1, Vec3& b2) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  b1 = Vec3(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  b2 = Vec3(b, sign + n.y() * n.y() * a, -n.y());
}

[[noreturn]] void Bad(std::size_t e, const std::string& what) {
  throw InvalidInput("ParticleSystem: emitter " + std::to_string(e) + ": " + what);
}

}  // namespace

std::uint64_t ParticleHash(std::uint64_t seed, std::size_t e, std::uint64_t k) {
  return HashCombine(HashCombine(HashCombine(Mix64(seed), kParticleTag), e), k);
}

std::uint64_t Attribute(std::uint64_t particleHash, std::uint64_t i) { return HashCombine(particleHash, i); }

Vec3 ConeDirection(const Vec3& axis, double spread, double u, double v) {
  const double cosMax = spread >= std::numbers::pi ? -1.0 : std::cos(spread);
  const double cosT = 1.0 - u * (1.0 - cosMax);
  const double sinT = std::sqrt(std::max(0.0, 1.0 - cosT * cosT));
  const double phi = 2.0 * std::numbers::pi * v;
  Vec3 b1, b2;
  Basis(axis, b1, b2);
  return cosT * axis + sinT * (std::cos(phi) * b1 + std::sin(phi) * b2);
}

std::vector<double> PrefixAreas(const Mesh& surface) {
  std::vector<double> sums;
  sums.reserve(surface.triangles.size());
  double total = 0.0;
  for (const auto& t : surface.triangles) {
    const Vec3 &a = surface.positions[t[0]], &b = surface.positions[t[1]], &c = surface.positions[t[2]];
    total += 0.5 * (b - a).cross(c - a).norm();
    sums.push_back(total);
  }
  return sums;
}

EmitPlace EmitterPlace(const ParticleEmitter& em, const std::vector<double>& prefixAreas, std::uint64_t h) {
  const double u = UnitInterval(Attribute(h, 2)), v = UnitInterval(Attribute(h, 3)), w = UnitInterval(Attribute(h, 4));
  const Vec3 axis = em.direction.normalized();
  switch (em.shape) {
    case EmitterShape::kPoint: return {em.center, axis};
    case EmitterShape::kDisc: {
      Vec3 b1, b2;
      Basis(axis, b1, b2);
      const double r = em.radius * std::sqrt(u), phi = 2.0 * std::numbers::pi * v;
      return {em.center + r * (std::cos(phi) * b1 + std::sin(phi) * b2), axis};
    }
    case EmitterShape::kBox:
      return {em.center + Vec3(em.halfExtent.x() * (2 * u - 1), em.halfExtent.y() * (2 * v - 1),
                               em.halfExtent.z() * (2 * w - 1)),
              axis};
    case EmitterShape::kSurface: {
      const double target = UnitInterval(Attribute(h, 5)) * prefixAreas.back();
      const auto it = std::upper_bound(prefixAreas.begin(), prefixAreas.end(), target);
      const std::size_t tri = std::min<std::size_t>(it - prefixAreas.begin(), prefixAreas.size() - 1);
      const auto& t = em.surface.triangles[tri];
      const Vec3 &a = em.surface.positions[t[0]], &b = em.surface.positions[t[1]], &c = em.surface.positions[t[2]];
      const double su = std::sqrt(u);  // uniform on the triangle (Osada et al. 2002)
      const Vec3 p = (1 - su) * a + su * (1 - v) * b + su * v * c;
      const Vec3 n = (b - a).cross(c - a);
      return {p, n.norm() > 0.0 ? Vec3(n.normalized()) : axis};
    }
  }
  return {em.center, axis};
}

void CheckEmitter(const std::vector<ParticleEmitter>& emitters, std::size_t e) {
  const ParticleEmitter& em = emitters[e];
  if (!em.center.allFinite() || !em.halfExtent.allFinite() || !em.baseVelocity.allFinite() ||
      !std::isfinite(em.radius) || !std::isfinite(em.speed) || !std::isfinite(em.spread)) {
    Bad(e, "non-finite center, half extent, base velocity, radius, speed or spread");
  }
  if (!em.direction.allFinite() || !(em.direction.norm() > 0.0)) Bad(e, "direction must be a non-zero vector");
  if (em.radius < 0.0 || (em.halfExtent.array() < 0.0).any()) Bad(e, "radius and half extent must be >= 0");
  if (em.speed < 0.0 || em.spread < 0.0) Bad(e, "speed and spread must be >= 0");
  if (!(em.speedJitter >= 0.0 && em.speedJitter <= 1.0)) Bad(e, "speed_jitter must be in [0, 1]");
  if (!(em.lifetime > 0.0) || !std::isfinite(em.lifetime)) Bad(e, "lifetime must be positive and finite");
  if (!(em.lifetimeJitter >= 0.0 && em.lifetimeJitter < 1.0)) Bad(e, "lifetime_jitter must be in [0, 1)");
  if (em.burst < 0) Bad(e, "burst must be >= 0");
  if (em.parent >= 0) {
    if (static_cast<std::size_t>(em.parent) >= e) Bad(e, "parent must be an earlier emitter");
    if (emitters[static_cast<std::size_t>(em.parent)].parent >= 0) Bad(e, "parent must not be a child emitter itself");
    if (em.burst == 0) Bad(e, "a child emitter needs burst > 0 (particles per parent)");
    return;
  }
  if (!std::isfinite(em.start) || !std::isfinite(em.stop) || !std::isfinite(em.rate)) Bad(e, "non-finite start, stop or rate");
  if (em.burst == 0 && !(em.rate >= 0.0)) Bad(e, "rate must be >= 0");
  if (em.burst == 0 && em.stop < em.start) Bad(e, "stop must not be before start");
  if (em.shape == EmitterShape::kSurface) {
    if (em.surface.triangles.empty()) Bad(e, "a surface emitter needs a mesh with triangles");
    for (const auto& t : em.surface.triangles)
      for (std::uint32_t v : t)
        if (v >= em.surface.positions.size()) Bad(e, "surface vertex index " + std::to_string(v) + " out of range");
    for (const Vec3& p : em.surface.positions)
      if (!p.allFinite()) Bad(e, "surface has a non-finite vertex");
    if (!(PrefixAreas(em.surface).back() > 0.0)) Bad(e, "surface has zero area");
  }
}

}  // namespace gestalt::internal
