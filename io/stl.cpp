// STL, binary and ASCII. STL is a triangle soup: exactly equal positions are welded while
// reading (PositionWelder), so the soup is never held and a closed STL reads as a closed
// mesh. Facet normals are ignored on read and written as the computed unit normals. Triangles
// whose corners weld together are kept (the mesh stays faithful; validation reports them).
//
// Binary STL stores float32: doubles are rounded to the nearest float on write, so a binary
// round trip is exact only for float-representable coordinates. ASCII STL is written with the
// shortest decimal of each double, so its round trip is exact.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "io/internal/endian.h"
#include "io/internal/mesh_formats.h"
#include "io/internal/number_text.h"
#include "io/internal/text_scanner.h"
#include "kernel/core/error.h"
#include "kernel/mesh/weld.h"

namespace gestalt::internal {
namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPreambleBytes = 84;  // header + uint32 triangle count
constexpr std::size_t kRecordBytes = 50;    // normal, 3 corners (12 float32), uint16 attribute
constexpr char kBinaryHeader[] = "binary STL written by gestalt";

bool EqualsNoCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return (x | 0x20) == (y | 0x20);  // enough for ASCII letters
         });
}

// ASCII when the file starts with "solid", its size does not fit the binary layout
// (84 + 50 n bytes) and its first kilobyte has no control bytes (binary records are full of
// zero bytes); binary otherwise, so a binary file whose header starts with "solid" is binary.
bool IsAsciiStl(ByteStream& in) {
  const std::string_view head = in.Peek(1024);
  std::size_t i = 0;
  while (i < head.size() && (IsBlank(head[i]) || head[i] == '\n')) ++i;
  if (head.size() - i < 5 || !EqualsNoCase(head.substr(i, 5), "solid")) return false;
  if (head.size() > i + 5 && !IsBlank(head[i + 5]) && head[i + 5] != '\n') return false;
  if (in.Size() >= kPreambleBytes) {
    const std::uint64_t n = LoadLittle<std::uint32_t>(head.data() + kHeaderBytes);
    if (kPreambleBytes + kRecordBytes * n == in.Size()) return false;
  }
  return std::none_of(head.begin(), head.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 0x09 || (u > 0x0d && u < 0x20);
  });
}

Mesh ReadBinaryStl(ByteStream& in) {
  const char* head = in.Need(kPreambleBytes, "the 84-byte binary STL header");
  const std::uint32_t n = LoadLittle<std::uint32_t>(head + kHeaderBytes);
  const std::uint64_t expected = kPreambleBytes + kRecordBytes * std::uint64_t{n};
  if (expected > in.Size()) {
    in.FailAt(kHeaderBytes, "binary STL header claims " + std::to_string(n) + " triangles (" + std::to_string(expected) +
                                " bytes), but the file has " + std::to_string(in.Size()) + " bytes");
  }
  if (expected < in.Size()) {
    in.FailAt(expected, std::to_string(in.Size() - expected) + " bytes after the " + std::to_string(n) +
                            " triangles the binary STL header claims");
  }
  in.Advance(kPreambleBytes);
  Mesh mesh;
  mesh.triangles.reserve(n);
  PositionWelder welder(n / 2 + 4);  // a closed mesh has about half as many vertices as triangles
  // In batches: decode and hash the corners of kBatch records, prefetch their table slots,
  // then weld them (the cache misses of the batch overlap instead of adding up).
  constexpr std::uint32_t kBatch = 32;
  Vec3 corners[3 * kBatch];
  std::uint64_t hashes[3 * kBatch];
  for (std::uint32_t f0 = 0; f0 < n; f0 += kBatch) {
    const std::uint32_t count = std::min(kBatch, n - f0);
    const char* records = in.Need(count * kRecordBytes, "a triangle record");
    if (welder.Size() > kMaxVertices - 3 * kBatch) in.FailAt(in.Offset(), "more than 2^32-1 distinct vertices");
    for (std::uint32_t i = 0; i < 3 * count; ++i) {
      const char* r = records + (i / 3) * kRecordBytes + 12 + (i % 3) * 12;  // skip the normal
      std::uint32_t bits[3];
      for (int c = 0; c < 3; ++c) {
        bits[c] = LoadLittle<std::uint32_t>(r + 4 * c);
        if ((bits[c] & 0x7f800000u) == 0x7f800000u) {
          in.FailAt(in.Offset() + static_cast<std::uint64_t>(r - records) + 4 * c,
                    "triangle " + std::to_string(f0 + i / 3) + " has a NaN or Inf coordinate");
        }
      }
      corners[i] = Vec3(std::bit_cast<float>(bits[0]), std::bit_cast<float>(bits[1]), std::bit_cast<float>(bits[2]));
      hashes[i] = PositionWelder::Hash(corners[i]);
      welder.Prefetch(hashes[i]);
    }
    for (std::uint32_t i = 0; i < 3 * count; i += 3) {
      mesh.triangles.push_back({welder.Insert(corners[i], hashes[i]), welder.Insert(corners[i + 1], hashes[i + 1]),
                                welder.Insert(corners[i + 2], hashes[i + 2])});
    }
    in.Advance(count * kRecordBytes);
  }
  mesh.positions = welder.TakePositions();
  return mesh;
}

// The next token (across lines) must be `keyword` (any letter case).
void Expect(TextScanner& s, std::string_view keyword, const char* context) {
  s.SkipWhitespace();
  const char* at = s.Position();
  if (!EqualsNoCase(s.Token(), keyword)) {
    s.FailAt(at, "expected '" + std::string(keyword) + "' " + context + ", found " + s.Describe(at));
  }
}

