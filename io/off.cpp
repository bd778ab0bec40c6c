// OFF (Geomview Object File Format), text only. The header keyword is [ST][C][N]OFF: ST adds
// 2 texture coordinates to each vertex line, C a colour (3 or 4 numbers), N a normal (3); they
// are read and ignored. The counts "#vertices #faces [#edges]" follow, on the header line or
// the next; then one vertex per line and one face per line ("n i0 ... i(n-1)" with 0-based
// indices and an optional colour of up to 4 numbers, ignored). '#' starts a comment. Polygons
// are fan-triangulated (faceIds name the polygon). Binary OFF and other dimensions (4OFF,
// nOFF) are refused with a ParseError.
#include <algorithm>
#include <string>
#include <vector>

#include "io/internal/mesh_formats.h"
#include "io/internal/text_lines.h"
#include "io/internal/text_scanner.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

constexpr char kComment = '#';

struct OffHeader {
  int minExtras = 0;  // numbers after x y z on a vertex line
  int maxExtras = 0;
};

OffHeader ReadHeaderKeyword(TextScanner& s) {
  const char* at = s.Position();
  std::string_view word = s.Token();
  OffHeader h;
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF") {
    s.FailAt(at, "expected the OFF header keyword ([ST][C][N]OFF), found " + s.Describe(at));
  }
  word.remove_suffix(3);
  if (word.starts_with("ST")) {
    h.minExtras += 2;
    h.maxExtras += 2;
    word.remove_prefix(2);
  }
  if (word.starts_with("C")) {
    h.minExtras += 3;
    h.maxExtras += 4;
    word.remove_prefix(1);
  }
  if (word.starts_with("N")) {
    h.minExtras += 3;
    h.maxExtras += 3;
    word.remove_prefix(1);
  }
  if (word == "4" || word == "n" || word == "4n") s.FailAt(at, "only 3-dimensional OFF is supported, found " + s.Describe(at));
  if (!word.empty()) s.FailAt(at, "expected the OFF header keyword ([ST][C][N]OFF), found " + s.Describe(at));
  return h;
}

std::uint64_t Left(std::string_view text, const TextScanner& s) {
  return static_cast<std::uint64_t>(text.data() + text.size() - s.Position());
}

void ReadVertexLine(TextScanner& s, const OffHeader& h, Mesh& mesh) {
  const double x = s.Coordinate("the vertex's x");
  const double y = s.Coordinate("the vertex's y");
  const double z = s.Coordinate("the vertex's z");
  int extras = 0;
  const char* extraAt = s.Here();
  while (!s.AtLineEnd(kComment)) {
    if (extras == h.maxExtras) {
      s.Fail("unexpected " + s.Describe(s.Position()) + " after vertex " + std::to_string(mesh.positions.size()) +
             (h.maxExtras == 0 ? " (x y z only in plain OFF)" : ""));
    }
    s.Number("a vertex attribute");
    ++extras;
  }
  if (extras < h.minExtras) {
    s.FailAt(extraAt, "vertex " + std::to_string(mesh.positions.size()) + " needs " + std::to_string(h.minExtras) +
                          " numbers after x y z (the header keyword says so), found " + std::to_string(extras));
  }
  mesh.positions.emplace_back(x, y, z);
  s.SkipLine();
}

