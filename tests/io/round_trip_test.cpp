// Round trips through every format, binary and ASCII, and the file-level API.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "io/mesh_io.h"
#include "kernel/mesh/measures.h"
#include "kernel/core/error.h"
#include "kernel/mesh/weld.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using testing::RandomMesh;
using testing::SameMesh;
using testing::SameSoup;
using testing::UnitCube;

struct Case {
  MeshFormat format;
  bool binary;
  const char* name;
};
constexpr Case kIndexedCases[] = {{MeshFormat::kObj, false, "obj"},
                                  {MeshFormat::kOff, false, "off"},
                                  {MeshFormat::kPly, true, "binary ply"},
                                  {MeshFormat::kPly, false, "ascii ply"}};

Mesh RoundTrip(const Mesh& m, MeshFormat format, bool binary) {
  const std::string bytes = WriteMeshToMemory(m, format, {.binary = binary});
  return ReadMeshFromMemory(bytes, format, "round-trip");
}

// Values that stress shortest round-trip formatting and parsing.
Mesh AwkwardValues() {
  const double v[] = {0.1, 1e-300, -0.0, 1.0 / 3.0, 1e300, -123456789.123456789, 5e-324, 2.2250738585072014e-308,
                      std::numeric_limits<double>::max(), -std::numeric_limits<double>::lowest() / 3, 0.0, 1.0,
                      std::nextafter(1.0, 2.0), 9007199254740993.0, 4.35, 0.3};
  Mesh m;
  const std::size_t n = sizeof v / sizeof v[0];
  for (std::size_t i = 0; i < n; ++i) m.positions.emplace_back(v[i], v[(i + 5) % n], v[(i + 11) % n]);
  for (std::uint32_t i = 0; i + 2 < n; ++i) m.triangles.push_back({i, i + 1, i + 2});
  return m;
}

TEST(MeshIoRoundTrip, IndexedFormatsAreExactForAwkwardValues) {
  // Given values such as 0.1, 1e-300, -0.0, 1/3, subnormals and huge coordinates,
  // when written and read back, then every bit of every coordinate survives.
  const Mesh m = AwkwardValues();
  for (const Case& c : kIndexedCases) {
    EXPECT_TRUE(SameMesh(m, RoundTrip(m, c.format, c.binary))) << c.name;
  }
}

TEST(MeshIoRoundTrip, AsciiStlIsExactPerCorner) {
  const Mesh m = AwkwardValues();
  const Mesh r = RoundTrip(m, MeshFormat::kStl, false);
  EXPECT_TRUE(SameSoup(m, r, [](double d) { return d; }));
  EXPECT_TRUE(SameMesh(m, r));  // distinct positions, referenced in order: same indexing too
}

TEST(MeshIoRoundTrip, BinaryStlRoundsToFloat) {
  // Given coordinates within float range, when written as binary STL, then each reads back as
  // the nearest float (exact when the value is float-representable).
  Mesh m = RandomMesh(7, 200, 300);
  for (Vec3& p : m.positions) p = p.cwiseMin(1e30).cwiseMax(-1e30);  // keep inside float range
  const Mesh r = RoundTrip(m, MeshFormat::kStl, true);
  EXPECT_TRUE(SameSoup(m, r, [](double d) { return static_cast<double>(static_cast<float>(d)); }));
  Mesh floats = UnitCube();
  for (Vec3& p : floats.positions) p = p * 0.25 - Vec3(0.5, -1.75, 1024.0);
  const Mesh r2 = RoundTrip(floats, MeshFormat::kStl, true);
  EXPECT_EQ(r2.VertexCount(), 8u);
  EXPECT_TRUE(SameSoup(floats, r2, [](double d) { return d; }));  // float values: exact
}

TEST(MeshIoRoundTrip, RandomMeshesInEveryFormat) {
  // Property test, fixed seeds: random positions of mixed magnitudes and random triangles
  // (degenerate ones included) survive every indexed format exactly.
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const Mesh m = RandomMesh(seed, 1 + seed * 7, seed * 13);
    for (const Case& c : kIndexedCases) {
      EXPECT_TRUE(SameMesh(m, RoundTrip(m, c.format, c.binary))) << c.name << " seed " << seed;
    }
    EXPECT_TRUE(SameSoup(m, RoundTrip(m, MeshFormat::kStl, false), [](double d) { return d; })) << seed;
  }
}

