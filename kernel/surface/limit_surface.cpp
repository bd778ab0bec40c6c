// LimitSurface (subdivision.h): OpenSubdiv's ptex faces mapped onto the base faces of a
// LimitTree (internal/limit_tree.h).
#include <algorithm>
#include <string>

#include "kernel/core/error.h"
#include "kernel/surface/internal/limit_tree.h"
#include "kernel/surface/subdivision.h"

namespace gestalt {
namespace {

constexpr std::size_t kMaxEvaluationCells = std::size_t{1} << 24;

// A region of a ptex face: the base face it lies in and the affine map between the region's
// corners in the ptex face's (u, v) and in the base face's parameters.
struct Region {
  int base = 0;
  std::array<Vec2, 4> user{};  // the region's corners in (u, v), counter-clockwise (n of them)
  int n = 4;
  Vec2 origin = Vec2::Zero();  // base parameters of user[0]
  Eigen::Matrix2d map = Eigen::Matrix2d::Identity();  // base = origin + map (uv - user[0])
  bool Contains(const Vec2& uv) const {
    for (int k = 0; k < n; ++k) {
      const Vec2 a = user[static_cast<std::size_t>(k)], b = user[static_cast<std::size_t>((k + 1) % n)];
      if ((b.x() - a.x()) * (uv.y() - a.y()) - (b.y() - a.y()) * (uv.x() - a.x()) < -1e-15) return false;
    }
    return true;
  }
};

}  // namespace

struct LimitSurface::Impl {
  internal::LimitTree tree;
  bool loop;
  std::vector<std::vector<Region>> faces;  // per ptex face
  Impl(const PolygonMesh& cage, const SubdivisionOptions& o) : tree(cage, o, kMaxEvaluationCells), loop(tree.Loop()) {}
};

LimitSurface::LimitSurface(const PolygonMesh& cage, const SubdivisionOptions& options) : impl_(std::make_unique<Impl>(cage, options)) {
  internal::LimitTree& t = impl_->tree;
  const std::array<Vec2, 4> unit = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  if (t.BaseLevel() == 0) {
    for (int f = 0; f < t.BaseFaces(); ++f) {
      Region r;
      r.base = f;
      r.n = t[f].n;
      r.user = r.n == 3 ? std::array<Vec2, 4>{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1), Vec2(0, 0)} : unit;
      impl_->faces.push_back({r});
    }
    return;
  }
  // Catmull–Clark with other polygons: the base faces are the level-1 quads.
  const internal::Far::TopologyRefiner& refiner = *t.View(t[0]).refiner;
  const internal::Far::TopologyLevel& l0 = refiner.GetLevel(0);
  const internal::Far::TopologyLevel& l1 = refiner.GetLevel(1);
  for (int f = 0; f < l0.GetNumFaces(); ++f) {
    const internal::Far::ConstIndexArray fv = l0.GetFaceVertices(f);
    const internal::Far::ConstIndexArray kids = l0.GetFaceChildFaces(f);
    const int n = fv.size();
    std::vector<Region> quad;
    for (int k = 0; k < n; ++k) {
      // The child at corner k: its corner, edge k, centre and edge k - 1 child vertices.
      const int corner = l0.GetVertexChildVertex(fv[k]);
      const int edgeK = l0.GetEdgeChildVertex(l0.FindEdge(fv[k], fv[(k + 1) % n]));
      const int edgePrev = l0.GetEdgeChildVertex(l0.FindEdge(fv[(k + n - 1) % n], fv[k]));
      const int centre = l0.GetFaceChildVertex(f);
      int child = -1;
      for (int c = 0; c < kids.size(); ++c) {
        const internal::Far::ConstIndexArray kv = l1.GetFaceVertices(kids[c]);
        if (std::find(kv.begin(), kv.end(), corner) != kv.end()) child = kids[c];
      }
      if (child < 0) throw GeometryError("LimitSurface: a face's child at a corner was not found");
      const internal::Far::ConstIndexArray kv = l1.GetFaceVertices(child);
      auto baseOf = [&](int v) {
        for (int c = 0; c < 4; ++c)
          if (kv[c] == v) return unit[static_cast<std::size_t>(c)];
        throw GeometryError("LimitSurface: a child vertex is not a corner of its face");
      };
      Region r;
      r.base = child;
      if (n == 4) {
        const Vec2 a = unit[static_cast<std::size_t>(k)];
        r.user = {a, 0.5 * (a + unit[static_cast<std::size_t>((k + 1) % 4)]), Vec2(0.5, 0.5), 0.5 * (a + unit[static_cast<std::size_t>((k + 3) % 4)])};
      } else {
        r.user = unit;
      }
      const std::array<Vec2, 4> base = {baseOf(corner), baseOf(edgeK), baseOf(centre), baseOf(edgePrev)};
      r.origin = base[0];
      Eigen::Matrix2d from, to;
      from << r.user[1] - r.user[0], r.user[3] - r.user[0];
      to << base[1] - base[0], base[3] - base[0];
      r.map = to * from.inverse();
      if (n == 4) {
        quad.push_back(r);
      } else {
        impl_->faces.push_back({r});
      }
    }
    if (n == 4) impl_->faces.push_back(quad);
  }
}

LimitSurface::~LimitSurface() = default;
LimitSurface::LimitSurface(LimitSurface&&) noexcept = default;
LimitSurface& LimitSurface::operator=(LimitSurface&&) noexcept = default;

int LimitSurface::FaceCount() const { return static_cast<int>(impl_->faces.size()); }

LimitPoint LimitSurface::Evaluate(int face, double u, double v) const {
  if (face < 0 || face >= FaceCount()) {
    throw InvalidInput("LimitSurface::Evaluate: face " + std::to_string(face) + " is not in 0.." + std::to_string(FaceCount() - 1));
  }
  const Vec2 uv(u, v);
  const bool triangle = impl_->loop;
  if (!uv.allFinite() || u < 0 || v < 0 || (triangle ? u + v > 1 : (u > 1 || v > 1))) {
    throw InvalidInput("LimitSurface::Evaluate: (" + std::to_string(u) + ", " + std::to_string(v) + ") is outside face " +
                       std::to_string(face) + "'s domain" + (triangle ? " (u, v >= 0, u + v <= 1)" : " [0, 1]^2"));
  }
  for (const Region& r : impl_->faces[static_cast<std::size_t>(face)]) {
    if (!r.Contains(uv)) continue;
    Vec2 b = r.origin + r.map * (uv - r.user[0]);
    b = b.cwiseMax(0.0).cwiseMin(1.0);
    return impl_->tree.Evaluate(r.base, b);
  }
  throw GeometryError("LimitSurface::Evaluate: no region of face " + std::to_string(face) + " holds the parameter");
}

}  // namespace gestalt
