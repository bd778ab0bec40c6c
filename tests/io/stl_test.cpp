// STL: binary / ASCII detection, welding, and every kind of bad input.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using testing::ExpectErrorAtByte;
using testing::ExpectErrorAtLine;

void PutU32(std::string& s, std::uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }
void PutF32(std::string& s, float v) { s.append(reinterpret_cast<const char*>(&v), 4); }

// A binary STL: `header` padded to 80 bytes, `count` (the real count when negative), records.
std::string BinaryStl(const std::string& header, const std::vector<std::array<float, 9>>& triangles, std::int64_t count = -1) {
  std::string s = header;
  s.resize(80, ' ');
  PutU32(s, count < 0 ? static_cast<std::uint32_t>(triangles.size()) : static_cast<std::uint32_t>(count));
  for (const auto& t : triangles) {
    for (int c = 0; c < 3; ++c) PutF32(s, 0.0f);  // normal
    for (float v : t) PutF32(s, v);
    s.append(2, '\0');
  }
  return s;
}

const std::vector<std::array<float, 9>> kTwoTriangles = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};

const char* kAsciiTriangle =
    "solid one\n"
    " facet normal 0 0 1\n"
    "  outer loop\n"
    "   vertex 0 0 0\n"
    "   vertex 1 0 0\n"
    "   vertex 0 1 0\n"
    "  endloop\n"
    " endfacet\n"
    "endsolid one\n";

TEST(StlRead, BinaryHeaderStartingWithSolidIsStillBinary) {
  // Given a binary file whose 80-byte header starts with "solid" (as some exporters write),
  // when read, then the size check 84 + 50 n == file size identifies it as binary.
  const Mesh m = ReadMeshFromMemory(BinaryStl("solid exported by a CAD tool", kTwoTriangles), MeshFormat::kStl, "x.stl");
  EXPECT_EQ(m.TriangleCount(), 2u);
  EXPECT_EQ(m.VertexCount(), 4u);
  EXPECT_EQ(m.triangles[1], (Triangle{1, 3, 2}));
  // The same with a wrong count: still recognised as binary, so the error is about the count.
  ExpectErrorAtByte(BinaryStl("solid x\nfacet", kTwoTriangles, 3), MeshFormat::kStl, "x.stl", 80, "claims 3 triangles");
}

TEST(StlRead, AsciiVariants) {
  const Mesh m = ReadMeshFromMemory(kAsciiTriangle, MeshFormat::kStl, "a.stl");
  EXPECT_EQ(m.TriangleCount(), 1u);
  EXPECT_EQ(m.positions[1], Vec3(1, 0, 0));
  // Upper case, CRLF, no solid name, numbers with '+' and exponents, two solids, nan normals.
  const std::string upper =
      "SOLID\r\nFACET NORMAL nan nan nan\r\nOUTER LOOP\r\nVERTEX +1e0 0 0\r\nVERTEX 0 1.5E+1 0\r\nVERTEX 0 0 -2\r\n"
      "ENDLOOP\r\nENDFACET\r\nENDSOLID\r\nsolid b\nfacet normal 0 0 0 outer loop vertex 1 0 0 vertex 0 15 0 vertex 7 7 7 "
      "endloop endfacet endsolid b\n";
  const Mesh u = ReadMeshFromMemory(upper, MeshFormat::kStl, "u.stl");
  EXPECT_EQ(u.TriangleCount(), 2u);
  EXPECT_EQ(u.VertexCount(), 4u);
  EXPECT_EQ(u.positions[1], Vec3(0, 15, 0));
  EXPECT_EQ(u.triangles[1], (Triangle{0, 1, 3}));
  // An empty solid is an empty mesh.
  EXPECT_TRUE(ReadMeshFromMemory("solid empty\nendsolid empty\n", MeshFormat::kStl, "e.stl").Empty());
}

