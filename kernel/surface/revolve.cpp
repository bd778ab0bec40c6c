#include "kernel/surface/revolve.h"

#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/surface/internal/caps.h"
#include "kernel/surface/patch_mesh.h"

namespace gestalt {
namespace {

// Homogeneous (x, y, w) control points of the arcs from angle 0 to `angle`, pieces of <= 90°.
std::vector<std::vector<Vec3>> Arcs(double angle) {
  std::vector<std::vector<Vec3>> arcs;
  const double s = std::sqrt(0.5);
  if (angle == 2.0 * std::numbers::pi) {
    const double px[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1};
    const double py[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    for (int k = 0; k < 4; ++k) {
      std::vector<Vec3> a;
      for (int q = 0; q < 3; ++q) {
        const int i = 2 * k + q;
        const double w = q == 1 ? s : 1.0;
        a.emplace_back(w * px[i], w * py[i], w);
      }
      arcs.push_back(a);
    }
    return arcs;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(angle / (0.5 * std::numbers::pi) - 1e-12)));
  const double d = angle / n, w = std::cos(0.5 * d);
  for (int k = 0; k < n; ++k) {
    const double a0 = k * d, a1 = (k + 1) * d, am = a0 + 0.5 * d;
    // The middle point has radius 1/w; in homogeneous form (w P, w) = (cos, sin, w).
    arcs.push_back({Vec3(std::cos(a0), std::sin(a0), 1.0), Vec3(std::cos(am), std::sin(am), w),
                    Vec3(std::cos(a1), std::sin(a1), 1.0)});
  }
  return arcs;
}

}  // namespace

std::vector<BezierSurface> RevolvePatches(const Nurbs<2>& profile, const RevolveOptions& o) {
  if (!(o.angle > 0.0) || !(o.angle <= 2.0 * std::numbers::pi) || !std::isfinite(o.angle)) {
    throw InvalidInput("Revolve: angle must be in (0, 2π] radians, got " + std::to_string(o.angle));
  }
  if (!(o.axisDirection.norm() > 0.0) || !o.axisDirection.allFinite() || !o.axisOrigin.allFinite()) {
    throw InvalidInput("Revolve: the axis needs a finite origin and a non-zero direction");
  }
  const auto pts = profile.ControlPoints();
  const double size = profile.ControlBounds().Diagonal();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].x() < -1e-14 * size) {
      // Say where the curve itself crosses, if it does.
      const auto [a, b] = profile.Domain();
      for (int k = 0; k <= 1000; ++k) {
        const Vec2 p = profile.Evaluate(a + (b - a) * k / 1000.0);
        if (p.x() < -1e-14 * size) {
          throw InvalidInput("Revolve: the profile crosses the axis (r = " + std::to_string(p.x()) + " < 0 at z = " +
                             std::to_string(p.y()) + "); split it at the axis or move it to r >= 0");
        }
      }
      throw InvalidInput("Revolve: profile control point " + std::to_string(i) + " has r = " + std::to_string(pts[i].x()) +
                         " < 0; all control points must have r >= 0 (then the curve stays off the far side)");
    }
  }
  // Profile pieces in homogeneous (w r, w z, w), with cap segments to the axis if asked for.
  // Points within 1e-14 of the profile's size from the axis are put on it (conics evaluate
  // cos(π/2) = 6e-17, not 0), so an end on the axis becomes an exact pole.
  std::vector<std::vector<Vec3>> pieces;
  for (const auto& piece : profile.BezierPieces()) {
    std::vector<Vec3> h;
    for (Vec3 q : piece.homogeneous.ControlPoints()) {
      if (std::abs(q.x() / q.z()) <= 1e-14 * size) q.x() = 0.0;
      h.push_back(q);
    }
    pieces.push_back(h);
  }
  const Vec3 first = pieces.front().front(), last = pieces.back().back();
  const bool closed = (first / first.z() - last / last.z()).norm() == 0.0;
  if (o.caps && !closed) {
    if (first.x() > 0.0) pieces.insert(pieces.begin(), {Vec3(0.0, first.y(), first.z()), first});
    if (last.x() > 0.0) pieces.push_back({last, Vec3(0.0, last.y(), last.z())});
  }
  // The closed profile must join exactly: use the same homogeneous end point.
  if (closed) pieces.back().back() = pieces.front().front();
  const std::vector<std::vector<Vec3>> arcs = Arcs(o.angle);
  std::vector<BezierSurface> out;
  for (const auto& pc : pieces) {
    const int m = static_cast<int>(pc.size()) - 1;
    for (const auto& arc : arcs) {
      std::vector<Vec4> g;
      for (int i = 0; i <= m; ++i) {
        for (int j = 0; j < 3; ++j) {
          const Vec3& p = pc[static_cast<std::size_t>(i)];  // (w r, w z, w)
          const Vec3& a = arc[static_cast<std::size_t>(j)];  // (aw X, aw Y, aw)
          g.emplace_back(p.x() * a.x(), p.x() * a.y(), p.y() * a.z(), p.z() * a.z());
        }
      }
      out.push_back(BezierSurface::FromHomogeneous(m, 2, std::move(g)));
    }
  }
  // Map the frame (x, y, z) to (e1, e2, axis) at the origin (identity for the default axis).
  const Vec3 ax = o.axisDirection.normalized();
  if (!(ax == Vec3::UnitZ() && o.axisOrigin == Vec3::Zero())) {
    const Vec3 e1 = ax.unitOrthogonal(), e2 = ax.cross(e1);
    Mat3 r;
    r.col(0) = e1;
    r.col(1) = e2;
    r.col(2) = ax;
    for (BezierSurface& s : out) s = s.Transformed(r, o.axisOrigin);
  }
  return out;
}

