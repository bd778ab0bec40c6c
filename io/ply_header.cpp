// The PLY header: "ply", "format <ascii|binary_little_endian|binary_big_endian> 1.0",
// "comment"/"obj_info" lines, "element <name> <count>", "property <type> <name>",
// "property list <count type> <item type> <name>", "end_header".
#include <algorithm>
#include <string>

#include "io/internal/mesh_formats.h"
#include "io/internal/ply_header.h"
#include "io/internal/text_scanner.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;

bool ParseType(std::string_view word, PlyType& type) {
  struct Name {
    std::string_view name;
    PlyType type;
  };
  static constexpr Name kNames[] = {
      {"char", PlyType::kInt8},     {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},   {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16}, {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},   {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32}, {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const Name& n : kNames) {
    if (n.name == word) {
      type = n.type;
      return true;
    }
  }
  return false;
}

PlyType ReadType(TextScanner& s) {
  const char* at = s.Here();
  PlyType type;
  if (!ParseType(s.Token(), type)) s.FailAt(at, "expected a PLY type (char, uchar, short, ushort, int, uint, float, double), found " + s.Describe(at));
  return type;
}

std::string ReadName(TextScanner& s, const char* what) {
  const char* at = s.Here();
  const std::string_view name = s.Token();
  if (name.empty()) s.FailAt(at, std::string("expected ") + what + ", found " + s.Describe(at));
  return std::string(name);
}

// Where "end_header" ends in `head`, or npos.
std::size_t FindEndHeader(std::string_view head) {
  for (std::size_t at = head.find("end_header"); at != std::string_view::npos; at = head.find("end_header", at + 1)) {
    if (at > 0 && head[at - 1] == '\n') return at;
  }
  return std::string_view::npos;
}

[[noreturn]] void FailAtLine(const std::string& file, std::uint64_t line, const std::string& message) {
  FileLocation where;
  where.file = file;
  where.line = line;
  throw ParseError(where, message);
}

// Checks what the element needs of a property and sets its role; errors at the element's line.
void AssignRoles(const std::string& file, PlyElement& e) {
  auto find = [&e](std::string_view name) -> PlyProperty* {
    for (PlyProperty& p : e.properties) {
      if (p.name == name) return &p;
    }
    return nullptr;
  };
  if (e.isVertex) {
    const PlyRole roles[] = {PlyRole::kX, PlyRole::kY, PlyRole::kZ};
    const char* names[] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) {
      PlyProperty* p = find(names[c]);
      if (p == nullptr) FailAtLine(file, e.line, std::string("the vertex element has no property '") + names[c] + "'");
      if (p->isList) FailAtLine(file, e.line, std::string("vertex property '") + names[c] + "' is a list, expected a scalar");
      p->role = roles[c];
    }
  }
  if (e.isFace) {
    PlyProperty* p = find("vertex_indices");
    if (p == nullptr) p = find("vertex_index");
    if (p == nullptr) FailAtLine(file, e.line, "the face element has no list property 'vertex_indices' (or 'vertex_index')");
    if (!p->isList) FailAtLine(file, e.line, "face property '" + p->name + "' is a scalar, expected a list");
    if (PlyIsFloat(p->type) || PlyIsFloat(p->countType)) FailAtLine(file, e.line, "face property '" + p->name + "' must have integer types");
    p->role = PlyRole::kCorners;
  }
  bool fixed = true;
  for (const PlyProperty& p : e.properties) {
    fixed = fixed && !p.isList;
    e.fixedBytes += p.isList ? 0 : PlySize(p.type);
  }
  if (!fixed) e.fixedBytes = 0;
}

// Fewest bytes a record of `e` can take in the body.
std::uint64_t MinRecordBytes(const PlyElement& e, bool binary) {
  std::uint64_t bytes = 0;
  for (const PlyProperty& p : e.properties) {
    const std::uint64_t items = p.role == PlyRole::kCorners ? 3 : 0;  // a face has at least 3 corners
    if (binary) {
      bytes += p.isList ? PlySize(p.countType) + items * PlySize(p.type) : PlySize(p.type);
    } else {
      bytes += 2 * (1 + items);  // "0 " per value
    }
  }
  return bytes;
}

}  // namespace

