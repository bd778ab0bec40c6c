// OFF: header variants, polygons, and every kind of bad input.
#include <gtest/gtest.h>

#include <string>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using testing::ExpectErrorAtLine;

Mesh ReadOff(const std::string& text) { return ReadMeshFromMemory(text, MeshFormat::kOff, "t.off"); }

const std::string kSquare = "OFF\n4 1 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";

TEST(OffRead, PolygonsAndVariants) {
  const Mesh m = ReadOff(kSquare);
  ASSERT_EQ(m.TriangleCount(), 2u);
  EXPECT_EQ(m.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(m.faceIds, (std::vector<std::uint32_t>{0, 0}));
  // Comments, blank lines, counts on the header line, face colours, CRLF, no final newline.
  const Mesh c = ReadOff("# comment\n\nOFF 3 1 0 # counts here\r\n# more\n0 0 0\r\n1 0 0\r\n\n0 1 0\r\n3 0 1 2 255 0 0 255");
  EXPECT_EQ(c.TriangleCount(), 1u);
  EXPECT_EQ(c.positions[2], Vec3(0, 1, 0));
  // COFF (colour per vertex, RGB or RGBA), NOFF (normal), STOFF; an omitted edge count.
  EXPECT_EQ(ReadOff("COFF\n3 1\n0 0 0 255 0 0 255\n1 0 0 0 255 0\n0 1 0 0 0 255 1\n3 0 1 2\n").VertexCount(), 3u);
  EXPECT_EQ(ReadOff("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n").TriangleCount(), 1u);
  EXPECT_EQ(ReadOff("STCNOFF\n3 0 0\n0 0 0 0 0 1 1 1 0 0 1\n1 0 0 0 0 1 1 1 0 0 1\n0 1 0 0 0 1 1 1 0 0 1\n").VertexCount(), 3u);
}

TEST(OffRead, BadInputNamesLineAndColumn) {
  const std::string name = "t.off";
  const auto off = MeshFormat::kOff;
  const std::string tri = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
  testing::ExpectErrorAtByte("", off, name, 0, "empty file");
  ExpectErrorAtLine("  \n# nothing\n", off, name, 3, "expected the OFF header keyword");
  ExpectErrorAtLine("PLY\n3 1 0\n", off, name, 1, "expected the OFF header keyword", 1);
  ExpectErrorAtLine("4OFF\n3 1 0\n", off, name, 1, "only 3-dimensional OFF");
  ExpectErrorAtLine("OFF BINARY\n", off, name, 1, "binary OFF is not supported", 5);
  ExpectErrorAtLine("OFF\nthree 1 0\n", off, name, 2, "expected the vertex count (an integer), found 'three'", 1);
  ExpectErrorAtLine("OFF\n3 1 0 7\n", off, name, 2, "unexpected '7' after the counts", 7);
  ExpectErrorAtLine("OFF\n-3 1 0\n", off, name, 2, "vertex count -3 is out of range");
  // Fewer elements than claimed, more than claimed.
  ExpectErrorAtLine("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n", off, name, 6, "file ends after 3 of the 4 vertices the counts on line 2 claim");
  ExpectErrorAtLine(tri, off, name, 6, "file ends after 0 of the 1 faces");
  ExpectErrorAtLine(tri + "3 0 1 2\n3 0 1 2\n", off, name, 7, "unexpected '3' after the 3 vertices and 1 faces", 1);
  // A header claiming 10^9 faces in a small file: no huge allocation, an error at the end.
  ExpectErrorAtLine("OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", off, name, 7, "file ends after 1 of the 1000000000 faces");
  // Values and indices.
  ExpectErrorAtLine("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", off, name, 4, "not a finite number", 3);
  ExpectErrorAtLine(tri + "3 0 1 3\n", off, name, 6, "vertex index 3 is out of range (the file has 3 vertices)", 7);
  ExpectErrorAtLine(tri + "3 0 -1 2\n", off, name, 6, "vertex index -1 is out of range", 5);
  ExpectErrorAtLine(tri + "2 0 1\n", off, name, 6, "face 0 has 2 corners, at least 3");
  ExpectErrorAtLine(tri + "4 0 1 2\n", off, name, 6, "face 0 ends after 3 of its 4 corners");
  ExpectErrorAtLine(tri + "3 0 1 2 1 1 1 1 1\n", off, name, 6, "at most 4 colour components");
  ExpectErrorAtLine(tri + "3000000000 0 1 2\n", off, name, 6, "more than the rest of the file holds");
  ExpectErrorAtLine("OFF\n3 1 0\n0 0 0 1\n", off, name, 3, "x y z only in plain OFF", 7);
  ExpectErrorAtLine("COFF\n3 1 0\n0 0 0 1\n", off, name, 3, "needs 3 numbers after x y z", 7);
  ExpectErrorAtLine("OFF\n3 1 0\n0 0 \xc3\x28\n", off, name, 3, "'\\xc3('", 5);
}

}  // namespace
}  // namespace gestalt
