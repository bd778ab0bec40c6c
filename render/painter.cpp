// Painter's algorithm with the Newell-Newell-Sancha tests (lecture 6.3.1).
//
// Polygons live in screen space (pixel x, pixel y, normalized depth; larger depth = farther),
// where the projection is parallel along depth. The list is sorted by farthest depth. The
// front polygon P may be drawn when every Q whose depth range overlaps P's passes one of:
//   1. the x extents are disjoint;  2. the y extents are disjoint;
//   3. P lies wholly behind Q's plane (criterion II of the lecture, seen from Q);
//   4. Q lies wholly in front of P's plane;
//   5. the projections are disjoint (separating axis; touching counts as disjoint).
// Otherwise, if Q lies wholly behind P's plane or P wholly in front of Q's, Q is moved ahead
// of P and marked; a marked Q that fails again closes a cycle, and a Q that satisfies neither
// order interpenetrates P: then one polygon is cut by the other's plane (P by Q's when that
// plane separates P's corners, else Q by P's) and the pieces rejoin the sorted list. Each cut
// has corners strictly on both sides, so the process ends; a budget of cuts guards it anyway.
#include "render/painter.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <string>

#include "kernel/core/error.h"
#include "render/internal/mesh_view.h"

namespace gestalt {
namespace {

// Depth tolerance for "on the plane" (normalized depth units, NDC range 2).
constexpr double kDepthEps = 1e-10;
// Pixel tolerance for "touching" projections.
constexpr double kPixelEps = 1e-9;

struct Poly {
  std::vector<Vec3> v;  // screen space, convex
  Vec3 plane;           // depth = plane.x x + plane.y y + plane.z
  double zmin, zmax, xmin, xmax, ymin, ymax;
  Color fill;
  std::uint32_t object, face;
  bool marked = false;
};

void Finish(Poly& p) {
  p.zmin = p.xmin = p.ymin = INFINITY;
  p.zmax = p.xmax = p.ymax = -INFINITY;
  for (const Vec3& q : p.v) {
    p.xmin = std::min(p.xmin, q.x()), p.xmax = std::max(p.xmax, q.x());
    p.ymin = std::min(p.ymin, q.y()), p.ymax = std::max(p.ymax, q.y());
    p.zmin = std::min(p.zmin, q.z()), p.zmax = std::max(p.zmax, q.z());
  }
}

// Signed depth of q behind p's plane (> 0: farther than the plane).
double Behind(const Poly& p, const Vec3& q) { return q.z() - (p.plane.x() * q.x() + p.plane.y() * q.y() + p.plane.z()); }

bool WhollyBehind(const Poly& a, const Poly& plane) {
  for (const Vec3& q : a.v)
    if (Behind(plane, q) < -kDepthEps) return false;
  return true;
}
bool WhollyInFront(const Poly& a, const Poly& plane) {
  for (const Vec3& q : a.v)
    if (Behind(plane, q) > kDepthEps) return false;
  return true;
}

// Separating-axis test on the edge normals of both convex polygons.
bool ProjectionsDisjoint(const Poly& a, const Poly& b) {
  for (const Poly* p : {&a, &b}) {
    const std::size_t n = p->v.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 e = (p->v[(i + 1) % n] - p->v[i]).head<2>();
      const Vec2 axis(-e.y(), e.x());
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (const Vec3& q : a.v) {
        const double t = axis.dot(q.head<2>());
        amin = std::min(amin, t), amax = std::max(amax, t);
      }
      for (const Vec3& q : b.v) {
        const double t = axis.dot(q.head<2>());
        bmin = std::min(bmin, t), bmax = std::max(bmax, t);
      }
      const double tol = kPixelEps * (1.0 + axis.norm());
      if (amax <= bmin + tol || bmax <= amin + tol) return true;
    }
  }
  return false;
}

// Does `plane` separate corners of `a` strictly (some behind, some in front)?
bool Cuts(const Poly& plane, const Poly& a) {
  bool front = false, back = false;
  for (const Vec3& q : a.v) {
    const double d = Behind(plane, q);
    front |= d < -kDepthEps;
    back |= d > kDepthEps;
  }
  return front && back;
}

// The two pieces of `a` on either side of `plane`'s plane.
std::pair<Poly, Poly> Split(const Poly& a, const Poly& plane) {
  Poly far = a, near = a;
  far.v.clear();
  near.v.clear();
  far.marked = near.marked = false;
  const std::size_t n = a.v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = a.v[i];
    const Vec3& q = a.v[(i + 1) % n];
    const double dp = Behind(plane, p), dq = Behind(plane, q);
    if (dp >= 0) far.v.push_back(p);
    if (dp <= 0) near.v.push_back(p);
    if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) {
      const Vec3 x = p + (dp / (dp - dq)) * (q - p);
      far.v.push_back(x);
      near.v.push_back(x);
    }
  }
  Finish(far);
  Finish(near);
  return {far, near};
}

Vec3 DepthPlane(const std::vector<Vec3>& v) {
  const Vec3 n = (v[1] - v[0]).cross(v[2] - v[0]);
  return {-n.x() / n.z(), -n.y() / n.z(), v[0].z() + (n.x() * v[0].x() + n.y() * v[0].y()) / n.z()};
}

}  // namespace

