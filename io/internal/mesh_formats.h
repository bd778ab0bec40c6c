// The per-format readers and writers behind io/mesh_io.h (namespace gestalt::internal), and
// the polygon collector the face-based readers share.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "io/internal/byte_stream.h"
#include "io/internal/polygons.h"
#include "io/unit.h"
#include "kernel/core/limits.h"
#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// Readers: each consumes the whole stream or throws ParseError. Text readers read the stream
// into memory; the binary STL and PLY readers stream it in chunks.
Mesh ReadStl(ByteStream& in);
Mesh ReadObj(ByteStream& in);
Mesh ReadPly(ByteStream& in);
Mesh ReadOff(ByteStream& in);
// `unit`: the unit the numbers are returned in (the file's unit converts to it). 3MF and glTF
// expand placements and accessors: they estimate what they make against `limits`.
Mesh Read3mf(ByteStream& in, LengthUnit unit, const Limits& limits);
// `baseDir`: where a .gltf's external buffers are looked up (they must lie inside it); empty:
// they are refused. `unit`: the unit the numbers are returned in (glTF's metres convert to it).
Mesh ReadGltf(ByteStream& in, bool glb, const std::string& baseDir, LengthUnit unit, const Limits& limits);
Mesh ReadDraco(ByteStream& in);
// Decodes a Draco triangle mesh; `positionId` / `normalId` pick attributes by unique id (glTF's
// KHR_draco_mesh_compression), -1 by type (the normal is then optional). ParseErrors name `file`.
Mesh DecodeDraco(std::string_view bytes, const std::string& file, int positionId = -1, int normalId = -1);

// Throws a ParseError naming `file` when a position is not finite after the file's transforms
// placed it (3MF, glTF: finite numbers times a large scale can overflow).
void CheckPlacedPositions(const Mesh& mesh, const std::string& file);

// Throws InvalidInput naming the vertex when a position or normal is beyond float32's range,
// which `format` (e.g. "glTF") stores.
void CheckFloat32Range(const Mesh& mesh, const std::string& format);

// Throws InvalidInput when a mesh that passed CheckIndices cannot be written as STL (more
// than 2^32-1 triangles; binary: a coordinate beyond float32's range).
void CheckStlWritable(const Mesh& mesh, bool binary);

// Writers: the mesh has passed CheckIndices (and CheckStlWritable for STL).
void WriteStl(const Mesh& mesh, bool binary, ByteSink& out);
void WriteObj(const Mesh& mesh, ByteSink& out);
void WritePly(const Mesh& mesh, bool binary, ByteSink& out);
void WriteOff(const Mesh& mesh, ByteSink& out);
// `unit`: the unit of the mesh's numbers (3MF's unit attribute, glTF's root node scale).
void Write3mf(const Mesh& mesh, LengthUnit unit, ByteSink& out);
void WriteGltf(const Mesh& mesh, bool glb, LengthUnit unit, ByteSink& out);
// Throws InvalidInput for quantization bits out of range (checked before a file is touched).
void CheckDracoOptions(int positionBits, int normalBits);
// Draco's position quantization box: the corner `origin` (rounded down) and the side `range`
// (rounded up) of the mesh's bounding box, as floats with at most 6 decimals: Draco's encoder
// passes explicit quantization through std::to_string, so other values would change.
struct DracoBox {
  std::array<float, 3> origin{};
  float range = 1.0f;
};
DracoBox DracoPositionBox(const Mesh& mesh);
// Quantizes positions to `positionBits` (0: none) over `box` (explicit, so a mesh snapped to
// that grid beforehand decodes to exactly its positions).
void WriteDraco(const Mesh& mesh, int positionBits, int normalBits, const DracoBox& box, ByteSink& out);

// Largest vertex count a Mesh can index (uint32 indices).
constexpr std::uint64_t kMaxVertices = UINT32_MAX;

}  // namespace gestalt::internal
