#include "kernel/procedural/particles.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/procedural/internal/hash.h"
#include "kernel/procedural/internal/particle_emit.h"
#include "kernel/procedural/particle_collider.h"

namespace gestalt {
namespace {

using internal::Attribute;
using internal::SignedUnit;
using internal::UnitInterval;

// A particle is put this fraction of the collider's size before the point where its chord
// crosses the collider, so rounding cannot place it on the far side.
constexpr double kContactGap = 1e-9;

[[noreturn]] void Bad(const std::string& what) { throw InvalidInput("ParticleSystem: " + what); }

}  // namespace

// One unit of work of a frame: a root particle, or a parent whose burst of children is alive.
struct ParticleSystem::Track {
  std::uint32_t emitter = 0;
  std::uint64_t index = 0;
};

ParticleSystem::ParticleSystem(ParticleSystemOptions options, std::vector<std::shared_ptr<const ParticleCollider>> colliders)
    : options_(std::move(options)), colliders_(std::move(colliders)) {
  const ParticleForces& f = options_.forces;
  if (!f.gravity.allFinite() || !f.wind.allFinite() || !f.swirlCenter.allFinite() || !std::isfinite(f.swirl)) {
    Bad("non-finite gravity, wind or swirl");
  }
  if (!(f.drag >= 0.0) || !std::isfinite(f.drag)) Bad("drag must be >= 0 and finite");
  if (!(options_.step > 0.0) || !std::isfinite(options_.step)) Bad("step must be positive and finite");
  if (!(options_.restitution >= 0.0 && options_.restitution <= 1.0)) Bad("restitution must be in [0, 1]");
  if (!(options_.friction >= 0.0 && options_.friction <= 1.0)) Bad("friction must be in [0, 1]");
  for (const auto& c : colliders_)
    if (!c) Bad("a collider is null");
  surfaceAreas_.resize(options_.emitters.size());
  double total = 0.0;
  for (std::size_t e = 0; e < options_.emitters.size(); ++e) {
    internal::CheckEmitter(options_.emitters, e);
    const ParticleEmitter& em = options_.emitters[e];
    if (em.parent < 0 && em.shape == EmitterShape::kSurface) surfaceAreas_[e] = internal::PrefixAreas(em.surface);
    if (em.parent < 0 && em.burst == 0 && (em.stop - em.start) * em.rate > static_cast<double>(kMaxParticles)) {
      Bad("emitter " + std::to_string(e) + " would emit more than 2^28 particles");
    }
    total += static_cast<double>(Count(e));
    if (total > static_cast<double>(kMaxParticles)) Bad("the system would hold more than 2^28 particles");
    if (MaxLifetime(e) / options_.step > kMaxStepsPerLife) {
      Bad("emitter " + std::to_string(e) + ": lifetime / step above 1e7 steps");
    }
  }
}

std::uint64_t ParticleSystem::Count(std::size_t e) const {
  if (e >= options_.emitters.size()) Bad("no emitter " + std::to_string(e));
  const ParticleEmitter& em = options_.emitters[e];
  if (em.parent >= 0) return Count(static_cast<std::size_t>(em.parent)) * static_cast<std::uint64_t>(em.burst);
  if (em.burst > 0) return static_cast<std::uint64_t>(em.burst);
  return static_cast<std::uint64_t>(std::floor((em.stop - em.start) * em.rate));
}

double ParticleSystem::MaxLifetime(std::size_t e) const {
  const ParticleEmitter& em = options_.emitters[e];
  return em.lifetime * (1.0 + em.lifetimeJitter);
}

ParticleBirth ParticleSystem::RootBirth(std::size_t e, std::uint64_t k) const {
  const ParticleEmitter& em = options_.emitters[e];
  const std::uint64_t h = internal::ParticleHash(options_.seed, e, k);
  ParticleBirth b;
  b.time = em.burst > 0 ? em.start : em.start + (static_cast<double>(k) + UnitInterval(Attribute(h, 0))) / em.rate;
  b.lifetime = em.lifetime * (1.0 + em.lifetimeJitter * SignedUnit(Attribute(h, 1)));
  const internal::EmitPlace place = internal::EmitterPlace(em, surfaceAreas_[e], h);
  const Vec3 dir = internal::ConeDirection(place.axis, em.spread, UnitInterval(Attribute(h, 6)), UnitInterval(Attribute(h, 7)));
  const double speed = em.speed * (1.0 + em.speedJitter * SignedUnit(Attribute(h, 8)));
  b.state = {place.position, em.baseVelocity + speed * dir};
  return b;
}

ParticleBirth ParticleSystem::ChildBirth(std::size_t e, std::uint64_t k, const ParticleState& parentDeath,
                                         double deathTime) const {
  const ParticleEmitter& em = options_.emitters[e];
  const std::uint64_t h = internal::ParticleHash(options_.seed, e, k);
  ParticleBirth b;
  b.time = deathTime;
  b.lifetime = em.lifetime * (1.0 + em.lifetimeJitter * SignedUnit(Attribute(h, 1)));
  const Vec3 dir = internal::ConeDirection(em.direction.normalized(), em.spread, UnitInterval(Attribute(h, 6)),
                                           UnitInterval(Attribute(h, 7)));
  const double speed = em.speed * (1.0 + em.speedJitter * SignedUnit(Attribute(h, 8)));
  b.state = {parentDeath.position, parentDeath.velocity + em.baseVelocity + speed * dir};
  return b;
}

ParticleBirth ParticleSystem::Birth(std::size_t e, std::uint64_t k) const {
  if (k >= Count(e)) Bad("emitter " + std::to_string(e) + " has no particle " + std::to_string(k));
  if (options_.emitters[e].parent >= 0) Bad("Birth: emitter " + std::to_string(e) + " is a child emitter (use At)");
  return RootBirth(e, k);
}

Vec3 ParticleSystem::Acceleration(const Vec3& x, const Vec3& v) const {
  const ParticleForces& f = options_.forces;
  if (f.drag == 0.0) return f.gravity;
  Vec3 wind = f.wind;
  if (f.swirl != 0.0) wind += f.swirl * Vec3(-(x.y() - f.swirlCenter.y()), x.x() - f.swirlCenter.x(), 0.0);
  return f.gravity - f.drag * (v - wind);
}

ParticleState ParticleSystem::Rk4(const ParticleState& s, double h) const {
  const Vec3 k1x = s.velocity, k1v = Acceleration(s.position, s.velocity);
  const Vec3 x2 = s.position + 0.5 * h * k1x, v2 = s.velocity + 0.5 * h * k1v;
  const Vec3 k2x = v2, k2v = Acceleration(x2, v2);
  const Vec3 x3 = s.position + 0.5 * h * k2x, v3 = s.velocity + 0.5 * h * k2v;
  const Vec3 k3x = v3, k3v = Acceleration(x3, v3);
  const Vec3 x4 = s.position + h * k3x, v4 = s.velocity + h * k3v;
  const Vec3 k4x = v4, k4v = Acceleration(x4, v4);
  return {s.position + (h / 6.0) * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
          s.velocity + (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

ParticleState ParticleSystem::Advance(const ParticleState& s, double h) const {
  ParticleState cur = s;
  double remaining = h;
  for (int bounce = 0; bounce <= kMaxBouncesPerStep; ++bounce) {
    const ParticleState next = Rk4(cur, remaining);
    std::optional<ChordHit> first;
    double gap = 0.0;
    for (const auto& c : colliders_) {
      const std::optional<ChordHit> hit = c->FirstHit(cur.position, next.position);
      if (hit && (!first || hit->s < first->s)) {
        first = hit;
        gap = kContactGap * c->Scale();
      }
    }
    if (!first) return next;
    if (bounce == kMaxBouncesPerStep) break;  // rest where it is for the rest of the step
    const Vec3 chord = next.position - cur.position;
    const double len = chord.norm();
    const double sBack = std::max(0.0, first->s - (len > 0.0 ? gap / len : 1.0));
    const Vec3 v = cur.velocity + first->s * (next.velocity - cur.velocity);
    const Vec3 vn = v.dot(first->normal) * first->normal;
    cur.position = cur.position + sBack * chord;
    cur.velocity = (1.0 - options_.friction) * (v - vn) - options_.restitution * vn;
    remaining *= 1.0 - first->s;
  }
  return cur;
}

ParticleState ParticleSystem::Integrate(const ParticleBirth& birth, double t, double streakFrom, std::vector<Vec3>* streak,
                                        std::uint64_t& steps) const {
  const double h = options_.step;
  const double age = t - birth.time;
  const auto n = static_cast<std::uint64_t>(std::max(0.0, std::floor(age / h)));
  const bool wantStreak = streak && streakFrom < t;
  const double from = std::max(streakFrom, birth.time);
  ParticleState s = birth.state;
  if (wantStreak && from == birth.time) streak->push_back(s.position);
  for (std::uint64_t j = 0; j < n; ++j) {
    const double tj = birth.time + static_cast<double>(j) * h;
    const double tNext = birth.time + static_cast<double>(j + 1) * h;
    if (wantStreak && from > tj && from < tNext) streak->push_back(Advance(s, from - tj).position), ++steps;
    s = Advance(s, h);
    ++steps;
    if (wantStreak && tNext >= from && tNext < t) streak->push_back(s.position);
  }
  const double tn = birth.time + static_cast<double>(n) * h;
  if (wantStreak && from > tn && from < t) streak->push_back(Advance(s, from - tn).position), ++steps;
  if (t > tn) {
    s = Advance(s, t - tn);
    ++steps;
  }
  if (wantStreak) streak->push_back(s.position);
  return s;
}

std::optional<ParticleState> ParticleSystem::At(std::size_t e, std::uint64_t k, double t) const {
  if (k >= Count(e)) Bad("emitter " + std::to_string(e) + " has no particle " + std::to_string(k));
  std::uint64_t steps = 0;
  const ParticleEmitter& em = options_.emitters[e];
  ParticleBirth b;
  if (em.parent < 0) {
    b = RootBirth(e, k);
  } else {
    const auto pe = static_cast<std::size_t>(em.parent);
    const ParticleBirth pb = RootBirth(pe, k / static_cast<std::uint64_t>(em.burst));
    const double death = pb.time + pb.lifetime;
    if (!(t >= death)) return std::nullopt;
    b = ChildBirth(e, k, Integrate(pb, death, death, nullptr, steps), death);
  }
  if (!(t >= b.time && t < b.time + b.lifetime)) return std::nullopt;
  return Integrate(b, t, t, nullptr, steps);
}

ParticleFrame ParticleSystem::Frame(double t, double shutter) const {
  if (!std::isfinite(t)) Bad("Frame: time must be finite");
  if (!(shutter >= 0.0) || !std::isfinite(shutter)) Bad("Frame: shutter must be >= 0 and finite");
  // The candidates: root particles born in (t - max lifetime, t], parents dying in
  // (t - the children's max lifetime, t].
  std::vector<Track> tracks;
  for (std::size_t e = 0; e < options_.emitters.size(); ++e) {
    const ParticleEmitter& em = options_.emitters[e];
    const std::size_t root = em.parent >= 0 ? static_cast<std::size_t>(em.parent) : e;
    const ParticleEmitter& r = options_.emitters[root];
    const double window = MaxLifetime(e) + (em.parent >= 0 ? MaxLifetime(root) : 0.0);
    const std::uint64_t count = Count(root);
    std::uint64_t lo = 0, hi = count;
    if (r.burst == 0) {
      const double first = std::floor((t - window - r.start) * r.rate) - 1.0;
      const double last = std::floor((t - r.start) * r.rate) + 1.0;
      lo = first <= 0.0 ? 0 : static_cast<std::uint64_t>(std::min(first, static_cast<double>(count)));
      hi = last <= 0.0 ? 0 : static_cast<std::uint64_t>(std::min(last, static_cast<double>(count)));
    } else if (t < r.start || t >= r.start + window) {
      hi = 0;
    }
    for (std::uint64_t k = lo; k < hi; ++k) tracks.push_back({static_cast<std::uint32_t>(e), k});
  }
  // Fixed chunks of tracks, each filled by one task: the result's order is the tracks' order
  // whatever the scheduling.
  constexpr std::size_t kChunk = 256;
  const std::size_t chunks = (tracks.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<Particle>> results(chunks);
  std::vector<std::uint64_t> stepCounts(chunks, 0);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t chunk) {
    std::uint64_t& steps = stepCounts[chunk];
    std::vector<ParticleBirth> births;
    for (std::size_t i = chunk * kChunk; i < std::min(tracks.size(), (chunk + 1) * kChunk); ++i) {
      const Track& tr = tracks[i];
      const ParticleEmitter& em = options_.emitters[tr.emitter];
      births.clear();
      std::uint64_t firstIndex = tr.index;
      if (em.parent < 0) {
        births.push_back(RootBirth(tr.emitter, tr.index));
      } else {
        const ParticleBirth pb = RootBirth(static_cast<std::size_t>(em.parent), tr.index);
        const double death = pb.time + pb.lifetime;
        if (!(t >= death)) continue;
        const ParticleState ds = Integrate(pb, death, death, nullptr, steps);
        firstIndex = tr.index * static_cast<std::uint64_t>(em.burst);
        for (int c = 0; c < em.burst; ++c) births.push_back(ChildBirth(tr.emitter, firstIndex + c, ds, death));
      }
      for (std::size_t c = 0; c < births.size(); ++c) {
        const ParticleBirth& b = births[c];
        if (!(t >= b.time && t < b.time + b.lifetime)) continue;
        Particle p;
        p.emitter = tr.emitter;
        p.index = firstIndex + c;
        p.age = t - b.time;
        p.lifetime = b.lifetime;
        p.state = Integrate(b, t, shutter > 0.0 ? t - shutter : t, shutter > 0.0 ? &p.streak : nullptr, steps);
        results[chunk].push_back(std::move(p));
      }
    }
  });
  ParticleFrame frame;
  frame.time = t;
  std::size_t total = 0;
  for (const auto& r : results) total += r.size();
  frame.particles.reserve(total);
  for (std::size_t c = 0; c < chunks; ++c) {
    frame.steps += stepCounts[c];
    for (Particle& p : results[c]) frame.particles.push_back(std::move(p));
  }
  return frame;
}

ParticleState BallisticState(const ParticleState& start, const ParticleForces& forces, double t) {
  if (forces.drag == 0.0) {
    return {start.position + t * start.velocity + (0.5 * t * t) * forces.gravity, start.velocity + t * forces.gravity};
  }
  const double k = forces.drag;
  const Vec3 vInf = forces.wind + forces.gravity / k;
  const double decay = std::exp(-k * t);
  const double gone = -std::expm1(-k * t) / k;  // (1 - e^(-k t)) / k without cancellation
  return {start.position + t * vInf + gone * (start.velocity - vInf), vInf + decay * (start.velocity - vInf)};
}

}  // namespace gestalt
