// glTF 2.0 (.gltf and .glb): float32 round trips with normals, files as other programs write
// them (node transforms, several meshes, interleaved and small indices, strips, external
// buffers), and every kind of bad input as a ParseError naming the file and what was wrong.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/internal/base64.h"
#include "io/internal/byte_stream.h"
#include "io/internal/mesh_formats.h"
#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/revolve.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using Json = nlohmann::json;
using testing::Ball;

double F(double v) { return static_cast<float>(v); }

std::string Floats(std::initializer_list<float> v) {
  std::string s(4 * v.size(), '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

template <typename T>
std::string Ints(std::initializer_list<T> v) {
  std::string s(sizeof(T) * v.size(), '\0');
  std::memcpy(s.data(), std::data(v), s.size());
  return s;
}

// A one-triangle document over `bin` (positions at 0: three float VEC3s), the buffer as a data URI.
Json OneTriangle(const std::string& bin) {
  Json doc = Json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}]})");
  doc["buffers"] = {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + internal::Base64Encode(bin)}}};
  return doc;
}

const std::string kTriangleBin = Floats({0, 0, 0, 1, 0, 0, 0, 1, 0});

// Hand-written documents are in glTF's metres; read in metres, their numbers are kept.
constexpr MeshReadOptions kMetres{.unit = LengthUnit::kMetre};

Mesh ReadGltf(const Json& doc) { return ReadMeshFromMemory(doc.dump(), MeshFormat::kGltf, "t.gltf", kMetres); }

void ExpectGltfError(const Json& doc, const std::string& text, const MeshReadOptions& options = kMetres) {
  const ParseError e = testing::ReadError(doc.dump(), MeshFormat::kGltf, "t.gltf", options);
  EXPECT_EQ(e.where().file, "t.gltf");
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "expected '" << text << "' in: " << e.what();
}

// The vertices as the file holds them (before ReadMesh welds the copies), in `unit`.
Mesh FileVertices(const std::string& bytes, MeshFormat f, LengthUnit unit = LengthUnit::kMillimetre) {
  internal::ByteStream in(bytes, "t");
  return f == MeshFormat::kDraco ? internal::ReadDraco(in) : internal::ReadGltf(in, f == MeshFormat::kGlb, "", unit, Limits{});
}

TEST(Gltf, CapsOfARevolvedCylinderAreWrittenWithTheCapNormal) {
  // Given revolve(caps = true) of a cylinder, whose rim vertices carry one normal for wall and
  // cap, when written as GLB or Draco, then the file holds each rim vertex twice: every corner
  // of a cap triangle has the cap's normal (a viewer shades it flat), and the wall's rim
  // corners stay horizontal.
  const Nurbs<2> seg = Nurbs<2>::FromBSpline(BSpline<2>::Clamped(1, {Vec2(1, 0), Vec2(1, 2)}));
  const Mesh m = Revolve(seg, {.caps = true, .tolerance = Tolerance::Chordal(1e-3)}).mesh;
  for (MeshFormat f : {MeshFormat::kGlb, MeshFormat::kDraco}) {
    const Mesh r = FileVertices(WriteMeshToMemory(m, f), f);
    ASSERT_EQ(r.normals.size(), r.positions.size());
    EXPECT_GT(r.positions.size(), m.positions.size());  // the rims doubled
    const double tol = f == MeshFormat::kDraco ? 5e-3 : 1e-7;  // Draco's 10-bit normals
    int caps = 0, wallRims = 0;
    for (const Triangle& t : r.triangles) {
      const double z0 = r.positions[t[0]].z();
      const bool cap = std::abs(r.positions[t[1]].z() - z0) < 1e-6 && std::abs(r.positions[t[2]].z() - z0) < 1e-6;
      for (std::uint32_t v : t) {
        const Vec3 n = r.normals[v].normalized();
        if (cap) {
          ++caps;
          EXPECT_NEAR(std::abs(n.z()), 1.0, tol) << n.transpose();
        } else if (std::abs(r.positions[v].z()) < 1e-6 || std::abs(r.positions[v].z() - 2) < 1e-6) {
          ++wallRims;
          EXPECT_LT(std::abs(n.z()), tol) << n.transpose();
        }
      }
    }
    EXPECT_GT(caps, 0);
    EXPECT_GT(wallRims, 0);
  }
}

