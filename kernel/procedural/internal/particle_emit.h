// Start values of particles from their hash (kernel/procedural/particles.h): places on an
// emitter's shape and directions on a spherical cap, each a pure function of the hash words.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/procedural/particles.h"

namespace gestalt::internal {

// The hash of particle k of emitter e under `seed`; attribute i of it is Attribute(h, i).
std::uint64_t ParticleHash(std::uint64_t seed, std::size_t e, std::uint64_t k);
std::uint64_t Attribute(std::uint64_t particleHash, std::uint64_t i);

// A place on the emitter's shape (uniform by length, area or volume) and the axis of its
// direction cone there (the emitter's direction, or the face normal of a surface emitter).
// `prefixAreas` are the running sums of the surface's triangle areas (kSurface only).
struct EmitPlace {
  Vec3 position;
  Vec3 axis;
};
EmitPlace EmitterPlace(const ParticleEmitter& emitter, const std::vector<double>& prefixAreas, std::uint64_t h);

// A unit direction uniform on the cap of half-angle `spread` about unit `axis` (spread >= pi:
// the whole sphere), from two uniform numbers in [0, 1).
Vec3 ConeDirection(const Vec3& axis, double spread, double u, double v);

// Running sums of the triangle areas of `surface`.
std::vector<double> PrefixAreas(const Mesh& surface);

// Throws InvalidInput naming emitter `e` and the field for a bad emitter of `emitters`.
void CheckEmitter(const std::vector<ParticleEmitter>& emitters, std::size_t e);

}  // namespace gestalt::internal
