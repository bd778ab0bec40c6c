// Helpers for the mesh I/O tests: small meshes, exact comparison, error expectations.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/mesh.h"
#include "kernel/mesh/primitives.h"

namespace gestalt::testing {

// The unit cube as 8 vertices and 12 outward triangles.
inline Mesh UnitCube() {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

// A UV sphere off the origin with unit normals; coordinates are not float-representable.
inline Mesh Ball() {
  const Vec3 centre(0.1, 2.0, -3.0);
  Mesh m = UvSphere(1.3, 48, 24).Transformed(Transform::Translate(centre));
  for (const Vec3& p : m.positions) m.normals.push_back((p - centre).normalized());
  return m;
}

// A random mesh: `nv` positions with mixed magnitudes (all distinct), `nf` random triangles.
inline Mesh RandomMesh(std::uint32_t seed, std::size_t nv, std::size_t nf) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  Mesh m;
  for (std::size_t i = 0; i < nv; ++i) {
    Vec3 p;
    for (int c = 0; c < 3; ++c) {
      const int kind = static_cast<int>(rng() % 4);
      p[c] = kind == 0 ? unit(rng) : kind == 1 ? std::ldexp(unit(rng), exponent(rng)) : kind == 2 ? std::round(unit(rng) * 1e6) : unit(rng) * 1e9;
    }
    p.x() += static_cast<double>(i);  // distinct positions
    m.positions.push_back(p);
  }
  std::uniform_int_distribution<std::uint32_t> index(0, static_cast<std::uint32_t>(nv - 1));
  for (std::size_t f = 0; f < nf; ++f) m.triangles.push_back({index(rng), index(rng), index(rng)});
  return m;
}

// Bit-for-bit equality of two doubles (so -0.0 differs from 0.0).
inline bool SameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Positions (bit for bit) and triangles equal.
inline ::testing::AssertionResult SameMesh(const Mesh& a, const Mesh& b) {
  if (a.positions.size() != b.positions.size() || a.triangles.size() != b.triangles.size()) {
    return ::testing::AssertionFailure() << "sizes differ: " << a.positions.size() << "/" << a.triangles.size() << " vs "
                                         << b.positions.size() << "/" << b.triangles.size();
  }
  for (std::size_t i = 0; i < a.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (!SameBits(a.positions[i][c], b.positions[i][c])) {
        return ::testing::AssertionFailure() << "vertex " << i << "[" << c << "]: " << a.positions[i][c] << " vs " << b.positions[i][c];
      }
    }
  }
  for (std::size_t f = 0; f < a.triangles.size(); ++f) {
    if (a.triangles[f] != b.triangles[f]) return ::testing::AssertionFailure() << "triangle " << f << " differs";
  }
  return ::testing::AssertionSuccess();
}

// Each corner of each triangle at the same position (after `round` of the original; compared
// with ==, because welding merges +0.0 and -0.0): how an STL read-back compares.
template <typename Round>
::testing::AssertionResult SameSoup(const Mesh& original, const Mesh& read, Round round) {
  if (original.triangles.size() != read.triangles.size()) {
    return ::testing::AssertionFailure() << original.triangles.size() << " vs " << read.triangles.size() << " triangles";
  }
  for (std::size_t f = 0; f < original.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = original.positions[original.triangles[f][k]];
      const Vec3& q = read.positions[read.triangles[f][k]];
      for (int c = 0; c < 3; ++c) {
        if (!(round(p[c]) == q[c])) {
          return ::testing::AssertionFailure() << "triangle " << f << " corner " << k << ": " << p[c] << " vs " << q[c];
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// The ParseError that reading `bytes` gives (a test failure when it reads fine).
inline ParseError ReadError(std::string_view bytes, MeshFormat format, const std::string& name,
                            const MeshReadOptions& options = {}) {
  try {
    ReadMeshFromMemory(bytes, format, name, options);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << name << ": read without error";
  return ParseError(FileLocation{}, "(no error)");
}

// Reading gives a ParseError at `line` (and `column` if not 0) whose message contains `text`.
inline void ExpectErrorAtLine(std::string_view bytes, MeshFormat format, const std::string& name, std::uint64_t line,
                              const std::string& text, std::uint64_t column = 0) {
  const ParseError e = ReadError(bytes, format, name);
  const std::string what = e.what();
  EXPECT_EQ(e.where().file, name) << what;
  EXPECT_EQ(e.where().line, line) << what;
  if (column != 0) {
    EXPECT_EQ(e.where().column, column) << what;
  }
  EXPECT_NE(what.find(name + ":" + std::to_string(line) + ":"), std::string::npos) << what;
  EXPECT_NE(what.find(text), std::string::npos) << "expected '" << text << "' in: " << what;
}

// Reading gives a ParseError at byte `offset` whose message contains `text`.
inline void ExpectErrorAtByte(std::string_view bytes, MeshFormat format, const std::string& name, std::uint64_t offset,
                              const std::string& text) {
  const ParseError e = ReadError(bytes, format, name);
  const std::string what = e.what();
  EXPECT_EQ(e.where().file, name) << what;
  EXPECT_TRUE(e.where().hasByteOffset) << what;
  EXPECT_EQ(e.where().byteOffset, offset) << what;
  EXPECT_NE(what.find(name + ": byte " + std::to_string(offset) + ":"), std::string::npos) << what;
  EXPECT_NE(what.find(text), std::string::npos) << "expected '" << text << "' in: " << what;
}

}  // namespace gestalt::testing