PlyHeader ReadPlyHeader(ByteStream& in) {
  std::string_view head;
  for (std::size_t want = 4096;; want *= 2) {
    head = in.Peek(want);
    const std::size_t end = FindEndHeader(head);
    if (end != std::string_view::npos) break;  // parse up to it (and a little beyond)
    if (head.size() < want) break;             // the whole file: the parser reports what is missing
    if (want >= kMaxHeaderBytes) in.FailAt(0, "no 'end_header' line in the first 1 MiB: not a PLY header");
  }
  TextScanner s(head, in.Name());
  PlyHeader h;
  {
    const char* at = s.Position();
    if (s.Token() != "ply") s.FailAt(at, "not a PLY file: expected 'ply' on the first line, found " + s.Describe(at));
    s.EndLine("'ply'");
  }
  bool haveFormat = false;
  for (;;) {
    s.SkipWhitespace();
    if (s.AtEnd()) s.Fail("file ends inside the PLY header (no 'end_header' line)");
    const char* at = s.Position();
    const std::string_view word = s.Token();
    if (word == "comment" || word == "obj_info") {
      s.SkipLine();
    } else if (word == "format") {
      if (haveFormat) s.FailAt(at, "a second 'format' line");
      const char* formatAt = s.Here();
      const std::string_view format = s.Token();
      if (format == "ascii") {
        h.format = PlyFormat::kAscii;
      } else if (format == "binary_little_endian") {
        h.format = PlyFormat::kBinaryLittleEndian;
      } else if (format == "binary_big_endian") {
        h.format = PlyFormat::kBinaryBigEndian;
      } else {
        s.FailAt(formatAt, "expected ascii, binary_little_endian or binary_big_endian, found " + s.Describe(formatAt));
      }
      const char* versionAt = s.Here();
      if (s.Number("the format version") != 1.0) s.FailAt(versionAt, "unsupported PLY version " + s.Describe(versionAt) + " (1.0 is known)");
      s.EndLine("the format line");
      haveFormat = true;
    } else if (word == "element") {
      PlyElement e;
      e.line = s.Line();
      e.name = ReadName(s, "an element name");
      const char* countAt = s.Here();
      const std::int64_t count = s.Integer("the element count");
      if (count < 0) s.FailAt(countAt, "element count " + std::to_string(count) + " is negative");
      e.count = static_cast<std::uint64_t>(count);
      s.EndLine("the element count");
      for (const PlyElement& other : h.elements) {
        if (other.name == e.name) s.FailAt(at, "a second element '" + e.name + "'");
      }
      e.isVertex = e.name == "vertex";
      e.isFace = e.name == "face";
      h.elements.push_back(std::move(e));
    } else if (word == "property") {
      if (h.elements.empty()) s.FailAt(at, "a property before any element");
      PlyProperty p;
      const char* typeAt = s.Here();
      const std::string_view type = s.Token();
      if (type == "list") {
        const char* countTypeAt = s.Here();
        p.isList = true;
        p.countType = ReadType(s);
        if (PlyIsFloat(p.countType)) s.FailAt(countTypeAt, "a list count must have an integer type");
        p.type = ReadType(s);
      } else if (!ParseType(type, p.type)) {
        s.FailAt(typeAt, "expected a PLY type (char, uchar, short, ushort, int, uint, float, double) or 'list', found " +
                             s.Describe(typeAt));
      }
      p.name = ReadName(s, "a property name");
      s.EndLine("the property name");
      PlyElement& e = h.elements.back();
      for (const PlyProperty& other : e.properties) {
        if (other.name == p.name) s.FailAt(at, "a second property '" + p.name + "' in element '" + e.name + "'");
      }
      e.properties.push_back(std::move(p));
    } else if (word == "end_header") {
      if (!haveFormat) s.FailAt(at, "no 'format' line before 'end_header'");
      if (!s.AtLineEnd()) s.Fail("unexpected " + s.Describe(s.Position()) + " after 'end_header'");
      for (PlyElement& e : h.elements) {
        if (e.properties.empty()) FailAtLine(in.Name(), e.line, "element '" + e.name + "' has no properties");
        AssignRoles(in.Name(), e);
        if (e.isVertex) h.vertexCount = e.count;
        if (e.isFace) h.faceCount = e.count;
      }
      if (h.faceCount > 0 && h.vertexCount == 0) s.FailAt(at, "faces but no vertices");
      h.lines = s.Line();
      s.SkipLine();
      in.Advance(static_cast<std::size_t>(s.Position() - head.data()));
      break;
    } else {
      s.FailAt(at, "expected a PLY header line (format, element, property, comment, end_header), found " + s.Describe(at));
    }
  }
  // Never trust a count: compare each with what the rest of the file can hold.
  const bool binary = h.format != PlyFormat::kAscii;
  std::uint64_t left = in.Remaining() + (binary ? 0 : 1);  // the last text line may lack its '\n'
  for (const PlyElement& e : h.elements) {
    const std::uint64_t min = MinRecordBytes(e, binary);
    if (e.count > left / min) {
      FailAtLine(in.Name(), e.line, "element '" + e.name + "' claims " + std::to_string(e.count) + " records of at least " +
                                        std::to_string(min) + " bytes, but only " + std::to_string(in.Remaining()) +
                                        " bytes follow the header");
    }
    left -= e.count * min;
  }
  for (const PlyElement& e : h.elements) {
    if (e.isVertex && e.count > kMaxVertices) FailAtLine(in.Name(), e.line, "more than 2^32-1 vertices");
  }
  return h;
}

}  // namespace gestalt::internal
