// Wavefront OBJ: "v x y z" and "f" statements. Face corners may be v, v/vt, v//vn or v/vt/vn,
// with 1-based or negative (relative) indices; a face may refer only to vertices defined above
// it, as every writer does. Polygons are fan-triangulated (faceIds name the polygon). The
// statements vt, vn, vp, g, o, s, usemtl, mtllib, l, p and any other well-formed statement
// (a keyword of letters, digits and '_') are ignored, as users expect; "v" may carry a weight
// w (ignored) or a colour r g b (ignored). Anything else is a ParseError at its line and column.
#include <string>
#include <vector>

#include "io/internal/mesh_formats.h"
#include "io/internal/text_lines.h"
#include "io/internal/text_scanner.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

bool IsKeyword(std::string_view word) {
  if (word.empty()) return false;
  for (std::size_t i = 0; i < word.size(); ++i) {
    const char c = word[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
    if (!letter && !(i > 0 && c >= '0' && c <= '9')) return false;
  }
  return true;
}

// Counts the lines that start with "v " and "f " (to reserve once; a fast memchr pass).
void CountStatements(std::string_view text, std::size_t& vertices, std::size_t& faces) {
  vertices = faces = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && IsBlank(text[i])) ++i;
    if (i + 1 < text.size() && IsBlank(text[i + 1])) {
      vertices += text[i] == 'v';
      faces += text[i] == 'f';
    }
    const std::size_t nl = text.find('\n', i);
    if (nl == std::string_view::npos) break;
    i = nl + 1;
  }
}

void ReadVertex(TextScanner& s, Mesh& mesh) {
  const double x = s.Coordinate("the vertex's x");
  const double y = s.Coordinate("the vertex's y");
  const double z = s.Coordinate("the vertex's z");
  int extra = 0;
  const char* extraAt = nullptr;
  while (!s.AtLineEnd('#')) {
    if (extra == 0) extraAt = s.Position();
    s.Coordinate(extra == 0 ? "the vertex's weight w or red" : "the vertex's colour");
    ++extra;
  }
  if (extra != 0 && extra != 1 && extra != 3) {
    s.FailAt(extraAt, "a vertex has x y z, then a weight w or a colour r g b; found " + std::to_string(3 + extra) + " numbers");
  }
  if (mesh.positions.size() >= kMaxVertices) s.Fail("more than 2^32-1 vertices");
  mesh.positions.emplace_back(x, y, z);
  s.SkipLine();
}

void ReadFace(TextScanner& s, Mesh& mesh, std::vector<std::uint32_t>& corners, PolygonCollector& polygons) {
  corners.clear();
  const char* face = s.Position();
  const auto count = static_cast<std::int64_t>(mesh.positions.size());
  while (!s.AtLineEnd('#')) {
    const char* at = s.Position();
    const std::int64_t v = s.IntegerPrefix("a vertex index");
    if (s.Consume('/')) {
      if (s.Consume('/')) {
        s.IntegerPrefix("a normal index");
      } else {
        s.IntegerPrefix("a texture index");
        if (s.Consume('/')) s.IntegerPrefix("a normal index");
      }
    }
    if (!s.AtDelimiter(s.Position())) {
      s.FailAt(at, "malformed face corner " + s.Describe(at) + " (expected v, v/vt, v//vn or v/vt/vn)");
    }
    std::int64_t index = v > 0 ? v - 1 : count + v;
    if (v == 0) s.FailAt(at, "vertex index 0 (OBJ indices start at 1)");
    if (index < 0 || index >= count) {
      s.FailAt(at, "vertex index " + std::to_string(v) + " is out of range (" + std::to_string(count) +
                       " vertices defined above this face)");
    }
    corners.push_back(static_cast<std::uint32_t>(index));
  }
  if (corners.size() < 3) s.Fail("a face needs at least 3 vertices, found " + std::to_string(corners.size()));
  polygons.Add(corners.data(), corners.size(), reinterpret_cast<std::uintptr_t>(face));
  s.SkipLine();
}

}  // namespace

Mesh ReadObj(ByteStream& in) {
  const std::string_view text = in.ReadRest();
  TextScanner s(text, in.Name());
  s.SkipBom();
  Mesh mesh;
  std::size_t vertices = 0, faces = 0;
  CountStatements(text, vertices, faces);
  mesh.positions.reserve(vertices);
  mesh.triangles.reserve(faces);
  PolygonCollector polygons(mesh);
  std::vector<std::uint32_t> corners;
  for (;;) {
    s.SkipBlanks();
    if (s.AtEnd()) break;
    const char c = s.Peek();
    if (c == '\n' || c == '#') {
      s.SkipLine();
      continue;
    }
    const char* at = s.Position();
    const std::string_view word = s.Token();
    if (word == "v") {
      ReadVertex(s, mesh);
    } else if (word == "f") {
      ReadFace(s, mesh, corners, polygons);
    } else if (IsKeyword(word)) {
      s.SkipLine();  // vt, vn, g, o, s, usemtl, mtllib, l, p, ...: not geometry we keep
    } else {
      s.FailAt(at, "expected an OBJ statement such as 'v' or 'f', found " + s.Describe(at));
    }
  }
  polygons.Finish([&](std::uint64_t where, const std::string& m) { s.FailAt(reinterpret_cast<const char*>(where), m); });
  return mesh;
}

void WriteObj(const Mesh& mesh, ByteSink& out) {
  out.Append("# written by gestalt: " + std::to_string(mesh.positions.size()) + " vertices, " +
             std::to_string(mesh.triangles.size()) + " triangles\n");
  WriteVertexLines(mesh, "v ", out);
  WriteTriangleLines(mesh, "f", 1, out);
}

}  // namespace gestalt::internal