Tessellated Revolve(const Nurbs<2>& profile, const RevolveOptions& o) {
  const std::vector<BezierSurface> patches = RevolvePatches(profile, o);
  PatchMeshOptions pm;
  pm.faceIds.assign(patches.size(), 0);
  PatchMeshResult r = TessellatePatches(patches, o.tolerance, pm);
  Tessellated t = std::move(r.tessellated);
  Mesh& m = t.mesh;
  if (o.caps && o.angle < 2.0 * std::numbers::pi) {
    // The two end faces lie in the half-planes at angle 0 and `angle`: chain the boundary
    // edges of each side (a chain from axis to axis is closed by its chord on the axis).
    const Vec3 ax = o.axisDirection.normalized();
    const Vec3 e1 = (ax == Vec3::UnitZ()) ? Vec3::UnitX() : ax.unitOrthogonal();
    const Vec3 e2 = ax.cross(e1);
    const auto edges = internal::BoundaryEdges(m);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> side[2];
    const Vec3 nEnd = -std::sin(o.angle) * e1 + std::cos(o.angle) * e2;  // normal of the end plane
    for (const auto& e : edges) {
      const Vec3 mid = 0.5 * (m.positions[e.first] + m.positions[e.second]) - o.axisOrigin;
      const double d0 = std::abs(mid.dot(e2)), d1 = std::abs(mid.dot(nEnd));
      const bool atStart = d0 <= d1 && mid.dot(e1) >= -1e-12 * (1.0 + mid.norm());
      side[atStart ? 0 : 1].push_back(e);
    }
    for (int s = 0; s < 2; ++s) {
      for (const auto& chain : internal::ReversedBoundaryChains(side[s])) internal::EarClip(m, chain, 1 + s);
    }
  }
  if (!m.normals.empty() && m.normals.size() != m.positions.size()) m.normals.clear();
  // Outward: a closed result with negative volume is turned inside out.
  if (internal::BoundaryEdges(m).empty() && SignedVolume(m) < 0.0) m = m.Flipped();
  return t;
}

}  // namespace gestalt
