// BoundaryMesh: boundary faces of occupied voxels, made 2-manifold by splitting contacts.
//
// Each boundary face separates an occupied voxel X from an empty neighbour. Around each of its
// edges lie 4 voxels; the face's partner across the edge is found by walking from X away from
// the empty neighbour through occupied voxels until the next empty one: so occupied voxels
// connect only through faces, and two voxels sharing just an edge ("diagonal" edge, 4 boundary
// faces) are two sheets. The corners of faces linked across edges at the same lattice point are
// joined by union-find; each class is one cycle of faces around the point, one vertex copy.
// A diagonal edge could still join the same two vertex copies for both sheets (when both
// cycles meet at both ends), so each sheet gets its own midpoint vertex on that edge.
#include "kernel/core/union_find.h"
#include "kernel/volume/voxel_mesh.h"

#include <array>
#include <numeric>
#include <unordered_map>

namespace gestalt {
namespace {

using Point = std::array<int, 3>;  // lattice point or voxel index

struct Face {
  Point voxel;                  // the occupied voxel
  int axis, sign;               // outward normal: sign * e_axis
  std::array<Point, 4> corner;  // counter-clockwise seen from outside
};

class Mesher {
 public:
  explicit Mesher(const VoxelGrid& grid) : grid_(grid), n_(grid.Resolution()) {}

  Mesh Run() {
    CollectFaces();
    if (faces_.empty()) return {};
    UnionFind slots(4 * faces_.size());
    std::vector<std::array<std::int64_t, 4>> midpoint(faces_.size(), {-1, -1, -1, -1});
    Mesh mesh;
    for (std::uint32_t f = 0; f < faces_.size(); ++f) {
      for (int e = 0; e < 4; ++e) {
        const Point& p = faces_[f].corner[e];
        const Point& q = faces_[f].corner[(e + 1) % 4];
        bool diagonal = false;
        const std::uint32_t g = Partner(faces_[f], p, q, diagonal);
        slots.Unite(4 * f + e, 4 * g + CornerOf(faces_[g], p));
        slots.Unite(4 * f + (e + 1) % 4, 4 * g + CornerOf(faces_[g], q));
        if (diagonal && midpoint[f][e] < 0) {
          const int ge = CornerOf(faces_[g], q);  // g runs q -> p: its edge starts at q
          midpoint[f][e] = midpoint[g][ge] = static_cast<std::int64_t>(mesh.positions.size());
          mesh.positions.push_back(0.5 * (Position(p) + Position(q)));
        }
      }
    }
    std::unordered_map<std::uint32_t, std::uint32_t> vertexOf;
    auto vertex = [&](std::uint32_t f, int c) {
      const auto [it, added] = vertexOf.try_emplace(slots.Find(4 * f + c), static_cast<std::uint32_t>(mesh.positions.size()));
      if (added) mesh.positions.push_back(Position(faces_[f].corner[c]));
      return it->second;
    };
    for (std::uint32_t f = 0; f < faces_.size(); ++f) {
      std::vector<std::uint32_t> ring;
      for (int c = 0; c < 4; ++c) {
        ring.push_back(vertex(f, c));
        if (midpoint[f][c] >= 0) ring.push_back(static_cast<std::uint32_t>(midpoint[f][c]));
      }
      if (ring.size() == 4) {
        mesh.triangles.push_back({ring[0], ring[1], ring[2]});
        mesh.triangles.push_back({ring[0], ring[2], ring[3]});
        continue;
      }
      const auto centre = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.push_back(0.5 * (Position(faces_[f].corner[0]) + Position(faces_[f].corner[2])));
      for (std::size_t i = 0; i < ring.size(); ++i) mesh.triangles.push_back({centre, ring[i], ring[(i + 1) % ring.size()]});
    }
    return mesh;
  }

