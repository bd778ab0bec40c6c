// PLY bodies, read in ascii, binary_little_endian and binary_big_endian; written in
// binary_little_endian with double x, y, z (exact round trips) or in ascii with the shortest
// round-trip decimals. The vertex element's x, y, z may have any scalar type; the face
// element's vertex_indices (or vertex_index) list any integer count and index types; other
// properties and elements are skipped. Polygons are fan-triangulated (faceIds name the face).
// ASCII records are one per line. Errors name the byte offset (binary) or line (ascii).
#include <algorithm>
#include <string>
#include <vector>

#include "io/internal/endian.h"
#include "io/internal/mesh_formats.h"
#include "io/internal/number_text.h"
#include "io/internal/ply_header.h"
#include "io/internal/text_scanner.h"
#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

double LoadAsDouble(const char* p, PlyType t, bool big) {
  switch (t) {
    case PlyType::kInt8: return static_cast<std::int8_t>(*p);
    case PlyType::kUint8: return static_cast<std::uint8_t>(*p);
    case PlyType::kInt16: return Load<std::int16_t>(p, big);
    case PlyType::kUint16: return Load<std::uint16_t>(p, big);
    case PlyType::kInt32: return Load<std::int32_t>(p, big);
    case PlyType::kUint32: return Load<std::uint32_t>(p, big);
    case PlyType::kFloat32: return Load<float>(p, big);
    case PlyType::kFloat64: return Load<double>(p, big);
  }
  return 0.0;
}

std::int64_t LoadAsInteger(const char* p, PlyType t, bool big) {  // integer types only
  switch (t) {
    case PlyType::kInt8: return static_cast<std::int8_t>(*p);
    case PlyType::kUint8: return static_cast<std::uint8_t>(*p);
    case PlyType::kInt16: return Load<std::int16_t>(p, big);
    case PlyType::kUint16: return Load<std::uint16_t>(p, big);
    case PlyType::kInt32: return Load<std::int32_t>(p, big);
    case PlyType::kUint32: return Load<std::uint32_t>(p, big);
    default: return 0;
  }
}

std::string Record(const PlyElement& e, std::uint64_t i) { return "'" + e.name + "' record " + std::to_string(i); }

class BinaryBodyReader {
 public:
  BinaryBodyReader(ByteStream& in, const PlyHeader& h, Mesh& mesh)
      : in_(in), big_(h.format == PlyFormat::kBinaryBigEndian), vertexCount_(h.vertexCount), mesh_(mesh), polygons_(mesh) {}

  // After every element: polygons triangulated now that all positions are known.
  void Finish() {
    polygons_.Finish([&](std::uint64_t where, const std::string& m) { in_.FailAt(where, m); });
  }

  void Read(const PlyElement& e) {
    if (e.isVertex && e.fixedBytes > 0) return ReadFixedVertices(e);
    if (!e.isVertex && !e.isFace && e.fixedBytes > 0) return in_.Skip(e.count * e.fixedBytes, "the elements the header declares");
    for (std::uint64_t i = 0; i < e.count; ++i) {
      Vec3 p = Vec3::Zero();
      for (const PlyProperty& prop : e.properties) {
        if (!prop.isList) {
          ReadScalar(prop, e, i, p);
        } else if (prop.role == PlyRole::kCorners) {
          ReadCorners(prop, i);
        } else {
          const std::size_t countBytes = PlySize(prop.countType);
          const std::uint64_t at = in_.Offset();
          const std::int64_t n = LoadAsInteger(in_.Need(countBytes, "a list count"), prop.countType, big_);
          if (n < 0) in_.FailAt(at, Record(e, i) + ": list '" + prop.name + "' has a negative count " + std::to_string(n));
          in_.Advance(countBytes);
          in_.Skip(static_cast<std::uint64_t>(n) * PlySize(prop.type), "a list");
        }
      }
      if (e.isVertex) mesh_.positions.push_back(p);
    }
  }

 private:
  void ReadFixedVertices(const PlyElement& e) {
    std::size_t offsets[3] = {0, 0, 0};
    PlyType types[3] = {};
    std::size_t offset = 0;
    for (const PlyProperty& prop : e.properties) {
      if (prop.role != PlyRole::kSkip) {
        const int c = static_cast<int>(prop.role) - static_cast<int>(PlyRole::kX);
        offsets[c] = offset;
        types[c] = prop.type;
      }
      offset += PlySize(prop.type);
    }
    for (std::uint64_t i = 0; i < e.count; ++i) {
      const char* r = in_.Need(e.fixedBytes, "a vertex record");
      Vec3 p;
      for (int c = 0; c < 3; ++c) {
        p[c] = LoadAsDouble(r + offsets[c], types[c], big_);
        if (!(p[c] - p[c] == 0.0)) in_.FailAt(in_.Offset() + offsets[c], Record(e, i) + ": coordinate is NaN or Inf");
      }
      mesh_.positions.push_back(p);
      in_.Advance(e.fixedBytes);
    }
  }

