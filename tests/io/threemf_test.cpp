// 3MF: exact round trips, files as other programs write them (several objects, components with
// transforms, units, extensions' elements), OpenSCAD's own export, and bad archives and XML.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "io/internal/byte_stream.h"
#include "io/internal/zip.h"
#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

const std::string kRels =
    "<?xml version=\"1.0\"?><Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\" Target=\"/3D/part.model\" Id=\"r\"/>"
    "</Relationships>";

// An archive with the given parts.
std::string Zip(const std::vector<std::pair<std::string, std::string>>& parts) {
  internal::ZipWriter zip;
  for (const auto& [name, data] : parts) zip.Add(name, data);
  std::string bytes;
  internal::ByteSink out(&bytes);
  zip.Finish(out);
  out.Finish();
  return bytes;
}

// A 3MF whose model part (3D/part.model, named by _rels/.rels) is `model`.
std::string ThreeMf(const std::string& model) { return Zip({{"_rels/.rels", kRels}, {"3D/part.model", model}}); }

const std::string kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\"";
const std::string kTriangleObject =
    "<object id=\"1\"><mesh><vertices><vertex x=\"0\" y=\"0\" z=\"0\"/><vertex x=\"1\" y=\"0\" z=\"0\"/>"
    "<vertex x=\"0\" y=\"1\" z=\"0\"/></vertices><triangles><triangle v1=\"0\" v2=\"1\" v3=\"2\"/></triangles></mesh></object>";

std::string Model(const std::string& attributes, const std::string& resources, const std::string& build) {
  return kHeader + attributes + ">\n<resources>" + resources + "</resources>\n<build>" + build + "</build>\n</model>\n";
}

Mesh Read(const std::string& bytes) { return ReadMeshFromMemory(bytes, MeshFormat::k3mf, "t.3mf"); }

// Reading gives a ParseError whose message contains `text`, located in `file` (at `line` if not 0).
void ExpectError(const std::string& bytes, const std::string& file, const std::string& text, std::uint64_t line = 0) {
  const ParseError e = testing::ReadError(bytes, MeshFormat::k3mf, "t.3mf");
  EXPECT_EQ(e.where().file, file) << e.what();
  if (line != 0) {
    EXPECT_EQ(e.where().line, line) << e.what();
  }
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "expected '" << text << "' in: " << e.what();
}

TEST(ThreeMf, RoundTripIsExact) {
  const Mesh m = testing::RandomMesh(3, 500, 900);  // magnitudes from 1e-300 to 1e300: all digits kept
  EXPECT_TRUE(testing::SameMesh(Read(WriteMeshToMemory(m, MeshFormat::k3mf)), m));
  Mesh withNormals = testing::Ball();
  const Mesh r = Read(WriteMeshToMemory(withNormals, MeshFormat::k3mf));
  EXPECT_TRUE(testing::SameMesh(r, withNormals));
  EXPECT_TRUE(r.normals.empty());  // 3MF has no normals
  EXPECT_TRUE(Read(WriteMeshToMemory(Mesh{}, MeshFormat::k3mf)).Empty());
  // The same bytes every time (fixed ZIP dates), and the default part name.
  EXPECT_EQ(WriteMeshToMemory(m, MeshFormat::k3mf), WriteMeshToMemory(m, MeshFormat::k3mf));
  EXPECT_NE(WriteMeshToMemory(m, MeshFormat::k3mf).find("3D/3dmodel.model"), std::string::npos);
}

TEST(ThreeMf, ObjectsComponentsAndTransformsAreMerged) {
  // Object 2 holds object 1 twice: moved by (10, 0, 0) and turned 90 degrees about z; the build
  // places object 2 lifted by 5 and object 1 as is; a support object is left out.
  const std::string resources =
      "<!-- comment --><m:basematerials id=\"9\" xmlns:m=\"x\"><m:base name=\"red\"/></m:basematerials>" + kTriangleObject +
      "<object id=\"2\" type=\"model\" name=\"a &amp; b\"><components>"
      "<component objectid=\"1\" transform=\"1 0 0 0 1 0 0 0 1 10 0 0\"/>"
      "<component objectid=\"1\" transform=\"0 1 0 -1 0 0 0 0 1 0 0 0\"/></components></object>"
      "<object id=\"3\" type=\"support\"><components><component objectid=\"1\"/></components></object>";
  const std::string build = "<item objectid=\"2\" transform=\"1 0 0 0 1 0 0 0 1 0 0 5\"/><item objectid=\"1\"/><item objectid=\"3\"/>";
  const Mesh m = Read(ThreeMf(Model(" unit=\"millimeter\"", "<metadata name=\"Title\">x</metadata>" + resources, build)));
  ASSERT_EQ(m.VertexCount(), 9u);
  ASSERT_EQ(m.TriangleCount(), 3u);
  EXPECT_EQ(m.positions[1], Vec3(11, 0, 5));  // first component, lifted
  EXPECT_EQ(m.positions[4], Vec3(0, 1, 5));   // (1,0,0) turned: x' = x m00 + y m10 = 0, y' = x m01 = 1
  EXPECT_EQ(m.positions[5], Vec3(-1, 0, 5));  // (0,1,0) turned
  EXPECT_EQ(m.positions[7], Vec3(1, 0, 0));   // the plain item
  EXPECT_EQ(m.triangles[2], (Triangle{6, 7, 8}));
}