 private:
  bool Occupied(const Point& v) const { return grid_.Get(v[0], v[1], v[2]); }
  Vec3 Position(const Point& p) const {
    return {grid_.LatticeCoordinate(0, p[0]), grid_.LatticeCoordinate(1, p[1]), grid_.LatticeCoordinate(2, p[2])};
  }
  static std::int64_t Key(const Point& v, int axis, int sign) {
    // Voxel indices shifted by 1 (the empty border), 3 bits of direction.
    const std::int64_t m = 1 << 20;
    return (((std::int64_t{v[2]} + 1) * m + (v[1] + 1)) * m + (v[0] + 1)) * 8 + axis * 2 + (sign > 0 ? 1 : 0);
  }

  void CollectFaces() {
    for (int k = 0; k < n_; ++k)
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < n_; ++i) {
          if (!grid_.Get(i, j, k)) continue;
          for (int axis = 0; axis < 3; ++axis)
            for (int sign : {-1, 1}) {
              Point nb{i, j, k};
              nb[axis] += sign;
              if (!Occupied(nb)) AddFace({i, j, k}, axis, sign);
            }
        }
  }

  void AddFace(const Point& voxel, int axis, int sign) {
    Face f{voxel, axis, sign, {}};
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    Point base = voxel;
    if (sign > 0) base[axis] += 1;
    static constexpr int kU[4] = {0, 1, 1, 0}, kV[4] = {0, 0, 1, 1};
    for (int c = 0; c < 4; ++c) {
      const int cc = sign > 0 ? c : 3 - c;  // (u, v, axis) is right-handed: reverse for -axis
      Point p = base;
      p[u] += kU[cc];
      p[v] += kV[cc];
      f.corner[c] = p;
    }
    index_.emplace(Key(voxel, axis, sign), static_cast<std::uint32_t>(faces_.size()));
    faces_.push_back(f);
  }

  std::uint32_t FaceBetween(const Point& occupied, const Point& empty) const {
    for (int a = 0; a < 3; ++a) {
      if (occupied[a] != empty[a]) return index_.at(Key(occupied, a, empty[a] - occupied[a]));
    }
    return 0;  // unreachable: the two voxels are face neighbours
  }

  static int CornerOf(const Face& f, const Point& p) {
    for (int c = 0; c < 4; ++c) {
      if (f.corner[c] == p) return c;
    }
    return 0;  // unreachable: partners share the edge
  }

  // The face linked to `f` across its edge p-q; `diagonal` when 4 boundary faces meet there.
  // Around the edge lie X = f.voxel, its empty neighbour Y = X + s e_a, Z = X + t e_w (w the
  // third axis, t towards the edge) and D = Y + t e_w, in the cyclic order X, Y, D, Z; the walk
  // goes X -> Z -> D -> Y and stops at the first empty voxel.
  std::uint32_t Partner(const Face& f, const Point& p, const Point& q, bool& diagonal) const {
    int edgeAxis = 0;
    while (p[edgeAxis] == q[edgeAxis]) ++edgeAxis;
    const int w = 3 - f.axis - edgeAxis;
    const int t = p[w] == f.voxel[w] ? -1 : 1;  // the edge lies at voxel[w] or voxel[w] + 1
    Point y = f.voxel, z = f.voxel;
    y[f.axis] += f.sign;
    z[w] += t;
    Point d = y;
    d[w] += t;
    diagonal = false;
    if (!Occupied(z)) {
      diagonal = Occupied(d);
      return FaceBetween(f.voxel, z);
    }
    if (!Occupied(d)) return FaceBetween(z, d);
    return FaceBetween(d, y);
  }

  const VoxelGrid& grid_;
  int n_;
  std::vector<Face> faces_;
  std::unordered_map<std::int64_t, std::uint32_t> index_;
};

}  // namespace

Mesh BoundaryMesh(const VoxelGrid& grid) { return Mesher(grid).Run(); }

Mesh FullRegionMesh(const Octree& tree) { return BoundaryMesh(VoxelGrid::FromOctree(tree, VoxelSelect::kFull)); }

}  // namespace gestalt
