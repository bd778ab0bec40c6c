// Every resource limit of the readers (kernel/core/limits.h, docs/LIMITS.md) tested at its
// edge: an input exactly at the limit is read (and what it makes is what was estimated), one
// step above is refused with the estimate and the option in the message. The issue-16 hostile
// shapes (a 40,000-deep 3MF chain, 5,000-deep .csg nesting, escaping glTF buffers) are refused
// at the default limits, and the walks that used to recurse survive depths far past them.
#include <gtest/gtest.h>

#include <pthread.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "io/csg_reader.h"
#include "io/internal/byte_stream.h"
#include "io/internal/zip.h"
#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/openscad_primitives.h"

namespace gestalt {
namespace {

// Runs `f` and returns the message of the Error it throws ("" when it throws none).
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_REFUSED(call, text)                                                         \
  do {                                                                                     \
    const std::string m = ErrorOf([&] { (void)(call); });                                  \
    EXPECT_NE(m.find(text), std::string::npos) << "expected '" << (text) << "' in: " << m; \
  } while (0)

// ---- 3MF -----------------------------------------------------------------------------------

std::string Zip(const std::string& model) {
  internal::ZipWriter zip;
  zip.Add("3D/3dmodel.model", model);
  std::string bytes;
  internal::ByteSink out(&bytes);
  zip.Finish(out);
  out.Finish();
  return bytes;
}

const std::string kTetra =
    "<mesh><vertices><vertex x=\"0\" y=\"0\" z=\"0\"/><vertex x=\"1\" y=\"0\" z=\"0\"/><vertex x=\"0\" y=\"1\" z=\"0\"/>"
    "<vertex x=\"0\" y=\"0\" z=\"1\"/></vertices><triangles><triangle v1=\"0\" v2=\"2\" v3=\"1\"/><triangle v1=\"0\" v2=\"1\" "
    "v3=\"3\"/><triangle v1=\"0\" v2=\"3\" v3=\"2\"/><triangle v1=\"1\" v2=\"2\" v3=\"3\"/></triangles></mesh>";

std::string Model(const std::string& resources, int item, const std::string& tail = "") {
  return "<model xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\"><resources><object id=\"1\">" + kTetra +
         "</object>" + resources + "</resources><build><item objectid=\"" + std::to_string(item) + "\"/></build>" + tail + "</model>";
}

// Objects 2..n+1, each the only component of the next (one tetrahedron n+1 objects deep).
std::string Chain(int n) {
  std::string r;
  for (int i = 2; i <= n + 1; ++i) r += "<object id=\"" + std::to_string(i) + "\"><components><component objectid=\"" + std::to_string(i - 1) + "\"/></components></object>";
  return Zip(Model(r, n + 1));
}

// Levels 2..L+1 each place the previous twice: 2^L tetrahedra, 2^(L+1) - 1 placements counted
// (every object placed, its components' included).
std::string Doubling(int levels) {
  std::string r;
  for (int i = 2; i <= levels + 1; ++i) {
    r += "<object id=\"" + std::to_string(i) + "\"><components>";
    for (int k = 0; k < 2; ++k) r += "<component objectid=\"" + std::to_string(i - 1) + "\" transform=\"1 0 0 0 1 0 0 0 1 " + std::to_string(2 * k) + " 0 0\"/>";
    r += "</components></object>";
  }
  return Zip(Model(r, levels + 1));
}

Mesh Read3mf(const std::string& bytes, const Limits& limits = {}) { return ReadMeshFromMemory(bytes, MeshFormat::k3mf, "t.3mf", {.limits = limits}); }

TEST(Limits, ThreeMfComponentDepthAtTheLimit) {
  // Given a chain of components 11 objects deep
  const std::string chain = Chain(10);
  // then depth 11 reads the tetrahedron, depth 10 refuses it at the component
  EXPECT_EQ(Read3mf(chain, {.depth = 11}).TriangleCount(), 4u);
  EXPECT_REFUSED(Read3mf(chain, {.depth = 10}), "components nest 11 objects deep (limit 10 levels: --max-depth N");
}

TEST(Limits, ThreeMfChainOf40000IsRefusedAndTheWalkIsIterative) {
  // Given the 40,000-object chain (a stack overflow before)
  const std::string chain = Chain(40000);
  // then the default limit refuses it, and with the limit raised the walk (iterative) reads it
  EXPECT_REFUSED(Read3mf(chain), "components nest 1001 objects deep (limit 1,000 levels");
  const Mesh m = Read3mf(chain, {.depth = 40001});
  EXPECT_EQ(m.TriangleCount(), 4u);
  EXPECT_EQ(m.positions[3], Vec3(0, 0, 1));
}

TEST(Limits, ThreeMfPlacementsAndTrianglesAtTheLimit) {
  // Given 2^10 tetrahedra placed through 2^11 - 1 placements
  const std::string file = Doubling(10);
  const Mesh m = Read3mf(file, {.placements = 2047});
  EXPECT_EQ(m.TriangleCount(), 4096u);
  EXPECT_EQ(m.Bounds().max.x(), 2.0 * 10 + 1);  // each level moves its second copy by 2
  EXPECT_REFUSED(Read3mf(file, {.placements = 2046}), "the build places 2,047 objects and components so far (limit 2,046 placements");
  EXPECT_EQ(Read3mf(file, {.triangles = 4096}).TriangleCount(), 4096u);
  EXPECT_REFUSED(Read3mf(file, {.triangles = 4095}), "the build expands to 4,096 triangles so far (limit 4,095 triangles: --max-triangles N");
}

TEST(Limits, ThreeMfFourMillionPlacementsAreRefusedQuickly) {
  // Given the 908-byte file with 2^22 placements (hours before: quadratic appends)
  const std::string file = Doubling(22);
  EXPECT_LT(file.size(), 2000u);
  EXPECT_REFUSED(Read3mf(file), "(limit 1,000,000 placements");
}

TEST(Limits, ThreeMfInflatedPartAtTheLimit) {
  // Given a model part padded by a comment that deflates ~1000:1
  const std::string model = Model("", 1, "<!--" + std::string(1 << 20, ' ') + "-->");
  const std::string file = Zip(model);
  EXPECT_LT(file.size() * 500, model.size());
  EXPECT_EQ(Read3mf(file, {.bytes = model.size()}).TriangleCount(), 4u);
  EXPECT_REFUSED(Read3mf(file, {.bytes = model.size() - 1}),
                 "inflates to " + Grouped(model.size()) + " bytes from ");
}

// ---- glTF ----------------------------------------------------------------------------------

// One buffer with a triangle's float positions (data URI), its accessor 0, and `extra` JSON.
std::string Gltf(const std::string& extra, const std::string& accessors = "") {
  return "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,"
         "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
         "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}" + accessors + "],"
         "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]" + extra + "}";
}

Mesh ReadGltf(const std::string& text, const Limits& limits = {}) { return ReadMeshFromMemory(text, MeshFormat::kGltf, "t.gltf", {.limits = limits}); }

TEST(Limits, GltfNodePlacementsAndDepthAtTheLimit) {
  // Given 50 sibling nodes placing one triangle, and a chain of 50 nodes
  std::string nodes, roots, chain;
  for (int k = 0; k < 50; ++k) {
    nodes += std::string(k ? "," : "") + "{\"mesh\":0,\"translation\":[" + std::to_string(k) + ",0,0]}";
    roots += std::string(k ? "," : "") + std::to_string(k);
    chain += std::string(k ? "," : "") + "{\"mesh\":0" + (k < 49 ? ",\"children\":[" + std::to_string(k + 1) + "]" : "") + "}";
  }
  const std::string flat = Gltf(",\"nodes\":[" + nodes + "],\"scenes\":[{\"nodes\":[" + roots + "]}]");
  const std::string deep = Gltf(",\"nodes\":[" + chain + "],\"scenes\":[{\"nodes\":[0]}]");
  EXPECT_EQ(ReadGltf(flat, {.placements = 50}).TriangleCount(), 50u);
  EXPECT_REFUSED(ReadGltf(flat, {.placements = 49}), "nodes[49] is placement 50 (limit 49 placements: --max-placements N");
  EXPECT_EQ(ReadGltf(flat, {.triangles = 50}).TriangleCount(), 50u);
  EXPECT_REFUSED(ReadGltf(flat, {.triangles = 49}), "nodes[49] brings the scene to 50 triangles (limit 49 triangles");
  EXPECT_EQ(ReadGltf(deep, {.depth = 50}).TriangleCount(), 50u);
  EXPECT_REFUSED(ReadGltf(deep, {.depth = 49}), "nodes[49] is 50 levels of nodes deep (limit 49 levels");
}

TEST(Limits, GltfAccessorWithoutBytesAtTheLimit) {
  // Given accessors without a buffer view (all zeros, backed by no bytes: the 1e8 and
  // 3e8 counts took gigabytes before they were refused, or were read)
  auto zeros = [](std::uint64_t positions, std::uint64_t indices) {
    std::string doc = "{\"asset\":{\"version\":\"2.0\"},\"accessors\":[{\"componentType\":5126,\"count\":" + std::to_string(positions) +
                      ",\"type\":\"VEC3\"}";
    if (indices) doc += ",{\"componentType\":5125,\"count\":" + std::to_string(indices) + ",\"type\":\"SCALAR\"}";
    return doc + "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}" + (indices ? ",\"indices\":1" : "") + "}]}]}";
  };
  EXPECT_EQ(ReadGltf(zeros(30, 0), {.triangles = 30}).TriangleCount(), 10u);
  EXPECT_REFUSED(ReadGltf(zeros(31, 0), {.triangles = 30}), "accessors[0] (meshes[0].primitives[0] POSITION) has count 31 (limit 30 triangles");
  EXPECT_EQ(ReadGltf(zeros(3, 90), {.triangles = 30}).TriangleCount(), 30u);
  EXPECT_REFUSED(ReadGltf(zeros(3, 93), {.triangles = 30}), "has count 93 (limit 30 triangles");
  EXPECT_REFUSED(ReadGltf(zeros(100'000'000, 0)), "has count 100,000,000 (limit 50,000,000 triangles");
  EXPECT_REFUSED(ReadGltf(zeros(3, 300'000'000)), "has count 300,000,000 (limit 50,000,000 triangles");
}

// A folder with a .gltf whose one buffer is `uri` of `length` bytes.
struct GltfFolder {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "gestalt_limits_gltf" / "sub";
  GltfFolder(const std::string& uri, std::uint64_t length) {
    std::filesystem::create_directories(dir);
    const char triangle[36] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, char(0x80), 0x3f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, char(0x80), 0x3f, 0, 0, 0, 0};
    std::ofstream(dir / "ext.mesh.bin", std::ios::binary).write(triangle, 36);
    std::ofstream(dir.parent_path() / "outside.bin", std::ios::binary).write(triangle, 36);
    std::ofstream(dir / "t.gltf") << "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":" << length << ",\"uri\":\"" << uri
                                  << "\"}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],\"accessors\":[{\"bufferView\":0,"
                                     "\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}]}";
  }
  std::string File() const { return (dir / "t.gltf").string(); }
};

TEST(Limits, GltfExternalBuffersStayInTheFolder) {
  // A buffer beside the file reads, also when the path has no folder part (cwd)
  const GltfFolder ok("ext.mesh.bin", 36);
  EXPECT_EQ(ReadMesh(ok.File()).TriangleCount(), 1u);
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(ok.dir);
  const Mesh bare = ReadMesh("t.gltf");
  std::filesystem::current_path(cwd);
  EXPECT_EQ(bare.positions[1], Vec3(1000, 0, 0));  // glTF is in metres, read in millimetres
  // Only the declared bytes are read (the file may be longer)
  EXPECT_EQ(ReadMesh(GltfFolder("ext.mesh.bin", 36).File()).VertexCount(), 3u);
  // Outside the folder, devices and absurd lengths are refused
  EXPECT_REFUSED(ReadMesh(GltfFolder("../outside.bin", 36).File()), "outside the folder");
  EXPECT_REFUSED(ReadMesh(GltfFolder("../../../../../../../../../etc/passwd", 36).File()), "outside the folder");
  EXPECT_REFUSED(ReadMesh(GltfFolder("/dev/zero", 36).File()), "outside the folder");
  EXPECT_REFUSED(ReadMesh(GltfFolder("ext.mesh.bin", 37).File()), "holds 36 bytes, fewer than the 37 declared");
  EXPECT_REFUSED(ReadMesh(GltfFolder("../../../../dev/zero", std::uint64_t{1} << 40).File()), "declares 1,099,511,627,776 bytes (limit 1,073,741,824 bytes");
  std::filesystem::remove_all(ok.dir.parent_path());
}

// ---- .csg ----------------------------------------------------------------------------------

Solid ReadCsg(const std::string& text, const Limits& limits = {}) {
  const CsgReadOptions o{.warn = [](const std::string&) {}, .limits = limits};
  return EvaluateCsgDesign(ReadCsgDesignFromMemory(text, "t.csg", ".", o), "t.csg", o);
}

std::string Nested(const std::string& op, int levels, const std::string& leaf) {
  std::string s;
  for (int k = 0; k < levels; ++k) s += op + " {\n";
  s += leaf;
  for (int k = 0; k < levels; ++k) s += "}\n";
  return s;
}

TEST(Limits, CsgNestingAtTheLimit) {
  // Given blocks nested 20 deep around a cube (the cube is level 21, its size vector 22)
  const std::string text = Nested("union()", 20, "cube(size = [1, 1, 1]);\n");
  EXPECT_EQ(ReadCsg(text, {.depth = 22}).Volume(), 1.0);
  EXPECT_REFUSED(ReadCsg(text, {.depth = 21}), "t.csg:21:14: nesting 22 levels deep (limit 21 levels: --max-depth N");
  EXPECT_EQ(ReadCsg(Nested("union()", 21, "cube();\n"), {.depth = 22}).Volume(), 1.0);
  EXPECT_REFUSED(ReadCsg(Nested("union()", 22, "cube();\n"), {.depth = 22}), "t.csg:23:1: nesting 23 levels deep");
  EXPECT_REFUSED(ReadCsg(Nested("union()", 5000, "cube();\n")), "nesting 1001 levels deep (limit 1,000 levels");
}

// Runs `f` on a thread with a `bytes` stack (a TBB worker has 4 MB, the main thread 8 MB).
void OnStack(std::size_t bytes, const std::function<void()>& f) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, bytes);
  pthread_t t;
  auto run = [](void* p) -> void* {
    (*static_cast<const std::function<void()>*>(p))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&t, &attr, run, const_cast<std::function<void()>*>(&f)), 0);
  pthread_join(t, nullptr);
  pthread_attr_destroy(&attr);
}

