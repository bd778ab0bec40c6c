// PLY: the three encodings, any scalar and list types, skipped properties and elements, and
// every kind of bad input.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <string>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

using testing::ExpectErrorAtByte;
using testing::ExpectErrorAtLine;

// Appends `v` in the given byte order.
template <typename T>
void Put(std::string& s, T v, bool big = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  if (big != (std::endian::native == std::endian::big)) std::reverse(b, b + sizeof b);
  s.append(b, sizeof b);
}

Mesh Read(const std::string& bytes) { return ReadMeshFromMemory(bytes, MeshFormat::kPly, "t.ply"); }

// A header for `nv` vertices with float x y z and `nf` faces with uchar/int lists.
std::string Header(const char* format, int nv, int nf) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(nv) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(nf) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

// The binary body of a unit right triangle (3 float vertices, 1 face).
std::string TriangleBody(bool big) {
  std::string s;
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float x : v) Put(s, x, big);
  Put<std::uint8_t>(s, 3);
  for (int i : {0, 1, 2}) Put<std::int32_t>(s, i, big);
  return s;
}

TEST(PlyRead, AllEncodingsGiveTheSameMesh) {
  const Mesh le = Read(Header("binary_little_endian", 3, 1) + TriangleBody(false));
  const Mesh be = Read(Header("binary_big_endian", 3, 1) + TriangleBody(true));
  const Mesh text = Read(Header("ascii", 3, 1) + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_TRUE(testing::SameMesh(le, be));
  EXPECT_TRUE(testing::SameMesh(le, text));
  EXPECT_EQ(le.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(le.triangles[0], (Triangle{0, 1, 2}));
}

TEST(PlyRead, AnyTypesAndSkippedPropertiesAndElements) {
  // Given integer coordinates of mixed types, properties before, between and after x y z
  // (a list among them), a face with extra properties, a "vertex_index" list of ushort/uint
  // and elements we do not use, when read big-endian, then only x y z and the corners count.
  std::string h =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment hello\r\nobj_info made by hand\r\n"
      "element material 2\r\nproperty uchar red\r\nproperty list uchar float weights\r\n"
      "element vertex 4\r\nproperty short x\r\nproperty uint8 confidence\r\nproperty int32 y\r\n"
      "property list ushort int16 tags\r\nproperty double z\r\nproperty float nx\r\n"
      "element face 1\r\nproperty int flags\r\nproperty list ushort uint vertex_index\r\nproperty list uchar float texcoord\r\n"
      "element edge 1\r\nproperty int v1\r\nproperty int v2\r\nend_header\r\n";
  std::string b;
  for (int m = 0; m < 2; ++m) {  // materials: red, 2 weights
    Put<std::uint8_t>(b, 255);
    Put<std::uint8_t>(b, 2);
    Put<float>(b, 0.5f, true);
    Put<float>(b, 0.25f, true);
  }
  const int xs[4][3] = {{0, 0, 0}, {-2, 0, 0}, {-2, 70000, 0}, {0, 70000, 0}};
  for (const auto& p : xs) {
    Put<std::int16_t>(b, static_cast<std::int16_t>(p[0]), true);
    Put<std::uint8_t>(b, 9);
    Put<std::int32_t>(b, p[1], true);
    Put<std::uint16_t>(b, 1, true);
    Put<std::int16_t>(b, 42, true);
    Put<double>(b, p[2] + 0.125, true);
    Put<float>(b, 1.0f, true);
  }
  Put<std::int32_t>(b, 7, true);
  Put<std::uint16_t>(b, 4, true);
  for (std::uint32_t i : {0u, 1u, 2u, 3u}) Put<std::uint32_t>(b, i, true);
  Put<std::uint8_t>(b, 2);
  Put<float>(b, 0.0f, true);
  Put<float>(b, 1.0f, true);
  Put<std::int32_t>(b, 0, true);
  Put<std::int32_t>(b, 1, true);
  const Mesh m = Read(h + b);
  ASSERT_EQ(m.VertexCount(), 4u);
  EXPECT_EQ(m.positions[2], Vec3(-2, 70000, 0.125));
  ASSERT_EQ(m.TriangleCount(), 2u);
  EXPECT_EQ(m.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(m.faceIds, (std::vector<std::uint32_t>{0, 0}));
  // The same in ASCII, one record per line.
  std::string a = h;
  a.replace(a.find("binary_big_endian"), 17, "ascii");
  a += "255 2 0.5 0.25\n255 2 0.5 0.25\n0 9 0 1 42 0.125 1\n-2 9 0 1 42 0.125 1\n-2 9 70000 1 42 0.125 1\n"
       "0 9 70000 1 42 0.125 1\n7 4 0 1 2 3 2 0 1\n0 1\n";
  EXPECT_TRUE(testing::SameMesh(m, Read(a)));
}

TEST(PlyRead, HeaderErrorsNameTheLine) {
  const std::string name = "t.ply";
  const auto ply = MeshFormat::kPly;
  const std::string ok = Header("ascii", 3, 1);
  auto replace = [](std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  ExpectErrorAtByte("", ply, name, 0, "empty file");
  ExpectErrorAtLine("solid x\n", ply, name, 1, "not a PLY file", 1);
  ExpectErrorAtLine(replace(ok, "ascii", "binary"), ply, name, 2, "expected ascii, binary_little_endian", 8);
  ExpectErrorAtLine(replace(ok, "1.0", "2.0"), ply, name, 2, "unsupported PLY version");
  ExpectErrorAtLine(replace(ok, "property float y", "property real y"), ply, name, 5, "expected a PLY type", 10);
  ExpectErrorAtLine(replace(ok, "property float y", "property float"), ply, name, 5, "expected a property name");
  ExpectErrorAtLine(replace(ok, "property float y", "property float y extra"), ply, name, 5, "unexpected 'extra'");
  ExpectErrorAtLine(replace(ok, "property float y", "property float x"), ply, name, 5, "a second property 'x'");
  ExpectErrorAtLine(replace(ok, "property float z", "property float w"), ply, name, 3, "no property 'z'");
  ExpectErrorAtLine(replace(ok, "property float z", "property list uchar float z"), ply, name, 3, "'z' is a list");
  ExpectErrorAtLine(replace(ok, "vertex_indices", "corners"), ply, name, 7, "no list property 'vertex_indices'");
  ExpectErrorAtLine(replace(ok, "uchar int vertex", "uchar float vertex"), ply, name, 7, "must have integer types");
  ExpectErrorAtLine(replace(ok, "list uchar", "list float"), ply, name, 8, "a list count must have an integer type");
  ExpectErrorAtLine(replace(ok, "element vertex 3", "element vertex -3"), ply, name, 3, "is negative", 16);
  ExpectErrorAtLine(replace(ok, "element vertex 3", "elephant vertex 3"), ply, name, 3, "expected a PLY header line", 1);
  ExpectErrorAtLine(replace(ok, "format ascii 1.0\n", "format ascii 1.0\nproperty float q\n"), ply, name, 3, "before any element");
  ExpectErrorAtLine(replace(ok, "end_header\n", "element foo 2\nend_header\n"), ply, name, 9, "element 'foo' has no properties");
  ExpectErrorAtLine(replace(ok, "end_header\n", ""), ply, name, 9, "no 'end_header' line");
  ExpectErrorAtLine(replace(ok, "end_header", "end_header x"), ply, name, 9, "after 'end_header'");
  // A header claiming 10^9 faces in a 1 kB file: refused at the element's line, before allocating.
  std::string huge = Header("binary_little_endian", 3, 1000000000) + TriangleBody(false);
  huge.resize(1024, '\0');
  ExpectErrorAtLine(huge, ply, name, 7, "element 'face' claims 1000000000 records of at least 13 bytes");
  ExpectErrorAtLine(Header("ascii", 1000000000, 1) + "0 0 0\n", ply, name, 3, "claims 1000000000 records");
}

TEST(PlyRead, BinaryBodyErrorsNameTheByteOffset) {
  const std::string name = "t.ply";
  const auto ply = MeshFormat::kPly;
  const std::string h = Header("binary_little_endian", 3, 1);
  const std::size_t body = h.size();
  const std::string good = h + TriangleBody(false);
  std::string quad = good;
  quad[body + 36] = 4;  // claims 4 corners, holds 3
  ExpectErrorAtByte(quad, ply, name, body + 36, "face 0 claims 4 corners (16 bytes), but only 12 bytes are left");
  ExpectErrorAtLine(good.substr(0, good.size() - 2), ply, name, 7, "'face' claims 1 records of at least 13 bytes, but only 47");
  ExpectErrorAtByte(good + "x", ply, name, body + 49, "1 bytes after the last element");
  std::string bad = good;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bad.data() + body + 16, &nan, 4);  // vertex 1, y
  ExpectErrorAtByte(bad, ply, name, body + 16, "'vertex' record 1: coordinate is NaN or Inf");
  bad = good;
  const std::int32_t three = 3, minus = -1;
  std::memcpy(bad.data() + body + 41, &three, 4);  // corner 1
  ExpectErrorAtByte(bad, ply, name, body + 41, "face 0: vertex index 3 is out of range (the file has 3 vertices)");
  std::memcpy(bad.data() + body + 41, &minus, 4);
  ExpectErrorAtByte(bad, ply, name, body + 41, "vertex index -1 is out of range");
  bad = good;
  bad[body + 36] = 2;
  ExpectErrorAtByte(bad, ply, name, body + 36, "face 0 has 2 corners");
  bad[body + 36] = static_cast<char>(200);
  ExpectErrorAtByte(bad, ply, name, body + 36, "face 0 claims 200 corners (800 bytes), but only 12 bytes are left");
  // A negative count of a skipped list.
  std::string neg = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                    "property list char int tags\nend_header\n";
  const std::size_t negBody = neg.size();
  neg += std::string(12, '\0') + "\xff";
  ExpectErrorAtByte(neg, ply, name, negBody + 12, "negative count -1");
}

TEST(PlyRead, AsciiBodyErrorsNameTheLine) {
  const std::string name = "t.ply";
  const auto ply = MeshFormat::kPly;
  const std::string h = Header("ascii", 3, 1);  // 9 header lines: the body starts on line 10
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 7\n", ply, name, 13, "unexpected '7' after the 1 properties of 'face' record 0", 9);
  ExpectErrorAtLine(h + "0 0 0\n1 0 0 5\n0 1 0\n3 0 1 2\n", ply, name, 11, "after the 3 properties of 'vertex' record 1", 7);
  ExpectErrorAtLine(h + "0.5 0 0\n1 0\n0 1 0\n3 0 1 2\n", ply, name, 11, "found end of line", 4);
  ExpectErrorAtLine(h + "0.000 0.000 0.000\n1.000 0.000 0.000\n", ply, name, 12,
                    "file ends after 2 of the 3 'vertex' records the header (line 3) declares");
  ExpectErrorAtLine(h + "0.000 0.000 0.000\n1 0 0\n0 1 0\n", ply, name, 13, "file ends after 0 of the 1 'face' records");
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", ply, name, 14, "after the last element", 1);
  ExpectErrorAtLine(h + "0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n", ply, name, 11, "property 'y' is 'inf', not a finite number", 3);
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", ply, name, 13, "vertex index 9 is out of range", 7);
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", ply, name, 13, "vertex index -1 is out of range", 5);
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", ply, name, 13, "expected a vertex index (an integer), found '1.5'", 5);
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", ply, name, 13, "list count -3 is negative", 1);
  ExpectErrorAtLine(h + "0 0 0\n1 \xe2\x82 0\n0 1 0\n3 0 1 2\n", ply, name, 11, "'\\xe2\\x82'", 3);
  ExpectErrorAtLine(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(3, '\0'), ply, name, 14, "after the last element", 1);
}

TEST(PlyRead, LongHeadersAndMissingEndHeader) {
  // Given a header of 20000 comment lines (larger than the first look-ahead), the body is found.
  std::string h = "ply\nformat binary_little_endian 1.0\n";
  for (int i = 0; i < 20000; ++i) h += "comment a long header line number " + std::to_string(i) + "\n";
  const std::string tail = Header("binary_little_endian", 3, 1).substr(std::string("ply\nformat binary_little_endian 1.0\n").size());
  const Mesh m = Read(h + tail + TriangleBody(false));
  EXPECT_EQ(m.TriangleCount(), 1u);
  // A file of more than 1 MiB without end_header is refused without reading it all.
  std::string junk = "ply\nformat ascii 1.0\n" + std::string(std::size_t{3} << 20, 'x');
  ExpectErrorAtByte(junk, MeshFormat::kPly, "j.ply", 0, "no 'end_header' line in the first 1 MiB");
}

}  // namespace
}  // namespace gestalt
