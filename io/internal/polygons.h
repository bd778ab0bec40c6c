// Polygons of the face-based mesh formats (OBJ, OFF, PLY) and of OpenSCAD's polyhedron(), as
// triangles of their own corners: a fan where the polygon is convex in its plane, else the
// constrained triangulation of its projection (kernel/shape2d/internal/triangulate.h), so a
// concave polygon is covered exactly, without a triangle outside it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// Newell's normal of the polygon `face` (indices into `p`): its area times the unit normal
// of the best-fit plane; zero for a polygon without area.
Vec3 NewellNormal(const std::vector<Vec3>& p, const std::uint32_t* face, std::size_t n);

// The n - 2 triangles (corner indices of `face`, counter-clockwise about its Newell normal on
// the side of `normal`) covering the polygon `face` projected onto the plane of that normal
// (all computed at unit size, so a polygon of size 1e-150 or 1e300 triangulates as at 1):
// with `fanWhenConvex` the fan from corner 0 when every corner turns left (strictly convex),
// else the constrained Delaunay triangulation. nullopt when the projection is not a simple
// polygon (it crosses or touches itself), which no triangulation of its corners covers.
std::optional<std::vector<Triangle>> TriangulatePolygon(const std::vector<Vec3>& p, const std::uint32_t* face, std::size_t n,
                                                        const Vec3& normal, bool fanWhenConvex = true);

// Collects the polygons of a file as triangles. Add() makes a triangle fan at once (the
// positions may not be read yet: PLY can list faces before vertices); Finish() replaces the
// fan of every polygon with more than 3 corners that is not convex by TriangulatePolygon's
// triangles (as many: n - 2), and reports one that crosses itself. faceIds are filled only
// once a polygon with more than 3 corners appears: then every triangle gets the index of the
// polygon it came from (earlier polygons were triangles, so their ids are backfilled).
class PolygonCollector {
 public:
  // Appends to `mesh.triangles` (and `mesh.faceIds`).
  explicit PolygonCollector(Mesh& mesh) : mesh_(mesh) {}
  // Adds the polygon with `n` >= 3 corners (valid indices once the file is read); `where`
  // (a line, or a byte offset) is handed back to Finish's `fail` for this polygon.
  void Add(const std::uint32_t* corners, std::size_t n, std::uint64_t where);
  // How many polygons were added.
  std::uint32_t Polygons() const { return polygons_; }
  // Triangulates the polygons that are not convex; calls `fail` (which must throw) with the
  // `where` of the first that crosses itself and a message.
  void Finish(const std::function<void(std::uint64_t where, const std::string& message)>& fail);

 private:
  void StartIds();

  struct Pending {
    std::size_t firstTriangle;  // of its fan in mesh_.triangles
    std::size_t firstCorner;    // in corners_
    std::uint32_t count;
    std::uint64_t where;
  };
  Mesh& mesh_;
  std::vector<std::uint32_t> corners_;  // of the polygons with more than 3 corners
  std::vector<Pending> pending_;
  std::uint32_t polygons_ = 0;
  bool withIds_ = false;
};

}  // namespace gestalt::internal