  void ReadScalar(const PlyProperty& prop, const PlyElement& e, std::uint64_t i, Vec3& p) {
    const std::size_t bytes = PlySize(prop.type);
    const char* r = in_.Need(bytes, "a property value");
    if (prop.role >= PlyRole::kX && prop.role <= PlyRole::kZ) {
      const double v = LoadAsDouble(r, prop.type, big_);
      if (!(v - v == 0.0)) in_.FailAt(in_.Offset(), Record(e, i) + ": coordinate is NaN or Inf");
      p[static_cast<int>(prop.role) - static_cast<int>(PlyRole::kX)] = v;
    }
    in_.Advance(bytes);
  }

  void ReadCorners(const PlyProperty& prop, std::uint64_t face) {
    const std::size_t countBytes = PlySize(prop.countType);
    const std::size_t indexBytes = PlySize(prop.type);
    const std::uint64_t countAt = in_.Offset();
    const std::int64_t n = LoadAsInteger(in_.Need(countBytes, "a face's corner count"), prop.countType, big_);
    if (n < 3) in_.FailAt(countAt, "face " + std::to_string(face) + " has " + std::to_string(n) + " corners, at least 3 are needed");
    in_.Advance(countBytes);
    const std::uint64_t bytes = static_cast<std::uint64_t>(n) * indexBytes;
    if (bytes > in_.Remaining()) {
      in_.FailAt(countAt, "face " + std::to_string(face) + " claims " + std::to_string(n) + " corners (" + std::to_string(bytes) +
                              " bytes), but only " + std::to_string(in_.Remaining()) + " bytes are left");
    }
    const char* r = in_.Need(static_cast<std::size_t>(bytes), "a face's corners");
    corners_.resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < corners_.size(); ++k) {
      const std::int64_t v = LoadAsInteger(r + k * indexBytes, prop.type, big_);
      if (v < 0 || static_cast<std::uint64_t>(v) >= vertexCount_) {
        in_.FailAt(in_.Offset() + k * indexBytes, "face " + std::to_string(face) + ": vertex index " + std::to_string(v) +
                                                      " is out of range (the file has " + std::to_string(vertexCount_) + " vertices)");
      }
      corners_[k] = static_cast<std::uint32_t>(v);
    }
    in_.Advance(static_cast<std::size_t>(bytes));
    polygons_.Add(corners_.data(), corners_.size(), countAt);
  }

  ByteStream& in_;
  bool big_;
  std::uint64_t vertexCount_;
  Mesh& mesh_;
  PolygonCollector polygons_;
  std::vector<std::uint32_t> corners_;
};

class AsciiBodyReader {
 public:
  AsciiBodyReader(TextScanner& s, const PlyHeader& h, Mesh& mesh, std::uint64_t left)
      : s_(s), vertexCount_(h.vertexCount), mesh_(mesh), polygons_(mesh), left_(left) {}

