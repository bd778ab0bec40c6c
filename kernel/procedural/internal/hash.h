// Reproducible randomness for procedural models (DESIGN.md, "Numbers"): a value is a hash of
// (seed, position or path), never drawn from a global generator, so a region or a branch
// regenerated on demand is bitwise the same as before, in any order and on any thread.
#pragma once

#include <cstdint>

namespace gestalt::internal {

// SplitMix64's finalizer (Steele, Lea, Flood 2014): a bijection of 64-bit words whose output
// bits each depend on every input bit.
inline std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The hash of a word sequence: each word folded into the running hash through Mix64.
inline std::uint64_t HashCombine(std::uint64_t h, std::uint64_t word) { return Mix64(h ^ Mix64(word)); }

// The top 53 bits of h as a double in [0, 1) (a multiple of 2^-53, exact).
inline double UnitInterval(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

// The top 53 bits of h as a double in [-1, 1) (a multiple of 2^-52, exact).
inline double SignedUnit(std::uint64_t h) { return 2.0 * UnitInterval(h) - 1.0; }

}  // namespace gestalt::internal
