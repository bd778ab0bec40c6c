// Draco: lossless and quantized round trips (the position error against its bound), normals,
// bad input, and the draco_encoder / draco_decoder programs reading our files and we theirs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/primitives.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using testing::Ball;

float F(double v) { return static_cast<float>(v); }

// For each vertex of `read`, the vertex of `original` nearest to it (Draco reorders vertices).
std::vector<std::uint32_t> MatchVertices(const Mesh& original, const Mesh& read) {
  std::vector<std::uint32_t> match(read.positions.size());
  for (std::size_t i = 0; i < read.positions.size(); ++i) {
    double best = INFINITY;
    for (std::uint32_t j = 0; j < original.positions.size(); ++j) {
      const double d = (original.positions[j] - read.positions[i]).squaredNorm();
      if (d < best) best = d, match[i] = j;
    }
  }
  return match;
}

// Each triangle rotated to start at its smallest index (orientation kept), sorted.
std::vector<Triangle> Canonical(std::vector<Triangle> ts) {
  for (Triangle& t : ts) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  std::sort(ts.begin(), ts.end());
  return ts;
}

// The triangles of `read`, mapped to the vertices of `original`, are those of `original`;
// returns the match.
std::vector<std::uint32_t> ExpectSameTriangles(const Mesh& original, const Mesh& read) {
  EXPECT_EQ(read.VertexCount(), original.VertexCount());
  const std::vector<std::uint32_t> match = MatchVertices(original, read);
  std::vector<Triangle> mapped;
  for (const Triangle& t : read.triangles) mapped.push_back({match[t[0]], match[t[1]], match[t[2]]});
  EXPECT_EQ(Canonical(mapped), Canonical(original.triangles));
  return match;
}

// As ExpectSameTriangles, and every position is the float32 rounding of its original.
void ExpectFloat32Exact(const Mesh& original, const Mesh& read) {
  const std::vector<std::uint32_t> match = ExpectSameTriangles(original, read);
  for (std::size_t i = 0; i < read.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) ASSERT_EQ(read.positions[i][c], F(original.positions[match[i]][c])) << i;
  }
}

Mesh RoundTrip(const Mesh& m, int positionBits, std::string* bytes = nullptr) {
  MeshWriteOptions o;
  o.dracoPositionBits = positionBits;
  const std::string file = WriteMeshToMemory(m, MeshFormat::kDraco, o);
  if (bytes != nullptr) *bytes = file;
  return ReadMeshFromMemory(file, MeshFormat::kDraco, "t.drc");
}

TEST(Draco, WithoutQuantizationPositionsAreFloat32Exact) {
  const Mesh m = Ball();
  const Mesh r = RoundTrip(m, 0);
  ExpectFloat32Exact(m, r);
  EXPECT_TRUE(r.faceIds.empty());
}

// Draco quantizes every axis over the largest side of the bounding box of the float32
// positions: step = side / (2^bits - 1), and each coordinate lands within half a step.
TEST(Draco, QuantizationErrorWithinHalfAStep) {
  const Mesh m = Ball();
  double side = 0;
  for (int c = 0; c < 3; ++c) {
    float lo = INFINITY, hi = -INFINITY;
    for (const Vec3& p : m.positions) lo = std::min(lo, F(p[c])), hi = std::max(hi, F(p[c]));
    side = std::max(side, static_cast<double>(hi) - lo);
  }
  for (int bits : {8, 11, 14, 20}) {
    std::string bytes;
    const Mesh r = RoundTrip(m, bits, &bytes);
    const std::vector<std::uint32_t> match = ExpectSameTriangles(m, r);
    const double halfStep = side / ((1 << bits) - 1) / 2;
    double worst = 0;
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(r.positions[i][c] - F(m.positions[match[i]][c])));
    }
    // Dequantization runs in float32: allow its rounding at these magnitudes (|x| < 5).
    EXPECT_LE(worst, halfStep + 4 * 0x1p-23 * 5) << bits << " bits";
    EXPECT_GT(worst, halfStep / 4) << bits << " bits: the bound is not tight, is it the right one?";
    std::printf("[ draco ] %2d bits: %zu bytes, max position error %.3g, bound (half step) %.3g\n", bits, bytes.size(),
                worst, halfStep);
  }
}

TEST(Draco, NormalsSurviveQuantized) {
  const Mesh m = Ball();
  const Mesh r = RoundTrip(m, 14);
  ASSERT_EQ(r.normals.size(), r.positions.size());
  const std::vector<std::uint32_t> match = MatchVertices(m, r);
  double worst = 0;
  for (std::size_t i = 0; i < r.normals.size(); ++i) {
    worst = std::max(worst, std::acos(std::min(1.0, r.normals[i].normalized().dot(m.normals[match[i]]))));
  }
  // 10 bits per octahedral coordinate, a grid step of 2 / 1022 ~ 2e-3 there; measured 3.6e-3 rad.
  EXPECT_LT(worst, 5e-3);
  Mesh bare = m;
  bare.normals.clear();
  EXPECT_TRUE(RoundTrip(bare, 14).normals.empty());
}

