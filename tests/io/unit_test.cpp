// Length units through files (io/unit.h): 3MF records the unit, glTF (metres) a root scale;
// within one unit every round trip is exact, across units the numbers scale by the true ratio.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <vector>
#include <string>

#include "io/internal/glb.h"
#include "io/mesh_io.h"
#include "io/unit.h"
#include "kernel/core/error.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

constexpr LengthUnit kAll[] = {LengthUnit::kMicron, LengthUnit::kMillimetre, LengthUnit::kCentimetre,
                               LengthUnit::kMetre,  LengthUnit::kInch,       LengthUnit::kFoot};

// The JSON chunk of a .glb (the 12-byte header, then the chunk's length and type).
nlohmann::json GlbJson(const std::string& glb) {
  std::uint32_t length = 0;
  std::memcpy(&length, glb.data() + internal::kGlbHeaderBytes, 4);
  return nlohmann::json::parse(glb.substr(internal::kGlbHeaderBytes + internal::kGlbChunkHeaderBytes, length));
}

TEST(LengthUnit, NamesAndExactRatios) {
  EXPECT_EQ(LengthUnitFromName("mm"), LengthUnit::kMillimetre);
  EXPECT_EQ(LengthUnitFromName("millimetre"), LengthUnit::kMillimetre);
  EXPECT_EQ(LengthUnitFromName("inch"), LengthUnit::kInch);
  EXPECT_EQ(LengthUnitFromName("ft"), LengthUnit::kFoot);
  for (LengthUnit u : kAll) {
    EXPECT_EQ(LengthUnitFromName(LengthUnitName(u)), u);
    EXPECT_EQ(LengthUnitFromName(ThreeMfUnitName(u)), u);
    EXPECT_EQ(UnitRatio(u, u), 1.0);
  }
  EXPECT_EQ(UnitRatio(LengthUnit::kInch, LengthUnit::kMillimetre), 25.4);  // 25.4 mm per inch, by definition
  EXPECT_EQ(UnitRatio(LengthUnit::kFoot, LengthUnit::kInch), 12.0);
  EXPECT_EQ(UnitRatio(LengthUnit::kMillimetre, LengthUnit::kMetre), 0.001);
  EXPECT_EQ(MetresPerUnit(LengthUnit::kMillimetre), 0.001);
  EXPECT_EQ(MetresPerUnit(LengthUnit::kInch), 0.0254);
  try {
    LengthUnitFromName("parsec");
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'parsec' (expected um, mm, cm, m, in or ft)"), std::string::npos) << e.what();
  }
}

// Given a ball with coordinates that are not float-representable, when it is written to glTF in
// millimetres, then the root node scales to metres by 0.001, positions are the model's numbers
// (the same bytes as a file written in metres), it reads back in millimetres exactly as the
// metre file reads in metres, and a metre reader sees 0.001 of each number.
TEST(LengthUnit, GltfIsMetresWithTheModelsNumbersUnderARootScale) {
  const Mesh ball = testing::Ball();
  const std::string mm = WriteMeshToMemory(ball, MeshFormat::kGlb, {.unit = LengthUnit::kMillimetre});
  const std::string m = WriteMeshToMemory(ball, MeshFormat::kGlb, {.unit = LengthUnit::kMetre});
  const nlohmann::json doc = GlbJson(mm);
  EXPECT_EQ(doc["nodes"][0]["scale"], nlohmann::json({0.001, 0.001, 0.001}));
  EXPECT_FALSE(GlbJson(m)["nodes"][0].contains("scale"));
  const Mesh inMetres = ReadMeshFromMemory(m, MeshFormat::kGlb, "m.glb", {.unit = LengthUnit::kMetre});
  const Mesh back = ReadMeshFromMemory(mm, MeshFormat::kGlb, "mm.glb", {.unit = LengthUnit::kMillimetre});
  EXPECT_TRUE(testing::SameMesh(back, inMetres));
  const Mesh seenInMetres = ReadMeshFromMemory(mm, MeshFormat::kGlb, "mm.glb", {.unit = LengthUnit::kMetre});
  ASSERT_EQ(seenInMetres.VertexCount(), back.VertexCount());
  for (std::size_t i = 0; i < back.VertexCount(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(seenInMetres.positions[i][c], back.positions[i][c] * 0.001);
  }
  // A file from elsewhere, in metres without a root scale, reads in millimetres as 1000 times its numbers.
  const Mesh foreign = ReadMeshFromMemory(m, MeshFormat::kGlb, "m.glb");
  for (std::size_t i = 0; i < back.VertexCount(); ++i) EXPECT_EQ(foreign.positions[i], inMetres.positions[i] * 1000.0);
}

// Given a mesh in each unit, when it is written and read in that unit, then 3MF gives the
// doubles back bit for bit and glTF their float32 values (as a metre file does), whatever the unit.
TEST(LengthUnit, RoundTripsInEachUnitAreExact) {
  const Mesh ball = testing::Ball();
  const Mesh metres = ReadMeshFromMemory(WriteMeshToMemory(ball, MeshFormat::kGltf, {.unit = LengthUnit::kMetre}),
                                         MeshFormat::kGltf, "m.gltf", {.unit = LengthUnit::kMetre});
  for (LengthUnit u : kAll) {
    const std::string name(LengthUnitName(u));
    const std::string threeMf = WriteMeshToMemory(ball, MeshFormat::k3mf, {.unit = u});
    EXPECT_TRUE(testing::SameMesh(ReadMeshFromMemory(threeMf, MeshFormat::k3mf, "t.3mf", {.unit = u}), ball)) << name;
    const std::string gltf = WriteMeshToMemory(ball, MeshFormat::kGltf, {.unit = u});
    EXPECT_TRUE(testing::SameMesh(ReadMeshFromMemory(gltf, MeshFormat::kGltf, "t.gltf", {.unit = u}), metres)) << name;
  }
}

// Given a unit cube written in inches, when 3MF is read in millimetres, then every number is 25.4
// times the written one; STL records no unit, so its numbers come back as written.
TEST(LengthUnit, AcrossUnits3mfConvertsAndStlKeepsNumbers) {
  const Mesh cube = testing::UnitCube();
  const std::string threeMf = WriteMeshToMemory(cube, MeshFormat::k3mf, {.unit = LengthUnit::kInch});
  const Mesh mm = ReadMeshFromMemory(threeMf, MeshFormat::k3mf, "in.3mf");
  ASSERT_EQ(mm.VertexCount(), cube.VertexCount());
  for (std::size_t i = 0; i < cube.VertexCount(); ++i) EXPECT_EQ(mm.positions[i], cube.positions[i] * 25.4);
  const std::string stl = WriteMeshToMemory(cube, MeshFormat::kStl, {.unit = LengthUnit::kInch});
  EXPECT_EQ(stl, WriteMeshToMemory(cube, MeshFormat::kStl));
  const Mesh read = ReadMeshFromMemory(stl, MeshFormat::kStl, "in.stl");  // welded: its own vertex order
  std::vector<std::array<double, 3>> got, want;
  for (const Vec3& p : read.positions) got.push_back({p.x(), p.y(), p.z()});
  for (const Vec3& p : cube.positions) want.push_back({p.x(), p.y(), p.z()});
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace gestalt
