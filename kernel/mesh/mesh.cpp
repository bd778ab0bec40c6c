#include "kernel/mesh/mesh.h"

#include <algorithm>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

BBox Mesh::Bounds() const {
  BBox b;
  for (const Vec3& p : positions) b.Add(p);
  return b;
}

void Mesh::CheckIndices(const char* where) const {
  const std::size_t n = positions.size();
  if (n > UINT32_MAX) throw InvalidInput(std::string(where) + ": more than 2^32-1 vertices");
  for (std::size_t i = 0; i < n; ++i) {
    if (!positions[i].allFinite()) {
      throw InvalidInput(std::string(where) + ": vertex " + std::to_string(i) + " has a NaN or Inf coordinate");
    }
  }
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (std::uint32_t v : triangles[f]) {
      if (v >= n) {
        throw InvalidInput(std::string(where) + ": triangle " + std::to_string(f) + " refers to vertex " +
                           std::to_string(v) + " but the mesh has " + std::to_string(n) + " vertices");
      }
    }
  }
  if (!normals.empty() && normals.size() != n) {
    throw InvalidInput(std::string(where) + ": " + std::to_string(normals.size()) + " normals for " +
                       std::to_string(n) + " vertices");
  }
  if (!faceIds.empty() && faceIds.size() != triangles.size()) {
    throw InvalidInput(std::string(where) + ": " + std::to_string(faceIds.size()) + " face ids for " +
                       std::to_string(triangles.size()) + " triangles");
  }
}

Mesh Mesh::Transformed(const Transform& t) const {
  Mesh out;
  out.positions.reserve(positions.size());
  for (const Vec3& p : positions) out.positions.push_back(t.Point(p));
  out.normals.reserve(normals.size());
  for (const Vec3& n : normals) {
    Vec3 m = t.Normal(n);
    const double len = m.norm();
    out.normals.push_back(len > 0.0 ? Vec3(m / len) : m);
  }
  out.triangles = triangles;
  if (t.SwapsHandedness()) {
    for (Triangle& tri : out.triangles) std::swap(tri[1], tri[2]);
  }
  out.faceIds = faceIds;
  return out;
}

void Mesh::Append(const Mesh& other) {
  if (&other == this) {  // inserting a vector's own range into itself is undefined
    const Mesh copy = other;
    Append(copy);
    return;
  }
  const auto offset = static_cast<std::uint32_t>(positions.size());
  // Optional arrays survive only when both sides have them (an empty mesh has them all).
  const bool keepNormals = (positions.empty() || !normals.empty()) && !other.normals.empty();
  const bool keepIds = (triangles.empty() || !faceIds.empty()) && !other.faceIds.empty();
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  if (keepNormals) {
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  } else {
    normals.clear();
  }
  // Geometric growth: an exact reserve here would copy the whole mesh on every append, so n
  // appends of small parts (3MF placements, glTF nodes) would cost n^2.
  const std::size_t needed = triangles.size() + other.triangles.size();
  if (needed > triangles.capacity()) triangles.reserve(std::max(needed, 2 * triangles.capacity()));
  for (const Triangle& t : other.triangles) triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  if (keepIds) {
    faceIds.insert(faceIds.end(), other.faceIds.begin(), other.faceIds.end());
  } else {
    faceIds.clear();
  }
}

Mesh Mesh::Flipped() const {
  Mesh out = *this;
  for (Triangle& t : out.triangles) std::swap(t[1], t[2]);
  for (Vec3& n : out.normals) n = -n;
  return out;
}

}  // namespace gestalt