TEST(Draco, BadInputIsAParseError) {
  const std::string name = "t.drc";
  std::string good;
  RoundTrip(Ball(), 11, &good);
  auto expectError = [&](const std::string& bytes, const std::string& text) {
    const ParseError e = testing::ReadError(bytes, MeshFormat::kDraco, name);
    EXPECT_EQ(e.where().file, name);
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  };
  testing::ExpectErrorAtByte("", MeshFormat::kDraco, name, 0, "empty file");
  expectError("solid this is an STL\n", "not a Draco file");
  expectError(good.substr(0, 4), "not a Draco file");
  for (std::size_t cut : {good.size() / 2, good.size() - 1, std::size_t{12}}) {
    // Draco checks only some of what it reads: a cut file either fails or reads as a mesh.
    try {
      ReadMeshFromMemory(good.substr(0, cut), MeshFormat::kDraco, name).CheckIndices("test");
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, name);
    }
  }
  // Garbage after a valid header; random flips in the body: an error or a valid mesh, no crash.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::string bad = good;
    for (int k = 0; k < 4; ++k) bad[11 + rng() % (bad.size() - 11)] = static_cast<char>(rng());
    try {
      ReadMeshFromMemory(bad, MeshFormat::kDraco, name).CheckIndices("test");
    } catch (const ParseError& e) {
      EXPECT_EQ(e.where().file, name);
    }
  }
}

TEST(Draco, BadOptionsRefusedBeforeWriting) {
  MeshWriteOptions o;
  o.dracoPositionBits = 31;
  EXPECT_THROW(WriteMeshToMemory(Ball(), MeshFormat::kDraco, o), InvalidInput);
  o.dracoPositionBits = 11;
  o.dracoNormalBits = -1;
  EXPECT_THROW(WriteMeshToMemory(Ball(), MeshFormat::kDraco, o), InvalidInput);
  Mesh huge = Ball();
  huge.positions[0].x() = 1e300;
  EXPECT_THROW(WriteMeshToMemory(huge, MeshFormat::kDraco, {}), InvalidInput);
}

// Google's draco_decoder reads our file (to PLY, which we read back) and we read what
// draco_encoder writes from our OBJ and .glb, and draco_transcoder's Draco-compressed .glb; skipped where the `draco` package is not installed.
TEST(Draco, InteropWithDracoPrograms) {
  if (std::system("command -v draco_encoder >/dev/null && command -v draco_decoder >/dev/null") != 0) {
    GTEST_SKIP() << "draco_encoder / draco_decoder not installed (Debian package 'draco')";
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gestalt_draco_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  Mesh m = Ball();
  m.normals.clear();
  MeshWriteOptions lossless;
  lossless.dracoPositionBits = 0;
  WriteMesh(m, (dir / "ours.drc").string(), lossless);
  ASSERT_EQ(std::system(("draco_decoder -i " + (dir / "ours.drc").string() + " -o " + (dir / "theirs.ply").string() +
                         " >/dev/null").c_str()),
            0);
  ExpectFloat32Exact(m, ReadMesh((dir / "theirs.ply").string()));
  WriteMesh(m, (dir / "ours.obj").string());  // its PLY reader takes no doubles
  ASSERT_EQ(std::system(("draco_encoder -qp 14 -i " + (dir / "ours.obj").string() + " -o " +
                         (dir / "theirs.drc").string() + " >/dev/null").c_str()),
            0);
  const Mesh encoded = ReadMesh((dir / "theirs.drc").string());
  const std::vector<std::uint32_t> match = ExpectSameTriangles(m, encoded);
  for (std::size_t i = 0; i < encoded.positions.size(); ++i) {
    EXPECT_LT((encoded.positions[i] - m.positions[match[i]]).lpNorm<Eigen::Infinity>(), 2.6 / (1 << 14));
  }
  // draco_encoder also reads our .glb (lossless: -qp 0), in metres: a file written in metres
  // keeps its numbers; one in millimetres (the default) is placed by its root scale, 0.001.
  WriteMesh(m, (dir / "ours_m.glb").string(), {.unit = LengthUnit::kMetre});
  ASSERT_EQ(std::system(("draco_encoder -qp 0 -i " + (dir / "ours_m.glb").string() + " -o " +
                         (dir / "fromglb.drc").string() + " >/dev/null").c_str()),
            0);
  ExpectFloat32Exact(m, ReadMesh((dir / "fromglb.drc").string()));
  WriteMesh(m, (dir / "ours.glb").string());
  ASSERT_EQ(std::system(("draco_encoder -qp 0 -i " + (dir / "ours.glb").string() + " -o " +
                         (dir / "fromglb_mm.drc").string() + " >/dev/null").c_str()),
            0);
  const Mesh metres = ReadMesh((dir / "fromglb_mm.drc").string());
  const std::vector<std::uint32_t> byScale = MatchVertices(m, metres.Transformed(Transform::Scale(1000.0)));
  for (std::size_t i = 0; i < metres.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(metres.positions[i][c], 0.001 * F(m.positions[byScale[i]][c]), 1e-9) << i;
  }
  // draco_transcoder writes a Draco-compressed .glb (KHR_draco_mesh_compression), which we
  // decode; it keeps our root scale, so the millimetres come back exactly.
  ASSERT_EQ(std::system(("draco_transcoder -qp 0 -i " + (dir / "ours.glb").string() + " -o " +
                         (dir / "draco.glb").string() + " >/dev/null").c_str()),
            0);
  ExpectFloat32Exact(m, ReadMesh((dir / "draco.glb").string()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gestalt