TEST(Gltf, SolidsWithNormalsReadBackClosed) {
  // Given solids with vertex normals (a cube whose corners carry the diagonal's direction, a
  // capped revolved cylinder), when written to .gltf, .glb and .drc files (which split the
  // vertices at creases, 24 for the cube) and read back, then the mesh read is the valid solid
  // again, with the input's number of vertices: the copies are welded.
  Mesh cube = testing::UnitCube();
  for (const Vec3& p : cube.positions) cube.normals.push_back((p - Vec3::Constant(0.5)).normalized());
  const Nurbs<2> seg = Nurbs<2>::FromBSpline(BSpline<2>::Clamped(1, {Vec2(1, 0), Vec2(1, 2)}));
  const Mesh can = Revolve(seg, {.caps = true, .tolerance = Tolerance::Chordal(1e-3)}).mesh;
  ASSERT_TRUE(Validate(can).ValidSolid());
  const std::string dir = ::testing::TempDir() + "gltf_weld_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const Mesh& cubeRef = cube;
  for (const Mesh* m : {&cubeRef, &can})
    for (const char* ext : {".gltf", ".glb", ".drc"}) {
      const std::string path = dir + "/solid" + ext;
      WriteMesh(*m, path);
      std::ifstream in(path, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const MeshFormat f = MeshFormatFromPath(path);
      if (m == &cubeRef) {
        EXPECT_EQ(FileVertices(bytes, f).positions.size(), 24u) << ext;
      }
      const Mesh r = ReadMesh(path);
      EXPECT_EQ(r.positions.size(), m->positions.size()) << ext;
      EXPECT_EQ(r.triangles.size(), m->triangles.size()) << ext;
      EXPECT_EQ(r.normals.size(), r.positions.size()) << ext;
      EXPECT_TRUE(Validate(r).ValidSolid()) << ext;
    }
  std::filesystem::remove_all(dir);
}

TEST(Gltf, RoundTripIsFloat32WithNormals) {
  const Mesh m = Ball();
  for (MeshFormat f : {MeshFormat::kGltf, MeshFormat::kGlb}) {
    const Mesh r = ReadMeshFromMemory(WriteMeshToMemory(m, f), f, "t");
    ASSERT_EQ(r.positions.size(), m.positions.size());
    EXPECT_EQ(r.triangles, m.triangles);
    ASSERT_EQ(r.normals.size(), m.normals.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(r.positions[i][c], F(m.positions[i][c]));
        ASSERT_EQ(r.normals[i][c], F(m.normals[i][c]));
      }
    }
    EXPECT_TRUE(r.faceIds.empty());
  }
  // Float-representable coordinates come back bit for bit, normals absent stay absent.
  const Mesh cube = testing::UnitCube();
  EXPECT_TRUE(testing::SameMesh(ReadMeshFromMemory(WriteMeshToMemory(cube, MeshFormat::kGlb), MeshFormat::kGlb, "c"), cube));
  EXPECT_TRUE(ReadMeshFromMemory(WriteMeshToMemory(cube, MeshFormat::kGltf), MeshFormat::kGltf, "c").normals.empty());
  EXPECT_TRUE(ReadMeshFromMemory(WriteMeshToMemory(Mesh{}, MeshFormat::kGlb), MeshFormat::kGlb, "e").Empty());
  // The POSITION accessor carries min and max (required by the specification).
  const Json doc = Json::parse(WriteMeshToMemory(cube, MeshFormat::kGltf));
  EXPECT_EQ(doc["accessors"][0]["min"], Json({0.0, 0.0, 0.0}));
  EXPECT_EQ(doc["accessors"][0]["max"], Json({1.0, 1.0, 1.0}));
  Mesh huge = cube;
  huge.positions[3].y() = 1e39;
  EXPECT_THROW(WriteMeshToMemory(huge, MeshFormat::kGltf), InvalidInput);
}