TEST(MeshIoRoundTrip, EmptyMeshes) {
  const Mesh empty;
  for (const Case& c : kIndexedCases) EXPECT_TRUE(SameMesh(empty, RoundTrip(empty, c.format, c.binary))) << c.name;
  EXPECT_TRUE(SameMesh(empty, RoundTrip(empty, MeshFormat::kStl, true)));
  EXPECT_TRUE(SameMesh(empty, RoundTrip(empty, MeshFormat::kStl, false)));
  Mesh points;  // vertices without faces
  points.positions = {Vec3(1, 2, 3), Vec3(-4, 5, 6)};
  for (const Case& c : kIndexedCases) EXPECT_TRUE(SameMesh(points, RoundTrip(points, c.format, c.binary))) << c.name;
}

TEST(MeshIoRoundTrip, StlWeldsAClosedCubeToEightVertices) {
  // Given a closed cube written as a soup of 36 corners, when read, then the corners weld
  // back into 8 vertices and 12 triangles.
  const Mesh cube = UnitCube();
  for (bool binary : {true, false}) {
    const Mesh r = RoundTrip(cube, MeshFormat::kStl, binary);
    EXPECT_EQ(r.VertexCount(), 8u);
    EXPECT_EQ(r.TriangleCount(), 12u);
    EXPECT_TRUE(SameSoup(cube, r, [](double d) { return d; }));
  }
}

TEST(MeshIoRoundTrip, StlKeepsDegenerateTrianglesAndWeldsSignedZeros) {
  // Given a triangle whose corners are equal and a corner at -0.0 next to one at +0.0,
  // when read back from STL, then the triangle is kept with repeated indices and the zeros weld.
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-0.0, 0, 0)};
  m.triangles = {{0, 1, 2}, {3, 1, 2}, {1, 1, 1}};
  const Mesh r = RoundTrip(m, MeshFormat::kStl, false);
  ASSERT_EQ(r.TriangleCount(), 3u);
  EXPECT_EQ(r.VertexCount(), 3u);
  EXPECT_EQ(r.triangles[1], (Triangle{0, 1, 2}));
  EXPECT_EQ(r.triangles[2], (Triangle{1, 1, 1}));
}

TEST(MeshIoRoundTrip, BinaryStlRefusesCoordinatesBeyondFloat) {
  Mesh m = UnitCube();
  m.positions[3].y() = 1e39;
  EXPECT_THROW(WriteMeshToMemory(m, MeshFormat::kStl), InvalidInput);
  EXPECT_NO_THROW(WriteMeshToMemory(m, MeshFormat::kStl, {.binary = false}));
}

TEST(MeshIoRoundTrip, WritersValidateIndicesFirst) {
  Mesh m = UnitCube();
  m.triangles[4][1] = 8;
  for (MeshFormat f : {MeshFormat::kStl, MeshFormat::kObj, MeshFormat::kPly, MeshFormat::kOff}) {
    EXPECT_THROW(WriteMeshToMemory(m, f), InvalidInput);
  }
}

class MeshIoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("gestalt_io_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(MeshIoFiles, EveryExtensionRoundTripsThroughAFile) {
  const Mesh m = AwkwardValues();
  for (const char* name : {"a.obj", "b.OFF", "c.ply", "d.Ply"}) {
    WriteMesh(m, Path(name));
    EXPECT_TRUE(SameMesh(m, ReadMesh(Path(name)))) << name;
  }
  WriteMesh(m, Path("e.ply"), {.binary = false});
  EXPECT_TRUE(SameMesh(m, ReadMesh(Path("e.ply"))));
  WriteMesh(m, Path("f.stl"), {.binary = false});
  EXPECT_TRUE(SameMesh(m, ReadMesh(Path("f.stl"))));
  const Mesh cube = UnitCube();
  WriteMesh(cube, Path("g.stl"));
  EXPECT_EQ(std::filesystem::file_size(Path("g.stl")), 84u + 50u * 12u);
  const Mesh r = ReadMesh(Path("g.stl"));
  EXPECT_EQ(r.VertexCount(), 8u);
  EXPECT_TRUE(SameSoup(cube, r, [](double d) { return d; }));
}

TEST_F(MeshIoFiles, LargeBinaryFilesStreamInChunks) {
  // Files larger than the 1 MiB read window: records straddle chunk boundaries.
  const Mesh m = RandomMesh(3, 60000, 90000);
  WriteMesh(m, Path("big.ply"));
  EXPECT_TRUE(SameMesh(m, ReadMesh(Path("big.ply"))));
  Mesh small = m;
  for (Vec3& p : small.positions) p = p.cwiseMin(1e30).cwiseMax(-1e30);
  WriteMesh(small, Path("big.stl"));
  EXPECT_TRUE(SameSoup(small, ReadMesh(Path("big.stl")), [](double d) { return static_cast<double>(static_cast<float>(d)); }));
}

