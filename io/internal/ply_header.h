// The PLY header (namespace gestalt::internal): its parser and what the body readers need.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/internal/byte_stream.h"

namespace gestalt::internal {

enum class PlyType : std::uint8_t { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };
enum class PlyFormat : std::uint8_t { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
// What a reader does with a property.
enum class PlyRole : std::uint8_t { kSkip, kX, kY, kZ, kCorners };

// Bytes of one value of `t`.
inline std::size_t PlySize(PlyType t) {
  constexpr std::size_t kSizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return kSizes[static_cast<int>(t)];
}
// Whether `t` is float or double.
inline bool PlyIsFloat(PlyType t) { return t == PlyType::kFloat32 || t == PlyType::kFloat64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat32;  // the value type (of each item, for a list)
  bool isList = false;
  PlyType countType = PlyType::kUint8;  // lists only
  PlyRole role = PlyRole::kSkip;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::uint64_t line = 0;          // of its "element" line, for messages
  bool isVertex = false;           // the "vertex" element (x, y, z)
  bool isFace = false;             // the "face" element (vertex_indices)
  std::size_t fixedBytes = 0;      // binary record size when no property is a list, else 0
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::uint64_t vertexCount = 0;
  std::uint64_t faceCount = 0;
  std::uint64_t lines = 0;  // header lines (the body starts on line lines + 1)
};

// Parses and consumes the header (through the "end_header" line); ParseError at the header's
// line and column for anything malformed, for a vertex element without x, y, z, a face element
// without an integer vertex_indices (or vertex_index) list, and for counts that the rest of the
// file cannot hold (checked before anything is allocated).
PlyHeader ReadPlyHeader(ByteStream& in);

}  // namespace gestalt::internal