void ReadFaceLine(TextScanner& s, std::uint64_t face, std::int64_t vertexCount, std::uint64_t left,
                  std::vector<std::uint32_t>& corners, PolygonCollector& polygons) {
  const char* at = s.Position();
  const std::int64_t n = s.Integer("the corner count of a face");
  if (n < 3) s.FailAt(at, "face " + std::to_string(face) + " has " + std::to_string(n) + " corners, at least 3 are needed");
  if (static_cast<std::uint64_t>(n) > left / 2) {
    s.FailAt(at, "face " + std::to_string(face) + " claims " + std::to_string(n) + " corners, more than the rest of the file holds");
  }
  corners.clear();
  for (std::int64_t k = 0; k < n; ++k) {
    if (s.AtLineEnd(kComment)) {
      s.Fail("face " + std::to_string(face) + " ends after " + std::to_string(k) + " of its " + std::to_string(n) + " corners");
    }
    const char* indexAt = s.Position();
    const std::int64_t v = s.Integer("a vertex index");
    if (v < 0 || v >= vertexCount) {
      s.FailAt(indexAt, "vertex index " + std::to_string(v) + " is out of range (the file has " + std::to_string(vertexCount) +
                            " vertices)");
    }
    corners.push_back(static_cast<std::uint32_t>(v));
  }
  for (int c = 0; !s.AtLineEnd(kComment); ++c) {
    if (c == 4) s.Fail("unexpected " + s.Describe(s.Position()) + " after face " + std::to_string(face) + " (at most 4 colour components)");
    s.Number("a face colour component");
  }
  polygons.Add(corners.data(), corners.size(), reinterpret_cast<std::uintptr_t>(at));
  s.SkipLine();
}

}  // namespace

Mesh ReadOff(ByteStream& in) {
  const std::string_view text = in.ReadRest();
  TextScanner s(text, in.Name());
  s.SkipBom();
  s.SkipWhitespace(kComment);
  const OffHeader h = ReadHeaderKeyword(s);
  if (s.AtLineEnd(kComment)) {
    s.SkipWhitespace(kComment);
  } else if (s.Peek() == 'B') {
    const char* at = s.Position();
    if (s.Token() == "BINARY") s.FailAt(at, "binary OFF is not supported");
    s.FailAt(at, "expected the vertex count after the header keyword, found " + s.Describe(at));
  }
  const std::uint64_t countsLine = s.Line();
  const char* countAt = s.Here();
  const std::int64_t nv = s.Integer("the vertex count");
  const std::int64_t nf = s.Integer("the face count");
  if (!s.AtLineEnd(kComment)) s.Integer("the edge count");
  s.EndLine("the counts (vertices faces edges)", kComment);
  if (nv < 0 || static_cast<std::uint64_t>(nv) > kMaxVertices) {
    s.FailAt(countAt, "vertex count " + std::to_string(nv) + " is out of range (0 to 2^32-1)");
  }
  if (nf < 0) s.FailAt(countAt, "face count " + std::to_string(nf) + " is negative");
  // Never trust a count: reserve only what the rest of the file can hold ("0 0 0\n" per vertex).
  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(nv, Left(text, s) / 6)));
  mesh.triangles.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(nf, Left(text, s) / 8)));
  const std::string claim = " the counts on line " + std::to_string(countsLine) + " claim";
  for (std::int64_t i = 0; i < nv; ++i) {
    s.SkipWhitespace(kComment);
    if (s.AtEnd()) s.Fail("file ends after " + std::to_string(i) + " of the " + std::to_string(nv) + " vertices" + claim);
    ReadVertexLine(s, h, mesh);
  }
  PolygonCollector polygons(mesh);
  std::vector<std::uint32_t> corners;
  for (std::int64_t f = 0; f < nf; ++f) {
    s.SkipWhitespace(kComment);
    if (s.AtEnd()) s.Fail("file ends after " + std::to_string(f) + " of the " + std::to_string(nf) + " faces" + claim);
    ReadFaceLine(s, static_cast<std::uint64_t>(f), nv, Left(text, s), corners, polygons);
  }
  s.SkipWhitespace(kComment);
  if (!s.AtEnd()) {
    s.Fail("unexpected " + s.Describe(s.Position()) + " after the " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
           " faces" + claim);
  }
  polygons.Finish([&](std::uint64_t where, const std::string& m) { s.FailAt(reinterpret_cast<const char*>(where), m); });
  return mesh;
}

void WriteOff(const Mesh& mesh, ByteSink& out) {
  out.Append("OFF\n" + std::to_string(mesh.positions.size()) + " " + std::to_string(mesh.triangles.size()) + " 0\n");
  WriteVertexLines(mesh, "", out);
  WriteTriangleLines(mesh, "3", 0, out);
}

}  // namespace gestalt::internal
