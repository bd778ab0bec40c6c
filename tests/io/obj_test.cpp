// OBJ: the statements we read, the ones we ignore, and every kind of bad input.
#include <gtest/gtest.h>

#include <string>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using testing::ExpectErrorAtLine;

Mesh ReadObj(const std::string& text) { return ReadMeshFromMemory(text, MeshFormat::kObj, "t.obj"); }

TEST(ObjRead, CornerFormsAndRelativeIndices) {
  // Given faces in the four corner forms and with negative (relative) indices,
  // when read, then they all refer to the same vertices.
  const Mesh m = ReadObj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
      "f 1 2 3\nf 1/1 2/1 3/1\nf 1//1 2//1 3//1\nf 1/1/1 2/1/1 3/1/1\nf -3 -2 -1\nf +1 2 -1\n");
  ASSERT_EQ(m.TriangleCount(), 6u);
  for (const Triangle& t : m.triangles) EXPECT_EQ(t, (Triangle{0, 1, 2}));
  EXPECT_TRUE(m.faceIds.empty());  // only triangles: no ids needed
}

TEST(ObjRead, ConvexPolygonsAreFanTriangulatedWithFaceIds) {
  // Convex polygons are fans from their first corner (concave ones: tests/io/polygon_test.cpp)
  const Mesh m = ReadObj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 -0.5 0\nf 1 2 5\nf 1 2 3 4\nf 5 2 3 4 1\n");
  ASSERT_EQ(m.TriangleCount(), 6u);
  EXPECT_EQ(m.triangles[1], (Triangle{0, 1, 2}));
  EXPECT_EQ(m.triangles[2], (Triangle{0, 2, 3}));
  EXPECT_EQ(m.triangles[5], (Triangle{4, 3, 0}));
  EXPECT_EQ(m.faceIds, (std::vector<std::uint32_t>{0, 1, 1, 2, 2, 2}));
}

TEST(ObjRead, IgnoresWhatIsNotGeometry) {
  // Comments, groups, materials, smoothing, texture and normal data, lines, points, curves,
  // unknown statements, a BOM, CRLF, blank lines, trailing comments, weights and colours.
  const Mesh m = ReadObj(
      "\xEF\xBB\xBF# exported\r\nmtllib a.mtl\r\no thing\r\ng group one\r\nusemtl red\r\ns off\r\n\r\n"
      "v 1 2 3 1.0\r\nv 4 5 6 0.5 0.5 0.5\r\nv\t7\t8\t9 # trailing comment\r\nvt 0.5 0.5\nvn 0 0 1\nvp 0.1\n"
      "l 1 2\np 1\ncstype bspline\nmy_extension 1 2 3\n   \n# Créé en Latin-1: \xe9\n"
      "f 1 2 3 # done\n");
  ASSERT_EQ(m.VertexCount(), 3u);
  EXPECT_EQ(m.positions[2], Vec3(7, 8, 9));
  EXPECT_EQ(m.TriangleCount(), 1u);
  EXPECT_TRUE(ReadObj("# only a comment\n").positions.empty());
}

TEST(ObjRead, BadInputNamesLineAndColumn) {
  const std::string name = "t.obj";
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const auto obj = MeshFormat::kObj;
  testing::ExpectErrorAtByte("", obj, name, 0, "empty file");
  ExpectErrorAtLine("v 0 0 nan\n", obj, name, 1, "not a finite number", 7);
  ExpectErrorAtLine("v 0 -inf 0\n", obj, name, 1, "not a finite number", 5);
  ExpectErrorAtLine("v 1e400 0 0\n", obj, name, 1, "out of range", 3);
  ExpectErrorAtLine(v3 + "f 1 2 4\n", obj, name, 4, "vertex index 4 is out of range (3 vertices defined above", 7);
  ExpectErrorAtLine(v3 + "\n\n# c\nf 1 2 5\n", obj, name, 7, "vertex index 5 is out of range", 7);
  ExpectErrorAtLine(v3 + "f 0 1 2\n", obj, name, 4, "vertex index 0 (OBJ indices start at 1)", 3);
  ExpectErrorAtLine(v3 + "f -4 1 2\n", obj, name, 4, "vertex index -4 is out of range", 3);
  ExpectErrorAtLine(v3 + "f 99999999999999999999 1 2\n", obj, name, 4, "out of range", 3);
  ExpectErrorAtLine(v3 + "f 1 2\n", obj, name, 4, "at least 3 vertices, found 2");
  ExpectErrorAtLine(v3 + "f 1/2/3/4 2 3\n", obj, name, 4, "malformed face corner '1/2/3/4'", 3);
  ExpectErrorAtLine(v3 + "f 1// 2 3\n", obj, name, 4, "expected a normal index", 6);
  ExpectErrorAtLine(v3 + "f 1.0 2 3\n", obj, name, 4, "malformed face corner", 3);
  ExpectErrorAtLine(v3 + "f 1 2 3 junk\n", obj, name, 4, "expected a vertex index (an integer), found 'junk'", 9);
  ExpectErrorAtLine(v3 + "f 1 2 \x01\n", obj, name, 4, "found '\\x01'", 7);
  ExpectErrorAtLine("v 1 2 3 4 5\n", obj, name, 1, "found 5 numbers", 9);
  ExpectErrorAtLine("v 1 2 3 4 5 6 7\n", obj, name, 1, "found 7 numbers");
  ExpectErrorAtLine("v 1 x 3\n", obj, name, 1, "expected the vertex's y (a number), found 'x'", 5);
  ExpectErrorAtLine("v 1 2\n", obj, name, 1, "found end of line", 6);
  ExpectErrorAtLine("v 1 2 3\nv 1 2", obj, name, 2, "found end of file");
  ExpectErrorAtLine("v 1 2 3\n\xff\xfe junk\n", obj, name, 2, "expected an OBJ statement", 1);
  ExpectErrorAtLine(std::string("\0\x01\x02\x03binary", 10), obj, name, 1, "expected an OBJ statement", 1);
  ExpectErrorAtLine("v 1 2 3\n9 9 9\n", obj, name, 2, "'v' or 'f', found '9'", 1);
}

}  // namespace
}  // namespace gestalt