TEST(StlRead, BinaryErrorsNameTheByteOffset) {
  const std::string name = "part.stl";
  ExpectErrorAtByte("", MeshFormat::kStl, name, 0, "empty file");
  ExpectErrorAtByte(std::string(40, 'x'), MeshFormat::kStl, name, 0, "84-byte binary STL header");
  // A header that claims 10^9 triangles in a 1 kB file: an error before any allocation.
  std::string huge = BinaryStl("big", {}, 1000000000);
  huge.resize(1024, '\x7f');
  ExpectErrorAtByte(huge, MeshFormat::kStl, name, 80, "claims 1000000000 triangles");
  // Truncated in the middle of the second record.
  std::string cut = BinaryStl("cut", kTwoTriangles);
  cut.resize(cut.size() - 7);
  ExpectErrorAtByte(cut, MeshFormat::kStl, name, 80, "claims 2 triangles (184 bytes), but the file has 177 bytes");
  // More bytes than the count says.
  ExpectErrorAtByte(BinaryStl("long", kTwoTriangles) + "12345", MeshFormat::kStl, name, 184, "5 bytes after the 2 triangles");
  // NaN and Inf: the offset of the bad float (record 1 starts at 134; corner 2's y at +12+24+4).
  auto bad = kTwoTriangles;
  bad[1][7] = std::numeric_limits<float>::quiet_NaN();
  ExpectErrorAtByte(BinaryStl("nan", bad), MeshFormat::kStl, name, 134 + 12 + 24 + 4, "triangle 1 has a NaN or Inf");
  bad = kTwoTriangles;
  bad[0][0] = -std::numeric_limits<float>::infinity();
  ExpectErrorAtByte(BinaryStl("inf", bad), MeshFormat::kStl, name, 84 + 12, "NaN or Inf");
  // Garbage bytes: the count cannot match the size.
  std::string garbage;
  for (int i = 0; i < 1000; ++i) garbage += static_cast<char>((i * 7919) % 251);
  EXPECT_THROW(ReadMeshFromMemory(garbage, MeshFormat::kStl, name), ParseError);
}

TEST(StlRead, AsciiErrorsNameTheLine) {
  const std::string name = "text.stl";
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::string good = kAsciiTriangle;
  ExpectErrorAtLine(replace(good, "vertex 1 0 0", "vertex 1 nan 0"), MeshFormat::kStl, name, 5, "not a finite number", 13);
  ExpectErrorAtLine(replace(good, "vertex 1 0 0", "vertex 1 inf 0"), MeshFormat::kStl, name, 5, "not a finite number");
  ExpectErrorAtLine(replace(good, "vertex 0 1 0", "vertex 0 1e999 0"), MeshFormat::kStl, name, 6, "out of range");
  ExpectErrorAtLine(replace(good, "vertex 0 1 0", "vertex 0 1 0 4"), MeshFormat::kStl, name, 6, "expected 'endloop'");
  ExpectErrorAtLine(replace(good, "  endloop", "vertex 1 1 1\n  endloop"), MeshFormat::kStl, name, 7, "expected 'endloop'");
  ExpectErrorAtLine(replace(good, "vertex 0 0 0", "vertex 0 \xff\xfe 0"), MeshFormat::kStl, name, 4, "'\\xff\\xfe'", 13);
  ExpectErrorAtLine(replace(good, "vertex 0 0 0", "vertex 0 0"), MeshFormat::kStl, name, 5, "expected a vertex coordinate");
  ExpectErrorAtLine(replace(good, " facet normal", " facte normal"), MeshFormat::kStl, name, 2, "expected 'facet' or 'endsolid'");
  ExpectErrorAtLine(good.substr(0, good.find("endsolid")), MeshFormat::kStl, name, 9, "found end of file");
  ExpectErrorAtLine(good.substr(0, good.find("   vertex 0 1")), MeshFormat::kStl, name, 6, "expected 'vertex'");
  ExpectErrorAtLine(good + "trailing junk\n", MeshFormat::kStl, name, 10, "expected 'solid'");
  ExpectErrorAtLine("solid\nfacet normal 0 0 1 outer loop junk", MeshFormat::kStl, name, 2, "expected 'vertex'");
  // Control bytes after "solid": not text, so binary, and too short for that.
  ExpectErrorAtByte("solid\n\x01\x02 binary junk", MeshFormat::kStl, name, 0, "84-byte binary STL header");
}

}  // namespace
}  // namespace gestalt
