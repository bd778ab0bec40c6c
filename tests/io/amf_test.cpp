// import() of AMF: objects read as meshes with their exact volumes, volumes of one mesh joined,
// zipped AMF, units warned about, and malformed files refused at their line.
#include "io/amf.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/csg_reader.h"
#include "io/internal/byte_stream.h"
#include "io/internal/zip.h"
#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"

namespace gestalt {
namespace {

namespace fs = std::filesystem;

// A box as an AMF object: 8 vertices, 12 outward triangles (split over two volumes if asked).
std::string Box(double x0, double y0, double z0, double sx, double sy, double sz, bool twoVolumes = false) {
  std::string out = "<object><mesh><vertices>";
  for (int i = 0; i < 8; ++i) {
    out += "<vertex><coordinates><x>" + std::to_string(x0 + (i & 1 ? sx : 0)) + "</x><y>" + std::to_string(y0 + (i & 2 ? sy : 0)) +
           "</y><z>" + std::to_string(z0 + (i & 4 ? sz : 0)) + "</z></coordinates></vertex>";
  }
  out += "</vertices><volume>";
  const int t[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (int i = 0; i < 12; ++i) {
    if (twoVolumes && i == 6) out += "</volume><volume>";
    out += "<triangle><v1>" + std::to_string(t[i][0]) + "</v1><v2>" + std::to_string(t[i][1]) + "</v2><v3>" +
           std::to_string(t[i][2]) + "</v3></triangle>";
  }
  return out + "</volume></mesh></object>";
}

fs::path Write(const std::string& name, const std::string& bytes) {
  const fs::path p = fs::temp_directory_path() / ("gestalt_amf_" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::vector<std::string> g_warnings;
void Collect(const std::string& w) { g_warnings.push_back(w); }

TEST(AmfTest, ObjectsAndVolumes) {
  // Given two boxes, the second's triangles in two volumes, with metadata and a material
  const std::string amf = "<?xml version=\"1.0\"?>\n<amf unit=\"millimeter\"><metadata type=\"name\">x</metadata>"
                          "<material id=\"1\"><color><r>1</r><g>0</g><b>0</b></color></material>" +
                          Box(0, 0, 0, 4, 3, 2) + Box(10, 0, 0, 1.5, 2.5, 0.5, true) + "</amf>";
  g_warnings.clear();
  const std::vector<Mesh> m = ReadAmf(Write("two.amf", amf).string(), Collect);
  // then two closed meshes with the boxes' volumes, no warning
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(SignedVolume(m[0]), 24.0, 1e-12);
  EXPECT_NEAR(SignedVolume(m[1]), 1.875, 1e-12);
  EXPECT_TRUE(g_warnings.empty());
}

TEST(AmfTest, ImportUnitesObjectsAndReadsZippedFiles) {
  // Given two overlapping boxes (24 + 27 - 4 overlap) in a zipped AMF with inch units
  const std::string amf = "<amf unit=\"inch\">" + Box(0, 0, 0, 4, 3, 2) + Box(2, 1, 1, 3, 3, 3) + "</amf>";
  internal::ZipWriter zip;
  zip.Add("parts.amf", amf);
  std::string bytes;
  {
    internal::ByteSink sink(&bytes);
    zip.Finish(sink);
    sink.Finish();
  }
  const fs::path p = Write("zipped.amf", bytes);
  // when import()ed from a .csg
  g_warnings.clear();
  const CsgReadOptions o{.warn = Collect};
  const std::string csg = "import(file = \"" + p.string() + "\");";
  // (the .csg read as if beside the AMF: imports stay inside the .csg's folder)
  const Solid s = EvaluateCsgDesign(ReadCsgDesignFromMemory(csg, "t.csg", p.parent_path().string(), o), "t.csg", o);
  // then the union's volume, and the unit ignored with a warning (as OpenSCAD 2021.01)
  EXPECT_NEAR(s.Volume(), 47.0, 1e-9);
  ASSERT_EQ(g_warnings.size(), 1u);
  EXPECT_NE(g_warnings[0].find("AMF unit 'inch' ignored"), std::string::npos);
}

TEST(AmfTest, MalformedFilesAreRefused) {
  // a coordinate that is not a number, a corner beyond the vertices, broken XML
  const std::string bad = "<amf><object><mesh><vertices><vertex><coordinates><x>1O</x></coordinates></vertex></vertices></mesh></object></amf>";
  EXPECT_THROW(ReadAmf(Write("bad1.amf", bad).string(), Collect), ParseError);
  const std::string corner = "<amf><object><mesh><vertices><vertex><coordinates><x>0</x></coordinates></vertex></vertices>"
                             "<volume><triangle><v1>0</v1><v2>0</v2><v3>7</v3></triangle></volume></mesh></object></amf>";
  EXPECT_THROW(ReadAmf(Write("bad2.amf", corner).string(), Collect), ParseError);
  EXPECT_THROW(ReadAmf(Write("bad3.amf", "<amf><object>").string(), Collect), ParseError);
  EXPECT_THROW(ReadAmf("/nonexistent/x.amf", Collect), Error);
}

}  // namespace
}  // namespace gestalt