// Two nodes, one a child with TRS, one with a matrix; a second mesh with interleaved
// position/normal data, uint8 indices and two primitives (a strip and a fan).
TEST(Gltf, NodesTransformsAndSeveralMeshesAreMerged) {
  std::string bin = kTriangleBin;                                                   // 0..36: triangle
  bin += Floats({0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1});  // 36..132: 4 interleaved
  bin += Ints<std::uint8_t>({0, 1, 2, 3});                                           // 132..136: strip / fan
  Json doc = OneTriangle(bin);
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 96}, {"byteStride", 24}});
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 132}, {"byteLength", 4}});
  doc["accessors"].push_back({{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  doc["accessors"].push_back({{"bufferView", 1}, {"byteOffset", 12}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}});
  doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5121}, {"count", 4}, {"type", "SCALAR"}});
  doc["meshes"].push_back({{"primitives",
                            {{{"attributes", {{"POSITION", 1}, {"NORMAL", 2}}}, {"indices", 3}, {"mode", 5}},
                             {{"attributes", {{"POSITION", 1}, {"NORMAL", 2}}}, {"indices", 3}, {"mode", 6}}}}});
  // Node 0: translate (10, 0, 0), child 1 scaled by 2 and turned 90 degrees about z; node 2: a matrix.
  const double h = std::sqrt(0.5);
  doc["nodes"] = {{{"mesh", 0}, {"translation", {10, 0, 0}}, {"children", {1}}},
                  {{"mesh", 1}, {"scale", {2, 2, 2}}, {"rotation", {0, 0, h, h}}},
                  {{"mesh", 0}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}}};
  doc["scenes"][0]["nodes"] = {0, 2};
  // ReadMesh welds equal positions: node 0's (10, 0, 0) is shared by its triangle and node
  // 1's strip and fan, which share their four positions.
  EXPECT_EQ(ReadGltf(doc).VertexCount(), 3u + 3 + 3);
  const Mesh m = FileVertices(doc.dump(), MeshFormat::kGltf, kMetres.unit);  // the primitives as merged, before welding
  ASSERT_EQ(m.VertexCount(), 3u + 4 + 4 + 3);
  ASSERT_EQ(m.TriangleCount(), 1u + 2 + 2 + 1);
  EXPECT_EQ(m.positions[1], Vec3(11, 0, 0));                     // node 0
  EXPECT_NEAR((m.positions[3 + 1] - Vec3(10, 2, 0)).norm(), 0, 1e-15);   // node 1: (1,0,0) -> (10,2,0)
  EXPECT_NEAR((m.positions[3 + 3] - Vec3(8, 2, 0)).norm(), 0, 1e-15);    // (1,1,0) -> (8,2,0)
  EXPECT_EQ(m.positions[11 + 2], Vec3(0, 1, 5));                 // node 2
  // Strip 0 1 2 3 -> (0 1 2), (1 3 2) (section 3.7.2.1); fan 0 1 2 3 -> (1 2 0), (2 3 0); offsets 3 and 7.
  EXPECT_EQ(m.triangles[1], (Triangle{3, 4, 5}));
  EXPECT_EQ(m.triangles[2], (Triangle{4, 6, 5}));
  EXPECT_EQ(m.triangles[3], (Triangle{8, 9, 7}));
  EXPECT_EQ(m.triangles[4], (Triangle{9, 10, 7}));
  EXPECT_TRUE(m.normals.empty());  // mesh 0 has none, so the merged mesh has none
  // Without scenes every mesh is read once, untransformed; with normals everywhere they stay.
  doc.erase("scenes");
  doc["meshes"].erase(0);
  const Mesh bare = FileVertices(doc.dump(), MeshFormat::kGltf, kMetres.unit);
  EXPECT_EQ(bare.VertexCount(), 8u);
  ASSERT_EQ(bare.normals.size(), 8u);
  EXPECT_EQ(bare.normals[5], Vec3(0, 0, 1));
}

