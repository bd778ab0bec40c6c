// Mesh: indexed triangles, the currency of gestalt (DESIGN.md, "Core types").
//
// Plain data, cheap to move, no hidden topology. `positions` is #V points; `triangles` is #F
// index triples, counter-clockwise seen from outside for a closed mesh. `normals` is empty or
// one per vertex; `faceIds` is empty or one per triangle (which input face or primitive a
// triangle came from, so colours and edges survive CSG).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kernel/core/bbox.h"
#include "kernel/core/transform.h"
#include "kernel/core/vec.h"

namespace gestalt {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;
  std::vector<Vec3> normals;            // optional: empty or positions.size()
  std::vector<std::uint32_t> faceIds;   // optional: empty or triangles.size()

  std::size_t VertexCount() const { return positions.size(); }
  std::size_t TriangleCount() const { return triangles.size(); }
  bool Empty() const { return triangles.empty(); }

  BBox Bounds() const;
  // Throws InvalidInput when an index is out of range, a position is not finite, or the
  // optional arrays have the wrong length. Every public entry point that takes a Mesh from
  // outside calls this first.
  void CheckIndices(const char* where) const;

  // The mesh with every position mapped by `t`; normals by its inverse transpose. A transform
  // that swaps handedness (a mirror) also reverses each triangle, so outward stays outward.
  Mesh Transformed(const Transform& t) const;
  // Appends `other` (indices offset; optional arrays kept only when both meshes have them).
  void Append(const Mesh& other);
  // The triangles reversed (inside out).
  Mesh Flipped() const;
};

}  // namespace gestalt