  void Read(const PlyElement& e) {
    const std::string claim = " the header (line " + std::to_string(e.line) + ") declares";
    std::vector<std::string> labels;
    for (const PlyProperty& prop : e.properties) labels.push_back("property '" + prop.name + "'");
    for (std::uint64_t i = 0; i < e.count; ++i) {
      s_.SkipWhitespace();
      if (s_.AtEnd()) s_.Fail("file ends after " + std::to_string(i) + " of the " + std::to_string(e.count) + " '" + e.name + "' records" + claim);
      Vec3 p = Vec3::Zero();
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& prop = e.properties[k];
        if (!prop.isList) {
          if (prop.role >= PlyRole::kX && prop.role <= PlyRole::kZ) {
            p[static_cast<int>(prop.role) - static_cast<int>(PlyRole::kX)] = s_.Coordinate(labels[k].c_str());
          } else {
            s_.Number(labels[k].c_str());
          }
          continue;
        }
        const char* at = s_.Here();
        const std::int64_t n = s_.Integer("a list count");
        if (n < 0 || static_cast<std::uint64_t>(n) > left_ / 2) {
          s_.FailAt(at, Record(e, i) + ": list count " + std::to_string(n) + " is negative or more than the rest of the file holds");
        }
        if (prop.role == PlyRole::kCorners) {
          ReadCorners(n, i, at);
        } else {
          for (std::int64_t k = 0; k < n; ++k) s_.Number("a list item");
        }
      }
      if (e.isVertex) mesh_.positions.push_back(p);
      if (!s_.AtLineEnd()) {
        s_.Fail("unexpected " + s_.Describe(s_.Position()) + " after the " + std::to_string(e.properties.size()) +
                " properties of " + Record(e, i));
      }
      s_.SkipLine();
    }
  }

  // After every element: polygons triangulated now that all positions are known.
  void Finish() {
    polygons_.Finish([&](std::uint64_t where, const std::string& m) { s_.FailAt(reinterpret_cast<const char*>(where), m); });
  }

 private:
  void ReadCorners(std::int64_t n, std::uint64_t face, const char* at) {
    if (n < 3) s_.FailAt(at, "face " + std::to_string(face) + " has " + std::to_string(n) + " corners, at least 3 are needed");
    corners_.clear();
    for (std::int64_t k = 0; k < n; ++k) {
      const char* indexAt = s_.Here();
      const std::int64_t v = s_.Integer("a vertex index");
      if (v < 0 || static_cast<std::uint64_t>(v) >= vertexCount_) {
        s_.FailAt(indexAt, "face " + std::to_string(face) + ": vertex index " + std::to_string(v) + " is out of range (the file has " +
                               std::to_string(vertexCount_) + " vertices)");
      }
      corners_.push_back(static_cast<std::uint32_t>(v));
    }
    polygons_.Add(corners_.data(), corners_.size(), reinterpret_cast<std::uintptr_t>(at));
  }

  TextScanner& s_;
  std::uint64_t vertexCount_;
  Mesh& mesh_;
  PolygonCollector polygons_;
  std::uint64_t left_;
  std::vector<std::uint32_t> corners_;
};

}  // namespace

Mesh ReadPly(ByteStream& in) {
  const PlyHeader h = ReadPlyHeader(in);
  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(h.vertexCount));  // both counts checked against the file's size
  mesh.triangles.reserve(static_cast<std::size_t>(h.faceCount));
  if (h.format != PlyFormat::kAscii) {
    BinaryBodyReader reader(in, h, mesh);
    for (const PlyElement& e : h.elements) reader.Read(e);
    reader.Finish();
    if (in.Remaining() > 0) {
      in.FailAt(in.Offset(), std::to_string(in.Remaining()) + " bytes after the last element the header declares");
    }
    return mesh;
  }
  const std::uint64_t left = in.Remaining();
  TextScanner s(in.ReadRest(), in.Name(), h.lines + 1);
  AsciiBodyReader reader(s, h, mesh, left);
  for (const PlyElement& e : h.elements) reader.Read(e);
  reader.Finish();
  s.SkipWhitespace();
  if (!s.AtEnd()) s.Fail("unexpected " + s.Describe(s.Position()) + " after the last element the header declares");
  return mesh;
}

void WritePly(const Mesh& mesh, bool binary, ByteSink& out) {
  const std::size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  const char* indexType = nv <= INT32_MAX ? "int" : "uint";
  std::string header = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                       " 1.0\ncomment written by gestalt\nelement vertex " + std::to_string(nv) +
                       "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(nf) +
                       "\nproperty list uchar " + indexType + " vertex_indices\nend_header\n";
  if (binary) out.SizeHint(header.size() + 24 * nv + 13 * nf);
  out.Append(header);
  constexpr std::size_t kBatch = 4096;
  for (std::size_t i0 = 0; i0 < nv; i0 += kBatch) {
    const std::size_t i1 = std::min(nv, i0 + kBatch);
    char* p = out.Reserve((binary ? 24 : 3 * kMaxDoubleChars + 4) * (i1 - i0));
    for (std::size_t i = i0; i < i1; ++i) {
      const Vec3& v = mesh.positions[i];
      if (binary) {
        p = StoreLittle(StoreLittle(StoreLittle(p, v.x()), v.y()), v.z());
      } else {
        p = WriteTriple(p, v);
        *p++ = '\n';
      }
    }
    out.Commit(p);
  }
  for (std::size_t f0 = 0; f0 < nf; f0 += kBatch) {
    const std::size_t f1 = std::min(nf, f0 + kBatch);
    char* p = out.Reserve((binary ? 13 : 3 * kMaxIntegerChars + 8) * (f1 - f0));
    for (std::size_t f = f0; f < f1; ++f) {
      const Triangle& t = mesh.triangles[f];
      if (binary) {
        *p++ = 3;
        for (std::uint32_t v : t) p = StoreLittle(p, v);
      } else {
        *p++ = '3';
        for (std::uint32_t v : t) {
          *p++ = ' ';
          p = WriteInteger(p, v);
        }
        *p++ = '\n';
      }
    }
    out.Commit(p);
  }
}

}  // namespace gestalt::internal
