// Mesh files: STL (binary and ASCII), OBJ, PLY (binary and ASCII), OFF, 3MF, glTF 2.0 (.gltf
// and .glb) and Draco (.drc).
//
// The format follows from the file's extension (case-insensitive). Readers never trust a
// count in a header: a file that claims more elements than its size can hold, a truncated
// file, NaN or Inf, an index out of range or garbage bytes give a ParseError naming the file
// and the line (text) or byte offset (binary). Binary PLY stores doubles, so its round trip
// is exact; binary STL stores float32 by definition, so it is exact for float-representable
// coordinates and rounds others to the nearest float (a coordinate beyond float range is
// refused). Text formats write the shortest decimal that reads back to the same double, so
// their round trips are exact too; so is 3MF's (zipped XML, millimetres). glTF stores float32 (rounded like binary STL) and carries
// normals. Draco quantizes positions (MeshWriteOptions) and reorders
// vertices and triangles; it carries normals too. A mesh with normals is written to glTF and
// Draco with its vertices split at creases (kernel/mesh/crease_normals.h: a vertex whose
// triangles turn by more than kShadingCreaseAngle gets one copy per side), as viewers shade
// by vertex; a smooth mesh keeps its vertices. glTF and Draco are welded on read (exactly
// equal positions, like STL), so those copies, and the ones other programs write at creases
// and seams, read back as one vertex (with the first copy's normal) and a closed mesh stays
// closed. README.md says what each format keeps.
//
// A valid solid written to a float32 format (binary STL, glTF, GLB, Draco) is snapped to the
// values the file holds and repaired there (SnapToGrid, kernel/mesh/snap.h), so the file reads
// back as a valid solid; parts thinner than the format's spacing vanish. Other meshes (open,
// non-manifold, self-intersecting) are written as they are.
//
// Units (io/unit.h): a mesh's numbers are in one length unit, millimetres by default. 3MF
// records it (the model's unit attribute); glTF is in metres by definition, and is written with
// the model's numbers as positions under a root node scaled to metres (0.001 for millimetres),
// so a viewer shows the true size and our reader returns the same numbers. Readers convert a
// file's unit to MeshReadOptions::unit; within one unit the round trip is exact (the ratio is
// exactly 1). STL, OBJ, PLY, OFF and Draco record no unit: their numbers are read and written
// as they are, in whatever unit the model is in (millimetres by convention for STL).
#pragma once

#include <string>
#include <string_view>

#include "io/unit.h"
#include "kernel/core/limits.h"
#include "kernel/mesh/mesh.h"
#include "kernel/mesh/snap.h"

namespace gestalt {

enum class MeshFormat { kStl, kObj, kPly, kOff, k3mf, kGltf, kGlb, kDraco };

struct MeshWriteOptions {
  bool binary = true;  // STL and PLY: binary (default) or ASCII; OBJ and OFF are always text
  // Replace a target without write permission bits (refused otherwise). Any target keeps its
  // mode, owner and hard links (internal::ByteSink).
  bool force = false;
  // Draco: quantization bits for positions, 1..30, or 0 for none (float32 kept exactly). With
  // b bits each coordinate is within half a step, (largest bounding-box side) / (2^b - 1) / 2,
  // of its float32 value.
  int dracoPositionBits = 14;
  int dracoNormalBits = 10;  // Draco: quantization bits for normals, 1..30 (0: none)
  LengthUnit unit = LengthUnit::kMillimetre;  // of the mesh's numbers: recorded by 3MF and glTF
};

struct MeshReadOptions {
  LengthUnit unit = LengthUnit::kMillimetre;  // the numbers returned: 3MF and glTF files convert to it
  // What a file may expand to (placements, accessor counts, inflated parts: kernel/core/limits.h,
  // docs/LIMITS.md); past them a ParseError with the estimate.
  Limits limits = {};
};

// The format for a path's extension; throws InvalidInput for an unknown extension.
MeshFormat MeshFormatFromPath(const std::string& path);

// Reads a mesh. A file with several objects (3MF build items and components, glTF nodes and
// primitives) is read as one mesh,
// each part placed by its transform. STL has no shared vertices, and glTF and Draco copy
// vertices at creases: exactly equal positions are welded on read, so a closed STL, glTF or
// Draco file reads as a closed mesh. `name` is used in error messages.
Mesh ReadMesh(const std::string& path, const MeshReadOptions& options = {});
Mesh ReadMeshFromMemory(std::string_view bytes, MeshFormat format, const std::string& name,
                        const MeshReadOptions& options = {});

// What a write did to the mesh: `snapped` when it was a valid solid snapped to a float32 or
// quantization grid (then `snap` says how far vertices moved and what the repair changed).
struct MeshWriteReport {
  bool snapped = false;
  SnapReport snap;
};

// Writes a mesh; throws InvalidInput for a mesh with bad indices, Error when the file
// cannot be written, GeometryError when a valid solid cannot be snapped to the format's
// precision as a valid solid (SnapToGrid); no file is written then.
MeshWriteReport WriteMesh(const Mesh& mesh, const std::string& path, const MeshWriteOptions& options = {});
std::string WriteMeshToMemory(const Mesh& mesh, MeshFormat format, const MeshWriteOptions& options = {},
                              MeshWriteReport* report = nullptr);

}  // namespace gestalt