TEST(ThreeMf, UnitsConvertToMillimetres) {
  for (const auto& [unit, scale] : std::vector<std::pair<std::string, double>>{
           {"micron", 1e-3}, {"millimeter", 1}, {"centimeter", 10}, {"inch", 25.4}, {"foot", 304.8}, {"meter", 1000}}) {
    const Mesh m = Read(ThreeMf(Model(" unit=\"" + unit + "\"", kTriangleObject, "<item objectid=\"1\"/>")));
    EXPECT_EQ(m.positions[1], Vec3(scale, 0, 0)) << unit;
  }
  EXPECT_EQ(Read(ThreeMf(Model("", kTriangleObject, "<item objectid=\"1\"/>"))).positions[2], Vec3(0, 1, 0));  // default
  ExpectError(ThreeMf(Model(" unit=\"parsec\"", kTriangleObject, "")), "t.3mf/3D/part.model", "unit=\"parsec\" is not a 3MF unit", 2);
}

// OpenSCAD 2021.01 exports 3MF through lib3mf (ZIP64 extra fields); its cubes have exact
// volumes. And it imports ours. Skipped where openscad is not installed.
TEST(ThreeMf, InteropWithOpenScad) {
  if (std::system("command -v openscad >/dev/null") != 0) GTEST_SKIP() << "openscad not installed";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("gestalt_3mf_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "x.scad") << "cube([10, 20, 30]); translate([40, 0, 0]) cube([1, 2, 3]);\n";
  ASSERT_EQ(std::system(("openscad -o " + (dir / "x.3mf").string() + " " + (dir / "x.scad").string() + " 2>/dev/null").c_str()), 0);
  const Mesh m = ReadMesh((dir / "x.3mf").string());
  EXPECT_EQ(SignedVolume(m), 6006.0);
  EXPECT_EQ(m.Bounds().max, Vec3(41, 20, 30));
  WriteMesh(testing::UnitCube().Transformed(Transform::Scale(Vec3(2, 3, 4))), (dir / "ours.3mf").string());
  std::ofstream(dir / "import.scad") << "import(\"" << (dir / "ours.3mf").string() << "\");\n";
  ASSERT_EQ(std::system(("openscad -o " + (dir / "back.stl").string() + " " + (dir / "import.scad").string() + " 2>/dev/null").c_str()), 0);
  EXPECT_EQ(SignedVolume(ReadMesh((dir / "back.stl").string())), 24.0);
  std::filesystem::remove_all(dir);
}

TEST(ThreeMf, BadArchivesNameTheByte) {
  const std::string good = WriteMeshToMemory(testing::UnitCube(), MeshFormat::k3mf);
  const auto f = MeshFormat::k3mf;
  testing::ExpectErrorAtByte("solid x\n", f, "t.3mf", 0, "not a ZIP archive");
  testing::ExpectErrorAtByte(good.substr(0, good.size() - 30), f, "t.3mf", good.size() - 30, "no end-of-directory record (truncated?)");
  // Every prefix: an error, never a crash.
  for (std::size_t n = 1; n < good.size(); n += 13) EXPECT_THROW(Read(good.substr(0, n)), ParseError) << n;
  // A byte of deflated data changed: the CRC or the deflate stream says so.
  std::string flipped = good;
  const std::size_t model = good.find("3D/3dmodel.model") + 16 + 40;  // inside the model's data
  flipped[model] = static_cast<char>(flipped[model] ^ 0x55);
  const ParseError e = testing::ReadError(flipped, f, "t.3mf");
  EXPECT_TRUE(std::string(e.what()).find("CRC mismatch") != std::string::npos ||
              std::string(e.what()).find("not valid deflate data") != std::string::npos ||
              std::string(e.what()).find("inflates to") != std::string::npos)
      << e.what();
  testing::ExpectErrorAtByte(Zip({{"_rels/.rels", kRels}}), f, "t.3mf", 0, "the 3MF archive has no model part '3D/part.model'");
  testing::ExpectErrorAtByte(Zip({{"other.txt", "x"}}), f, "t.3mf", 0, "no model part '3D/3dmodel.model'");
}

TEST(ThreeMf, BadXmlNamesPartLineAndColumn) {
  const std::string part = "t.3mf/3D/part.model";
  const std::string item = "<item objectid=\"1\"/>";
  ExpectError(ThreeMf(kHeader + ">\n<resources>\n</build>\n</model>"), part, "</build> does not match <resources>", 4);
  ExpectError(ThreeMf(kHeader + ">\n<resources>"), part, "the part ends inside <resources>");
  ExpectError(ThreeMf("<?xml version=\"1.0\"?>\n<thing/>"), part, "the root element is <thing>, expected <model>", 2);
  ExpectError(ThreeMf(Model("", "<object id=\"1\"><mesh><vertices>\n<vertex x=\"0\" y=\"zero\" z=\"0\"/>", "")), part,
              "expected a number for y, found \"zero\"", 4);
  ExpectError(ThreeMf(Model("", "<object id=\"1\"><mesh><vertices>\n<vertex x=\"0\" y=\"1e999\" z=\"0\"/>", "")), part,
              "y=\"1e999\" is not a finite number", 4);
  ExpectError(ThreeMf(Model("", "<object id=\"1\"><mesh><vertices><vertex x=\"0\" y=\"0\"/>", "")), part, "<vertex> has no attribute z", 3);
  ExpectError(ThreeMf(Model("", "<object id=\"1\"><mesh><vertices><vertex x=\"0\" y=\"0\" z=\"0\"/></vertices>\n<triangles>"
                                "<triangle v1=\"0\" v2=\"1\" v3=\"0\"/>",
                            "")),
              part, "v2=\"1\" is out of range (the mesh has 1 vertices)", 4);
  ExpectError(ThreeMf(Model("", kTriangleObject, "\n<item objectid=\"7\"/>")), part, "objectid=\"7\" names no object defined before it", 5);
  ExpectError(ThreeMf(Model("", kTriangleObject + kTriangleObject, item)), part, "object id 1 is defined twice");
  ExpectError(ThreeMf(Model("", kTriangleObject, "<item objectid=\"1\" transform=\"1 0 0\"/>")), part, "is not 12 finite numbers");
  ExpectError(ThreeMf(Model("", kTriangleObject, "<item objectid=\"1\" transform=\"0 0 0 0 0 0 0 0 0 0 0 0\"/>")), part, "transform: ");
  ExpectError(ThreeMf(Model("", kTriangleObject, "<item objectid=\"1\" p:path=\"/3D/other.model\"/>")), part, "other model parts");
  ExpectError(ThreeMf(Model(" xmlns:s=\"http://schemas.microsoft.com/3dmanufacturing/slice/2015/07\" requiredextensions=\"s\"",
                            kTriangleObject, item)),
              part, "requires the 3MF extension http://schemas.microsoft.com/3dmanufacturing/slice/2015/07");
  ExpectError(ThreeMf(Model("", "<object id=\"1\" id=\"2\"/>", "")), part, "attribute id given twice");
  ExpectError(ThreeMf("<!DOCTYPE model>" + Model("", "", "")), part, "DOCTYPE");
  ExpectError(ThreeMf(Model("", "", "") + "<model/>"), part, "content after the root element");
  ExpectError(ThreeMf(Model("", "<object id=\"1\" type=\"a &bogus; b\"/>", "")), part, "unknown entity &bogus;");
  ExpectError(Zip({{"_rels/.rels", "<Relationships><Relationship Type=\"x\"</Relationships>"}}), "t.3mf/_rels/.rels",
              "expected a space before the next attribute", 1);
  // Exponential nesting (each object holds the previous one twice) is refused, not expanded.
  std::string nested = kTriangleObject;
  for (int k = 2; k <= 40; ++k) {
    nested += "<object id=\"" + std::to_string(k) + "\"><components><component objectid=\"" + std::to_string(k - 1) +
              "\"/><component objectid=\"" + std::to_string(k - 1) + "\"/></components></object>";
  }
  ExpectError(ThreeMf(Model("", nested, "<item objectid=\"40\"/>")), part, "more than 2^32-1 vertices");
}

// The archive hides the XML from byte mutations (CRC), so mutate the model part itself and zip
// it: every result is a mesh or a ParseError with a line, never a crash.
TEST(ThreeMf, MutatedModelXmlGivesAMeshOrAParseError) {
  const std::string model = Model(" unit=\"inch\"", kTriangleObject + "<object id=\"2\"><components><component objectid=\"1\" "
                                  "transform=\"1 0 0 0 1 0 0 0 1 10 0 0\"/></components></object>",
                                  "<item objectid=\"2\"/><item objectid=\"1\"/>");
  const std::string tokens[] = {"<", ">", "/>", "\"", "&amp;", "&#x41;", "<!--", "-->", "<?", "?>", "=", " ", "\n", "-", "1e400", "9999999999"};
  std::mt19937 rng(11);
  int errors = 0, reads = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string m = model;
    for (int k = 0, n = 1 + static_cast<int>(rng() % 3); k < n; ++k) {
      const std::size_t at = rng() % (m.size() + 1);
      switch (rng() % 4) {
        case 0: if (at < m.size()) m[at] = static_cast<char>(rng()); break;
        case 1: m.erase(at, rng() % 12); break;
        case 2: m.resize(at); break;
        default: m.insert(at, tokens[rng() % std::size(tokens)]); break;
      }
    }
    try {
      Read(ThreeMf(m)).CheckIndices("fuzz");
      ++reads;
    } catch (const ParseError& e) {
      ++errors;
      EXPECT_GT(e.where().line, 0u) << e.what();
    }
  }
  EXPECT_GT(errors, 1000);
  EXPECT_GT(reads, 100);
}

}  // namespace
}  // namespace gestalt