PainterResult Paint(const std::vector<const Mesh*>& objects, const Camera& camera, const PainterOptions& options) {
  PainterResult result;
  Drawing& d = result.drawing;
  d.width = camera.Width();
  d.height = camera.Height();
  const Mat4 clipFromWorld = camera.ClipFromWorld().Matrix();
  const Mat4 pixelFromClip = camera.PixelFromClip().Matrix();
  const Transform& cameraFromWorld = camera.CameraFromWorld();
  const Vec3 light = options.light.normalized();

  std::vector<Poly> polys;
  for (std::uint32_t o = 0; o < objects.size(); ++o) {
    const Mesh& mesh = *objects[o];
    mesh.CheckIndices("Paint");
    d.objects.push_back("object-" + std::to_string(o));
    const internal::MeshView view = internal::ViewMesh(mesh, camera);
    const Color base = o < options.objectFills.size() ? options.objectFills[o] : options.fill;
    if (o < options.objectTransparency.size() && !(options.objectTransparency[o] >= 0 && options.objectTransparency[o] <= 1))
      throw InvalidInput("Paint: transparency must lie in [0, 1], got " + std::to_string(options.objectTransparency[o]));
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
      if (view.degenerate[f] || view.facing[f] == 0) continue;
      if (options.cullBackFaces && view.cullBackFaces && view.facing[f] < 0) continue;
      const Triangle& t = mesh.triangles[f];
      // Near-plane clip (w + z >= 0) in homogeneous coordinates.
      Vec4 h[3];
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = mesh.positions[t[k]];
        h[k] = clipFromWorld * Vec4(p.x(), p.y(), p.z(), 1.0);
      }
      Poly poly;
      for (int k = 0; k < 3; ++k) {
        const Vec4& a = h[k];
        const Vec4& b = h[(k + 1) % 3];
        const double da = a.w() + a.z(), db = b.w() + b.z();
        std::vector<Vec4> out;
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (da / (da - db)) * (b - a));
        for (const Vec4& c : out) {
          if (!(c.w() > 0)) continue;
          const Vec4 ndc(c.x() / c.w(), c.y() / c.w(), c.z() / c.w(), 1.0);
          poly.v.push_back((pixelFromClip * ndc).head<3>());
        }
      }
      if (poly.v.size() < 3) continue;
      const double area = (poly.v[1] - poly.v[0]).head<2>().x() * (poly.v[2] - poly.v[0]).head<2>().y() -
                          (poly.v[1] - poly.v[0]).head<2>().y() * (poly.v[2] - poly.v[0]).head<2>().x();
      if (!(std::abs(area) > 0)) continue;
      poly.plane = DepthPlane(poly.v);
      if (!poly.plane.allFinite()) continue;
      // Flat shading, two-sided: the normal turned toward the eye.
      Vec3 n = cameraFromWorld.Normal(view.normals[f]).normalized();
      if (view.facing[f] < 0) n = -n;
      const double intensity = options.ambient + options.diffuse * std::max(0.0, n.dot(light));
      auto channel = [&](float c) { return static_cast<float>(std::min(1.0, c * intensity)); };
      const double transparency = o < options.objectTransparency.size() ? options.objectTransparency[o] : 0.0;
      poly.fill = {channel(base.r), channel(base.g), channel(base.b), static_cast<float>(1.0 - transparency)};
      poly.object = o;
      poly.face = f;
      Finish(poly);
      polys.push_back(std::move(poly));
    }
  }

  // The list, farthest first.
  auto farther = [](const Poly& a, const Poly& b) { return a.zmax > b.zmax; };
  std::sort(polys.begin(), polys.end(), farther);
  std::list<Poly> list(std::make_move_iterator(polys.begin()), std::make_move_iterator(polys.end()));
  const std::size_t budget = 16 * list.size() + 1024;
  auto insertSorted = [&](Poly p) {
    auto it = std::find_if(std::next(list.begin()), list.end(), [&](const Poly& q) { return q.zmax < p.zmax; });
    list.insert(it, std::move(p));
  };
  while (!list.empty()) {
    Poly& p = list.front();
    bool drawn = true;
    for (auto it = std::next(list.begin()); it != list.end(); ++it) {
      Poly& q = *it;
      if (q.zmax <= p.zmin + kDepthEps) break;  // sorted: no later Q overlaps in depth
      if (p.xmax <= q.xmin + kPixelEps || q.xmax <= p.xmin + kPixelEps) continue;
      if (p.ymax <= q.ymin + kPixelEps || q.ymax <= p.ymin + kPixelEps) continue;
      if (WhollyBehind(p, q) || WhollyInFront(q, p) || ProjectionsDisjoint(p, q)) continue;
      // P may hide part of Q: Q has to come first.
      drawn = false;
      const bool qFirst = WhollyBehind(q, p) || WhollyInFront(p, q);
      if (qFirst && !q.marked) {
        q.marked = true;
        list.splice(list.begin(), list, it);
        ++result.reorders;
      } else if (result.splits < budget && (Cuts(q, p) || Cuts(p, q))) {
        // A cycle (marked Q) or interpenetration: cut one by the other's plane.
        const bool cutP = Cuts(q, p);
        Poly victim = cutP ? p : q;
        const Poly& knife = cutP ? q : p;
        auto [far, near] = Split(victim, knife);
        if (cutP) list.pop_front();
        else list.erase(it);
        for (Poly* piece : {&far, &near})
          if (piece->v.size() >= 3) {
            piece->plane = victim.plane;
            if (list.empty() || list.front().zmax < piece->zmax) list.push_front(std::move(*piece));
            else insertSorted(std::move(*piece));
          }
        ++result.splits;
      } else {
        drawn = true;  // cannot be ordered within the budget: draw as is
        continue;
      }
      break;
    }
    if (drawn) {
      FilledPolygon out;
      for (const Vec3& q : p.v) out.points.push_back(q.head<2>());
      out.fill = p.fill;
      out.object = p.object;
      out.sourceFace = p.face;
      d.polygons.push_back(std::move(out));
      list.pop_front();
    }
  }
  return result;
}

}  // namespace gestalt
