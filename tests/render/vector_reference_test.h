// Test helpers for the vector renderer: cameras and an independent visibility reference (a
// ray cast from the eye to the 3D point against every triangle, fine for small meshes).
#pragma once

#include <cmath>
#include <vector>

#include "kernel/mesh/mesh.h"
#include "render/camera.h"
#include "render/hidden_line.h"

namespace gestalt::testing {

// Parallel camera looking at `target` from direction `towardEye`; `pixelsPerUnit` pixels per
// model unit in a size x size viewport (window half size = size / (2 pixelsPerUnit)).
inline Camera ParallelCamera(const Vec3& target, const Vec3& towardEye, int size, double pixelsPerUnit) {
  const Vec3 dir = towardEye.normalized();
  const Vec3 up = std::abs(dir.z()) > 0.9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
  const double half = size / (2.0 * pixelsPerUnit);
  Camera c = Camera::LookAt(target + 10.0 * dir, target, up);
  c.Orthographic(half, half, 0.5, 30.0).Viewport(size, size);
  return c;
}

inline Camera PerspectiveCamera(const Vec3& eye, const Vec3& target, int width, int height, double fovY = 0.8) {
  Camera c = Camera::LookAt(eye, target, std::abs((eye - target).normalized().z()) > 0.9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  c.Perspective(fovY, double(width) / height, 0.05, 100.0).Viewport(width, height);
  return c;
}

// The world point of a screen point (pixel x, pixel y, depth) of `camera`.
inline Vec3 WorldOfScreen(const Camera& camera, const Vec3& s) {
  return camera.WorldFromPixel(s);
}

// Ray from p toward the eye hits a triangle (t > eps of the ray length)?
inline bool PointHidden(const std::vector<const Mesh*>& objects, const Camera& camera, const Vec3& p) {
  const Vec3 dir = camera.IsPerspective() ? Vec3(camera.Eye() - p) : Vec3(-camera.Forward() * 100.0);
  const double tMax = 1.0;
  const double eps = 1e-9;
  for (const Mesh* m : objects) {
    for (const Triangle& t : m->triangles) {
      const Vec3& a = m->positions[t[0]];
      const Vec3 e1 = m->positions[t[1]] - a, e2 = m->positions[t[2]] - a;
      const Vec3 pv = dir.cross(e2);
      const double det = e1.dot(pv);
      if (std::abs(det) < 1e-300) continue;
      const double inv = 1.0 / det;
      const Vec3 tv = p - a;
      const double u = tv.dot(pv) * inv;
      if (u < 0 || u > 1) continue;
      const Vec3 qv = tv.cross(e1);
      const double v = dir.dot(qv) * inv;
      if (v < 0 || u + v > 1) continue;
      const double tt = e2.dot(qv) * inv;
      if (tt > eps * 100 && tt < tMax) return true;
    }
  }
  return false;
}

// Distance from point q to segment ab (2D).
inline double SegmentDistance(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((q - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d - q).norm();
}

struct Agreement {
  int agree = 0;
  int total = 0;
  double Ratio() const { return total ? double(agree) / total : 1.0; }
};

// Samples every hidden-line segment and checks its kind against `hiddenAt(world point)`, away
// from a `band`-pixel band around the projections of all feature edges other than its own.
template <typename Oracle>
Agreement CheckAgainst(const std::vector<const Mesh*>& objects, const Camera& camera,
                       const std::vector<ScreenSegment>& segments, Oracle&& hiddenAt, double band = 1.0) {
  std::vector<std::pair<Vec3, Vec3>> lines;
  for (const FeatureEdge& e : FeatureEdges(objects, camera)) lines.push_back({camera.ToPixel(e.a), camera.ToPixel(e.b)});
  Agreement r;
  for (const ScreenSegment& s : segments) {
    const double len = (s.b - s.a).head<2>().norm();
    const int n = std::max(2, static_cast<int>(len / 2.0));
    for (int i = 0; i < n; ++i) {
      const double t = (i + 0.5) / n;
      const Vec3 sp = s.a + t * (s.b - s.a);
      const Vec2 q(sp.x(), sp.y());
      // In the band: near any edge that does not contain this sample.
      bool nearOther = false;
      for (const std::pair<Vec3, Vec3>& line : lines) {
        const Vec3& a3 = line.first;
        const Vec3& b3 = line.second;
        const Vec2 a(a3.x(), a3.y()), b(b3.x(), b3.y());
        const double dist = SegmentDistance(q, a, b);
        if (dist >= band) continue;
        // Its own edge: on it at the same depth; then only its end points are in the band.
        const Vec2 d = b - a;
        const double u = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        const double depth = a3.z() + u * (b3.z() - a3.z());
        const bool own = dist <= 1e-6 && std::abs(depth - sp.z()) <= 1e-7;
        if (!own || (a - q).norm() < band || (b - q).norm() < band) { nearOther = true; break; }
      }
      if (nearOther) continue;
      ++r.total;
      const bool hidden = hiddenAt(WorldOfScreen(camera, sp));
      if (hidden == (s.kind == LineKind::kHidden)) ++r.agree;
    }
  }
  return r;
}

// The same against the ray-cast reference.
inline Agreement CheckAgainstRayCast(const std::vector<const Mesh*>& objects, const Camera& camera,
                                     const std::vector<ScreenSegment>& segments, double band = 1.0) {
  return CheckAgainst(objects, camera, segments, [&](const Vec3& p) { return PointHidden(objects, camera, p); }, band);
}

}  // namespace gestalt::testing