TEST(Gltf, ExternalBufferBesideTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gestalt_gltf_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "my data.bin", std::ios::binary) << kTriangleBin;
  Json doc = OneTriangle(kTriangleBin);
  doc["buffers"][0]["uri"] = "my%20data.bin";
  std::ofstream(dir / "t.gltf") << doc.dump();
  EXPECT_EQ(ReadMesh((dir / "t.gltf").string(), kMetres).positions[2], Vec3(0, 1, 0));
  ExpectGltfError(doc, "buffers[0] is the external file 'my%20data.bin', which cannot be found when reading from memory");
  doc["buffers"][0]["uri"] = "missing.bin";
  std::ofstream(dir / "t.gltf") << doc.dump();
  try {
    ReadMesh((dir / "t.gltf").string());
    ADD_FAILURE() << "read without error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("buffers[0]: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing.bin"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Gltf, BadDocumentsNameWhatIsWrong) {
  const Json good = OneTriangle(kTriangleBin);
  EXPECT_EQ(ReadGltf(good).TriangleCount(), 1u);
  testing::ExpectErrorAtLine("{\"asset\": {\n  \"version\": \"2.0\",,\n}}", MeshFormat::kGltf, "t.gltf", 2, "bad JSON", 20);
  ExpectGltfError(Json::array(), "not an object");
  ExpectGltfError(Json::object(), "the document has no 'asset'");
  auto with = [&](const Json::json_pointer& at, const Json& value) {
    Json d = good;
    d[at] = value;
    return d;
  };
  ExpectGltfError(with("/asset/version"_json_pointer, "1.0"), "asset.version is \"1.0\", only glTF 2.0");
  ExpectGltfError(with("/extensionsRequired"_json_pointer, {"KHR_mesh_quantization"}),
                  "requires the glTF extension \"KHR_mesh_quantization\"");
  ExpectGltfError(with("/meshes/0/primitives/0/mode"_json_pointer, 1), "meshes[0].primitives[0].mode is 1 (LINES); only triangles");
  ExpectGltfError(with("/meshes/0/primitives/0/mode"_json_pointer, 0), "(POINTS)");
  // A Draco-compressed primitive whose view holds no Draco data (draco_test.cpp reads real ones).
  ExpectGltfError(with("/meshes/0/primitives/0/extensions"_json_pointer,
                       {{"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}}),
                  "meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: not a Draco file");
  ExpectGltfError(with("/accessors/0/type"_json_pointer, "VEC2"),
                  "accessors[0] (meshes[0].primitives[0] POSITION) has type VEC2 of componentType 5126, expected VEC3 of FLOAT");
  ExpectGltfError(with("/accessors/0/componentType"_json_pointer, 5123), "expected VEC3 of FLOAT");
  ExpectGltfError(with("/accessors/0/componentType"_json_pointer, 7), "componentType 7, not a glTF component type");
  ExpectGltfError(with("/accessors/0/count"_json_pointer, 4), "accessors[0] (meshes[0].primitives[0] POSITION): 4 elements from byte 0 run past the 36 bytes of bufferViews[0]");
  ExpectGltfError(with("/accessors/0/count"_json_pointer, -1), "accessors[0] (meshes[0].primitives[0] POSITION).count is -1, expected a non-negative integer");
  ExpectGltfError(with("/accessors/0/sparse"_json_pointer, Json::object()), "sparse accessors are not read");
  ExpectGltfError(with("/bufferViews/0/byteLength"_json_pointer, 40), "bufferViews[0] (bytes 0 + 40) runs past the 36 bytes of buffers[0]");
  ExpectGltfError(with("/bufferViews/0/byteStride"_json_pointer, 1ull << 62), "more than glTF's 252");
  ExpectGltfError(with("/bufferViews/0/byteStride"_json_pointer, 8), "byteStride 8, less than the 12-byte elements");
  ExpectGltfError(with("/buffers/0/byteLength"_json_pointer, 48), "buffers[0] declares 48 bytes but holds 36");
  ExpectGltfError(with("/buffers/0/uri"_json_pointer, "data:application/octet-stream;base64,@@@@"), "not valid base64");
  ExpectGltfError(with("/nodes/0/mesh"_json_pointer, 3), "nodes[0].mesh is 3, out of range (the file has 1 meshes)");
  ExpectGltfError(with("/scene"_json_pointer, 2), "the document.scene is 2, out of range (the file has 1 scenes)");
  ExpectGltfError(with("/nodes/0/children"_json_pointer, {0}), "nodes[0] is reached twice");
  ExpectGltfError(with("/nodes/0/scale"_json_pointer, {1, 0, 1}), "nodes[0]: ");
  ExpectGltfError(with("/nodes/0/matrix"_json_pointer, {1, 2}), "nodes[0].matrix has 2 numbers, expected 16");
  ExpectGltfError(with("/nodes/0/matrix"_json_pointer, {1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}), "nodes[0].matrix is not affine");
  ExpectGltfError(with("/nodes/0/matrix"_json_pointer, {1e308, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1e308, 0, 0, 1}),
                  "the file's transforms place vertex 1 at a non-finite position");
  ExpectGltfError(with("/nodes/0/matrix"_json_pointer, {1e308, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}),
                  "nodes[0]'s transform overflows in the unit asked for (1000 per metre)", {});
  ExpectGltfError(Json::parse("{}"), "the document has no 'asset'");
  const std::string overflow = testing::ReadError(R"({"asset": {"version": "2.0"}, "x": 1e999})", MeshFormat::kGltf, "t.gltf").what();
  EXPECT_NE(overflow.find("t.gltf: bad JSON: "), std::string::npos) << overflow;
  ExpectGltfError(with("/buffers/0/uri"_json_pointer, "data:application/octet-stream;base64," + internal::Base64Encode(Floats({0, 0, 0, 1, 0, 0, 0, NAN, 0}))),
                  "element 2 is not finite");
  // Indices: out of range, wrong type, not a multiple of three.
  Json indexed = OneTriangle(kTriangleBin + Ints<std::uint16_t>({0, 1, 2, 0, 3}));
  indexed["buffers"][0]["byteLength"] = 46;
  indexed["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 10}});
  indexed["accessors"].push_back({{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}});
  indexed["meshes"][0]["primitives"][0]["indices"] = 1;
  EXPECT_EQ(ReadGltf(indexed).triangles[0], (Triangle{0, 1, 2}));
  indexed["accessors"][1]["count"] = 4;
  ExpectGltfError(indexed, "meshes[0].primitives[0] has 4 indices, not a multiple of 3");
  indexed["accessors"][1]["count"] = 5;
  ExpectGltfError(indexed, "meshes[0].primitives[0]: index 4 is 3, out of range (the primitive has 3 vertices)");
  indexed["accessors"][1]["count"] = 2;
  indexed["accessors"][1]["componentType"] = 5126;
  ExpectGltfError(indexed, "accessors[1] (meshes[0].primitives[0] indices) has type SCALAR of componentType 5126, expected SCALAR of UNSIGNED_BYTE");
  // A node chain deeper than the limit.
  Json deep = good;
  deep["nodes"] = Json::array();
  for (int i = 0; i < 1500; ++i) deep["nodes"].push_back({{"children", {i + 1}}});
  deep["nodes"].push_back({{"mesh", 0}});
  ExpectGltfError(deep, "1001 levels of nodes deep (limit 1,000 levels: --max-depth N");
}

TEST(Glb, TruncatedOrMalformedContainers) {
  const std::string good = WriteMeshToMemory(testing::UnitCube(), MeshFormat::kGlb);
  const auto glb = MeshFormat::kGlb;
  const std::string name = "t.glb";
  ASSERT_EQ(good.size() % 4, 0u);
  testing::ExpectErrorAtByte(good.substr(0, 7), glb, name, 7, "file ends inside the 12-byte GLB header");
  testing::ExpectErrorAtByte("glTx" + good.substr(4), glb, name, 0, "not a binary glTF file");
  std::string v1 = good;
  v1[4] = 1;
  testing::ExpectErrorAtByte(v1, glb, name, 4, "GLB version 1, only 2 is read");
  const std::size_t cut = good.size() - 10;
  testing::ExpectErrorAtByte(good.substr(0, cut), glb, name, cut, "the GLB header says " + std::to_string(good.size()));
  testing::ExpectErrorAtByte(good + "xxxx", glb, name, good.size(), "unexpected bytes after");
  // The header's length agrees with a cut file, but the BIN chunk claims more than is left.
  std::string cutBin = good.substr(0, cut);
  const auto size = static_cast<std::uint32_t>(cut);
  std::memcpy(cutBin.data() + 8, &size, 4);
  testing::ExpectErrorAtByte(cutBin, glb, name, cut, "GLB chunk 1 claims");
  // JSON broken inside the chunk: the byte offset in the file.
  std::string badJson = good;
  badJson[20] = '[';
  badJson[21] = ',';
  testing::ExpectErrorAtByte(badJson, glb, name, 21, "bad JSON chunk");
  // A BIN chunk dropped (header length fixed up): the buffer has no data.
  std::uint32_t jsonLength;
  std::memcpy(&jsonLength, good.data() + 12, 4);
  std::string noBin = good.substr(0, 20 + jsonLength);
  const auto noBinSize = static_cast<std::uint32_t>(noBin.size());
  std::memcpy(noBin.data() + 8, &noBinSize, 4);
  const ParseError e = testing::ReadError(noBin, glb, name);
  EXPECT_NE(std::string(e.what()).find("buffers[0] has no uri and is not the BIN chunk"), std::string::npos) << e.what();
  // Every prefix of a valid file: an error, never a crash.
  for (std::size_t n = 1; n < good.size(); n += 7) EXPECT_THROW(ReadMeshFromMemory(good.substr(0, n), glb, name), ParseError) << n;
}

}  // namespace
}  // namespace gestalt