double NextNumber(TextScanner& s, const char* what, bool finite) {
  s.SkipWhitespace();
  return finite ? s.Coordinate(what) : s.Number(what);
}

Mesh ReadAsciiStl(ByteStream& in) {
  const std::string_view text = in.ReadRest();
  TextScanner s(text, in.Name());
  Mesh mesh;
  mesh.triangles.reserve(text.size() / 256);  // a guess (typical facets are 200-300 bytes)
  PositionWelder welder(text.size() / 512);
  bool anySolid = false;
  for (;;) {
    s.SkipWhitespace();
    if (s.AtEnd() && anySolid) break;
    Expect(s, "solid", anySolid ? "or end of file after 'endsolid'" : "at the start of an ASCII STL file");
    anySolid = true;
    s.SkipLine();  // the solid's name
    for (;;) {
      s.SkipWhitespace();
      const char* at = s.Position();
      const std::string_view word = s.Token();
      if (EqualsNoCase(word, "endsolid")) {
        s.SkipLine();
        break;
      }
      if (!EqualsNoCase(word, "facet")) s.FailAt(at, "expected 'facet' or 'endsolid', found " + s.Describe(at));
      Expect(s, "normal", "after 'facet'");
      for (int c = 0; c < 3; ++c) NextNumber(s, "a normal component", false);  // ignored, may be nan
      Expect(s, "outer", "after the facet normal");
      Expect(s, "loop", "after 'outer'");
      Triangle t;
      for (int k = 0; k < 3; ++k) {
        Expect(s, "vertex", k == 0 ? "after 'outer loop'" : "(a facet has 3 vertices)");
        const double x = NextNumber(s, "a vertex coordinate", true);
        const double y = NextNumber(s, "a vertex coordinate", true);
        const double z = NextNumber(s, "a vertex coordinate", true);
        if (welder.Size() >= kMaxVertices) s.Fail("more than 2^32-1 distinct vertices");
        t[k] = welder.Insert(Vec3(x, y, z));
      }
      Expect(s, "endloop", "after the 3 vertices of a facet");
      Expect(s, "endfacet", "after 'endloop'");
      mesh.triangles.push_back(t);
    }
  }
  mesh.positions = welder.TakePositions();
  return mesh;
}

// The unit normal of triangle `t` ((0,0,0) for a degenerate one).
Vec3 UnitNormal(const Mesh& mesh, const Triangle& t) {
  const Vec3& a = mesh.positions[t[0]];
  const Vec3 n = (mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a);
  const double len = n.norm();
  return len > 0.0 && std::isfinite(len) ? Vec3(n / len) : Vec3::Zero();
}

char* StoreFloats(char* p, const Vec3& v) {
  p = StoreLittle(p, static_cast<float>(v.x()));
  p = StoreLittle(p, static_cast<float>(v.y()));
  return StoreLittle(p, static_cast<float>(v.z()));
}

void WriteBinaryStl(const Mesh& mesh, ByteSink& out) {
  const std::size_t n = mesh.triangles.size();
  out.SizeHint(kPreambleBytes + kRecordBytes * n);
  char* p = out.Reserve(kPreambleBytes);
  std::fill(p, p + kHeaderBytes, ' ');
  std::copy(kBinaryHeader, kBinaryHeader + sizeof kBinaryHeader - 1, p);
  p = StoreLittle(p + kHeaderBytes, static_cast<std::uint32_t>(n));
  out.Commit(p);
  constexpr std::size_t kBatch = 4096;
  for (std::size_t f0 = 0; f0 < n; f0 += kBatch) {
    const std::size_t f1 = std::min(n, f0 + kBatch);
    p = out.Reserve(kRecordBytes * (f1 - f0));
    for (std::size_t f = f0; f < f1; ++f) {
      const Triangle& t = mesh.triangles[f];
      p = StoreFloats(p, UnitNormal(mesh, t));
      for (std::uint32_t v : t) p = StoreFloats(p, mesh.positions[v]);
      p = StoreLittle(p, std::uint16_t{0});
    }
    out.Commit(p);
  }
}

void WriteAsciiStl(const Mesh& mesh, ByteSink& out) {
  out.Append("solid gestalt\n");
  for (const Triangle& t : mesh.triangles) {
    char* p = out.Reserve(4 * (3 * kMaxDoubleChars + 16) + 64);
    auto put = [&p](std::string_view s) { p = std::copy(s.begin(), s.end(), p); };
    put("facet normal ");
    p = WriteTriple(p, UnitNormal(mesh, t));
    put("\n outer loop\n");
    for (std::uint32_t v : t) {
      put("  vertex ");
      p = WriteTriple(p, mesh.positions[v]);
      *p++ = '\n';
    }
    put(" endloop\nendfacet\n");
    out.Commit(p);
  }
  out.Append("endsolid gestalt\n");
}

}  // namespace

Mesh ReadStl(ByteStream& in) { return IsAsciiStl(in) ? ReadAsciiStl(in) : ReadBinaryStl(in); }

void CheckStlWritable(const Mesh& mesh, bool binary) {
  if (mesh.triangles.size() > UINT32_MAX) {
    throw InvalidInput("WriteMesh: STL holds at most 2^32-1 triangles, the mesh has " + std::to_string(mesh.triangles.size()));
  }
  if (binary) CheckFloat32Range(mesh, "binary STL (write ASCII STL instead)");
}

void WriteStl(const Mesh& mesh, bool binary, ByteSink& out) {
  if (binary) {
    WriteBinaryStl(mesh, out);
  } else {
    WriteAsciiStl(mesh, out);
  }
}

}  // namespace gestalt::internal
