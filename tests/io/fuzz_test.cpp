// Fuzz-ish robustness: thousands of random mutations (fixed seed) of valid files fed to every
// reader. Each must either read a valid mesh or throw ParseError: no crash, no other
// exception, no huge allocation, and every read is fast.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

struct Seed {
  std::string name;
  MeshFormat format;
  std::string bytes;
};

std::vector<Seed> Seeds() {
  Mesh m = testing::UnitCube();
  m.positions[5] = Vec3(0.1, -1e-300, 1.0 / 3.0);
  std::vector<Seed> seeds;
  seeds.push_back({"bin.stl", MeshFormat::kStl, WriteMeshToMemory(m, MeshFormat::kStl)});
  seeds.push_back({"ascii.stl", MeshFormat::kStl, WriteMeshToMemory(m, MeshFormat::kStl, {.binary = false})});
  seeds.push_back({"a.obj", MeshFormat::kObj, WriteMeshToMemory(m, MeshFormat::kObj)});
  seeds.push_back({"poly.obj", MeshFormat::kObj,
                   "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng q\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -4 -3 -2\n"});
  seeds.push_back({"a.off", MeshFormat::kOff, WriteMeshToMemory(m, MeshFormat::kOff)});
  seeds.push_back({"c.off", MeshFormat::kOff, "COFF\n# c\n4 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n1 1 0 0 0 1 1\n0 1 0 1 1 1 1\n4 0 1 2 3 9 9 9\n"});
  seeds.push_back({"bin.ply", MeshFormat::kPly, WriteMeshToMemory(m, MeshFormat::kPly)});
  seeds.push_back({"a.3mf", MeshFormat::k3mf, WriteMeshToMemory(m, MeshFormat::k3mf)});
  seeds.push_back({"a.gltf", MeshFormat::kGltf, WriteMeshToMemory(m, MeshFormat::kGltf)});
  seeds.push_back({"a.glb", MeshFormat::kGlb, WriteMeshToMemory(m, MeshFormat::kGlb)});
  seeds.push_back({"a.drc", MeshFormat::kDraco, WriteMeshToMemory(m, MeshFormat::kDraco)});
  seeds.push_back({"ascii.ply", MeshFormat::kPly, WriteMeshToMemory(m, MeshFormat::kPly, {.binary = false})});
  std::string be =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty short y\nproperty double z\n"
      "property list uchar uchar tag\nelement face 1\nproperty list uint ushort vertex_index\nelement extra 2\n"
      "property uchar a\nend_header\n";
  for (int v = 0; v < 3; ++v) be += std::string("\x3f\x80\x00\x00\x00\x01\x3f\xf0\x00\x00\x00\x00\x00\x00\x01\x07", 16);
  be += std::string("\x00\x00\x00\x03\x00\x00\x00\x01\x00\x02", 10) + "ab";
  seeds.push_back({"be.ply", MeshFormat::kPly, be});
  for (const Seed& s : seeds) ReadMeshFromMemory(s.bytes, s.format, s.name);  // every seed is valid
  return seeds;
}

std::string Mutate(std::string s, std::mt19937_64& rng) {
  static const std::vector<std::string> kTokens = {"-", "9", "0", " ", "\n", "/", "nan", "inf", "-1", "4294967295",
                                                   "1e999", "#", "\r", std::string(1, '\0'), "\xff", "end_header\n",
                                                   "solid", "facet", "element face 99999999\n", "OFF", "f 1 2 3"};
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 8) {
      case 0:  // flip bits of a byte
        if (at < s.size()) s[at] = static_cast<char>(s[at] ^ (1 << (rng() % 8)));
        break;
      case 1:  // random byte
        if (at < s.size()) s[at] = static_cast<char>(rng());
        break;
      case 2:  // delete a range
        s.erase(at, rng() % 16);
        break;
      case 3:  // truncate
        s.resize(at);
        break;
      case 4:  // insert a token
        s.insert(at, kTokens[rng() % kTokens.size()]);
        break;
      case 5: {  // duplicate a chunk
        const std::string chunk = s.substr(at, rng() % 64);
        s.insert(std::min(s.size(), static_cast<std::size_t>(rng() % (s.size() + 1))), chunk);
        break;
      }
      case 6:  // a random 32-bit little-endian word (hits counts and indices in binary files)
        if (at + 4 <= s.size()) {
          const std::uint32_t w = (rng() % 2) ? static_cast<std::uint32_t>(rng()) : static_cast<std::uint32_t>(rng() % 300);
          std::memcpy(s.data() + at, &w, 4);
        }
        break;
      default:  // replace a digit with another one
        if (at < s.size() && s[at] >= '0' && s[at] <= '9') s[at] = static_cast<char>('0' + rng() % 10);
        break;
    }
  }
  return s;
}

TEST(MeshIoFuzz, MutatedFilesGiveAMeshOrAParseError) {
  std::mt19937_64 rng(20240611);
  const std::vector<Seed> seeds = Seeds();
  // GESTALT_IO_FUZZ_PER_SEED=100000 runs a longer campaign (e.g. under AddressSanitizer).
  const char* env = std::getenv("GESTALT_IO_FUZZ_PER_SEED");
  const int perSeed = env != nullptr ? std::max(1, std::atoi(env)) : 700;
  int parseErrors = 0, reads = 0;
  double slowest = 0.0;
  for (const Seed& seed : seeds) {
    for (int i = 0; i < perSeed; ++i) {
      const std::string bytes = Mutate(seed.bytes, rng);
      const auto start = std::chrono::steady_clock::now();
      try {
        const Mesh m = ReadMeshFromMemory(bytes, seed.format, seed.name);
        m.CheckIndices("fuzz");  // whatever reads must be a valid mesh
        ++reads;
      } catch (const ParseError& e) {
        ++parseErrors;
        EXPECT_EQ(e.where().file, seed.name);
        // glTF's structural errors name the JSON path instead (nlohmann-json keeps no positions);
        // Draco reports none.
        const bool pathOnly = seed.format == MeshFormat::kGltf || seed.format == MeshFormat::kGlb || seed.format == MeshFormat::kDraco;
        EXPECT_TRUE(e.where().line > 0 || e.where().hasByteOffset || pathOnly) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << seed.name << " mutation " << i << ": unexpected exception " << e.what();
      }
      slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  EXPECT_LT(slowest, 0.5) << "a read took " << slowest << " s";
  EXPECT_GT(parseErrors, perSeed);  // the mutations do reach the error paths
  EXPECT_GT(reads, perSeed / 10);   // and some keep the file readable
  std::printf("%d reads, %d parse errors, slowest %.3f ms\n", reads, parseErrors, slowest * 1e3);
}

}  // namespace
}  // namespace gestalt