TEST(Limits, CsgAtTheDefaultDepthFitsInTwoMegabytesOfStack) {
  // Given every kind of block nested 997 deep around a cube with a size vector (999 levels;
  // a multmatrix's matrix adds two: 1,000, the most the default allows), parsed, built and
  // evaluated on a 2 MB stack (a quarter of the main thread's)
  for (const char* op : {"union()", "difference()", "hull()", "multmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])",
                         "intersection()", "color([1, 0, 0, 1])", "render(convexity = 1)"}) {
    double volume = 0;
    OnStack(2 << 20, [&] { volume = ReadCsg(Nested(op, 997, "cube(size = [2, 1, 1]);\n")).Volume(); });
    EXPECT_DOUBLE_EQ(volume, 2.0) << op;
  }
}

TEST(Limits, CsgPrimitiveTrianglesAtTheLimit) {
  // The estimate is the exact count of OpenSCAD's tessellation: a limit equal to it reads
  const std::size_t sphere = OpenScadSphere(1, {.fn = 64}).TriangleCount();
  const std::size_t cylinder = OpenScadCylinder(1, 1, 1, false, {.fn = 64}).TriangleCount();
  const std::size_t cone = OpenScadCylinder(1, 1, 0, false, {.fn = 64}).TriangleCount();
  EXPECT_EQ(sphere, 2u * 64 * 31 + 2 * 62);
  EXPECT_EQ(ReadCsg("sphere($fn = 64, r = 1);", {.primitiveTriangles = sphere}).ToMesh().TriangleCount(), sphere);
  EXPECT_REFUSED(ReadCsg("sphere($fn = 64, r = 1);", {.primitiveTriangles = sphere - 1}),
                 "t.csg:1:1: sphere() would make ~" + Grouped(sphere) + " triangles (limit " + Grouped(sphere - 1));
  EXPECT_EQ(ReadCsg("cylinder($fn = 64, h = 1, r = 1);", {.primitiveTriangles = cylinder}).ToMesh().TriangleCount(), cylinder);
  EXPECT_REFUSED(ReadCsg("cylinder($fn = 64, h = 1, r = 1);", {.primitiveTriangles = cylinder - 1}), "cylinder() would make ~" + Grouped(cylinder));
  EXPECT_EQ(ReadCsg("cylinder($fn = 64, h = 1, r1 = 1, r2 = 0);", {.primitiveTriangles = cone}).ToMesh().TriangleCount(), cone);
  EXPECT_REFUSED(ReadCsg("cylinder($fn = 64, h = 1, r1 = 1, r2 = 0);", {.primitiveTriangles = cone - 1}), "cylinder() would make ~" + Grouped(cone));
  // The 60-byte files: $fn = 4000 (16M triangles, 4 GB and 67 s before) and 30000
  EXPECT_REFUSED(ReadCsg("sphere($fn = 4000, r = 1);"), "sphere() would make ~15,999,996 triangles (limit 2,000,000 triangles per primitive");
  EXPECT_REFUSED(ReadCsg("sphere($fn = 30000, r = 1);"), "sphere() would make ~899,999,996 triangles");
}

