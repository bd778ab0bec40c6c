// The binary glTF container (.glb, glTF 2.0 section 4.4): a 12-byte header ("glTF", version 2,
// total length), then chunks of (length, type, data), each 4-byte aligned: JSON first, then an
// optional BIN chunk (namespace gestalt::internal).
#pragma once

#include <cstdint>

namespace gestalt::internal {

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"
constexpr std::uint32_t kGlbHeaderBytes = 12;
constexpr std::uint32_t kGlbChunkHeaderBytes = 8;

// glTF's componentType codes and primitive mode.
constexpr int kGltfUnsignedByte = 5121;
constexpr int kGltfUnsignedShort = 5123;
constexpr int kGltfUnsignedInt = 5125;
constexpr int kGltfFloat = 5126;
constexpr int kGltfTriangles = 4;

}  // namespace gestalt::internal
