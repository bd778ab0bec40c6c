// What particles bounce off (kernel/procedural/particles.h): the triangles of a mesh, a closed
// Solid or an open height field (a terrain tile), in a bounding-volume hierarchy for the
// first-hit query of a step's chord.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "kernel/core/bbox.h"
#include "kernel/core/vec.h"
#include "kernel/mesh/mesh.h"

namespace gestalt {

class Solid;
struct TerrainTessellated;

// The first crossing of a chord with the collider.
struct ChordHit {
  double s = 0.0;   // fraction of the chord in [0, 1]
  Vec3 normal;      // unit normal of the triangle hit (its orientation as stored)
};

class ParticleCollider {
 public:
  // Any mesh (closed or not); degenerate triangles are skipped. Throws InvalidInput for an
  // empty mesh or a bad index.
  explicit ParticleCollider(const Mesh& mesh);
  // The boundary of a closed solid.
  static std::shared_ptr<const ParticleCollider> FromSolid(const Solid& solid);
  // A terrain tile's surface (its faceId 0 triangles; walls and bottom of a block are left out).
  static std::shared_ptr<const ParticleCollider> FromTerrain(const TerrainTessellated& terrain);

  // The first triangle the closed segment a -> b meets (edges and corners count, within a
  // relative 1e-12 of the barycentric range), or nothing.
  std::optional<ChordHit> FirstHit(const Vec3& a, const Vec3& b) const;
  // Length scale of the collider (its bounding box diagonal).
  double Scale() const { return scale_; }
  std::size_t TriangleCount() const { return tris_.size(); }

 private:
  struct Tri {
    Vec3 a, e1, e2, normal;  // corner, two edges, unit normal
  };
  struct Node {
    BBox box;
    std::uint32_t first = 0, count = 0;  // leaf: tris_[first, first + count)
    std::uint32_t left = 0, right = 0;   // inner node: children
  };
  std::uint32_t Build(std::uint32_t first, std::uint32_t count, int depth);

  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
  double scale_ = 0.0;
};

}  // namespace gestalt