TEST(Limits, CsgAllPrimitivesTogetherAtTheLimit) {
  // Three spheres of 3,968 + 124 triangles each: 3 x 4,092
  const std::string text = "union() { sphere($fn = 64); multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { sphere($fn = 64); } "
                           "multmatrix([[1, 0, 0, 6], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { sphere($fn = 64); } }";
  EXPECT_EQ(ReadCsg(text, {.triangles = 3 * 4092}).ToMesh().TriangleCount(), 3u * 4092);
  EXPECT_REFUSED(ReadCsg(text, {.triangles = 3 * 4092 - 1}), "sphere() brings the design's primitives to ~12,276 triangles (limit 12,275 triangles");
}

TEST(Limits, CsgExtrusionSlicesAtTheLimit) {
  // A square twisted in 10 slices: 2 triangles per side per slice and two 2-triangle caps
  // (the estimate counts the caps as 2 x corners, 4 more than made)
  const std::string text = "linear_extrude(height = 1, twist = 90, slices = 10) { square(size = [1, 1]); }";
  const std::uint64_t estimate = 2 * 4 * 10 + 2 * 4;
  EXPECT_EQ(ReadCsg(text, {.primitiveTriangles = estimate}).ToMesh().TriangleCount(), 2u * 4 * 10 + 4);
  EXPECT_REFUSED(ReadCsg(text, {.primitiveTriangles = estimate - 1}), "linear_extrude() would make ~88 triangles");
  // The slices = 1e20 (undefined behaviour in the int conversion before): clamped, refused
  EXPECT_REFUSED(ReadCsg("linear_extrude(height = 1, twist = 90, slices = 1e20) { square(size = [1, 1]); }"),
                 "linear_extrude() would make ~8,000,008 triangles (limit 2,000,000");
  EXPECT_REFUSED(ReadCsg("rotate_extrude($fn = 1000000) { multmatrix([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { square(size = [1, 1]); } }"),
                 "rotate_extrude() would make ~8,000,008 triangles");
}

}  // namespace
}  // namespace gestalt