TEST_F(MeshIoFiles, PlyHeadersAndRecordsLargerThanALookAhead) {
  // A header of about 800 kB of comments, read from a file.
  const Mesh m = RandomMesh(5, 50, 80);
  std::string bytes = WriteMeshToMemory(m, MeshFormat::kPly);
  std::string comments;
  for (int i = 0; i < 15000; ++i) comments += "comment padding the header to test chunked reads " + std::to_string(i) + "\n";
  bytes.insert(bytes.find("element"), comments);
  ASSERT_GT(bytes.size(), std::size_t{512} << 10);
  std::ofstream(Path("long.ply"), std::ios::binary) << bytes;
  EXPECT_TRUE(SameMesh(m, ReadMesh(Path("long.ply"))));
  // One polygon of 400000 corners (1.6 MB of indices): a record larger than the 1 MiB window.
  constexpr std::uint32_t kCorners = 400000;
  std::string big = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(kCorners) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
                    "property list uint uint vertex_indices\nend_header\n";
  for (std::uint32_t i = 0; i < kCorners; ++i) {
    const float p[3] = {std::cos(i * 1e-5f), std::sin(i * 1e-5f), 0.0f};
    big.append(reinterpret_cast<const char*>(p), sizeof p);
  }
  big.append(reinterpret_cast<const char*>(&kCorners), 4);
  for (std::uint32_t i = 0; i < kCorners; ++i) big.append(reinterpret_cast<const char*>(&i), 4);
  std::ofstream(Path("polygon.ply"), std::ios::binary) << big;
  const Mesh polygon = ReadMesh(Path("polygon.ply"));
  ASSERT_EQ(polygon.TriangleCount(), kCorners - 2);
  // (float rounding makes some corners of the arc turn right: triangulated, not fanned) its area
  double shoelace = 0.0;
  for (std::uint32_t i = 0; i < kCorners; ++i) shoelace += polygon.positions[i].cross(polygon.positions[(i + 1) % kCorners]).z() / 2;
  EXPECT_NEAR(Area(polygon), shoelace, 1e-9 * shoelace);
  EXPECT_EQ(polygon.faceIds.back(), 0u);
}

TEST_F(MeshIoFiles, MissingFileIsAnErrorNamingThePath) {
  const std::string path = Path("missing.stl");
  try {
    ReadMesh(path);
    FAIL() << "no error";
  } catch (const ParseError&) {
    FAIL() << "a missing file is not a parse error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadMesh(dir_.string() + "/.obj"), Error);
  EXPECT_THROW(ReadMesh(Path("mesh.xyz")), InvalidInput);
}

TEST_F(MeshIoFiles, UnwritablePathIsAnErrorNamingIt) {
  const std::string path = Path("no/such/dir/out.obj");
  try {
    WriteMesh(UnitCube(), path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  if (std::filesystem::exists("/dev/full")) {  // a device that is always full: the write itself fails
    const std::string full = Path("full.obj");
    std::filesystem::create_symlink("/dev/full", full);
    try {
      WriteMesh(RandomMesh(1, 100000, 10), full);
      FAIL() << "no error writing to /dev/full";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(full), std::string::npos) << e.what();
    }
  }
}

TEST_F(MeshIoFiles, EmptyFileIsAParseError) {
  std::ofstream(Path("empty.off")).close();
  try {
    ReadMesh(Path("empty.off"));
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, Path("empty.off"));
    EXPECT_NE(std::string(e.what()).find("empty file"), std::string::npos);
  }
}

TEST(MeshIoFormat, FromPath) {
  EXPECT_EQ(MeshFormatFromPath("a/b.c/mesh.STL"), MeshFormat::kStl);
  EXPECT_EQ(MeshFormatFromPath("x.obj"), MeshFormat::kObj);
  EXPECT_EQ(MeshFormatFromPath("x.Ply"), MeshFormat::kPly);
  EXPECT_EQ(MeshFormatFromPath("x.off"), MeshFormat::kOff);
  EXPECT_THROW(MeshFormatFromPath("x.stl/readme"), InvalidInput);
  EXPECT_THROW(MeshFormatFromPath("stl"), InvalidInput);
  EXPECT_EQ(MeshFormatFromPath("x.3MF"), MeshFormat::k3mf);
  EXPECT_EQ(MeshFormatFromPath("x.gltf"), MeshFormat::kGltf);
  EXPECT_EQ(MeshFormatFromPath("x.glb"), MeshFormat::kGlb);
  EXPECT_EQ(MeshFormatFromPath("x.drc"), MeshFormat::kDraco);
  EXPECT_THROW(MeshFormatFromPath("x.step"), InvalidInput);
}

}  // namespace
}  // namespace gestalt
