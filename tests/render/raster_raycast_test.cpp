// Visible-surface ray casting (6.1.1) with the BVH: the tree against brute force, the picture
// against the z-buffer (an independent scan conversion) and hand values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "kernel/mesh/primitives.h"
#include "render/bvh.h"
#include "render/raycast.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

// Moeller-Trumbore against every triangle: the nearest t in (0, inf).
double BruteForce(const Mesh& m, const Vec3& o, const Vec3& d) {
  double best = INFINITY;
  for (const Triangle& t : m.triangles) {
    const Vec3 a = m.positions[t[0]], e1 = m.positions[t[1]] - a, e2 = m.positions[t[2]] - a;
    const Vec3 p = d.cross(e2);
    const double det = e1.dot(p);
    if (det == 0) continue;
    const Vec3 s = o - a;
    const double u = s.dot(p) / det;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) / det;
    const double tt = e2.dot(q) / det;
    if (u >= 0 && v >= 0 && u + v <= 1 && tt > 0) best = std::min(best, tt);
  }
  return best;
}

TEST(RasterRaycast, BvhFindsWhatBruteForceFinds) {
  // Given 2000 random triangles in the unit cube and 3000 random rays, when cast, then the
  // tree's nearest hit is brute force's (the same t to rounding) and Any agrees.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  Mesh m;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) m.positions.push_back(c + 0.05 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    m.triangles.push_back({std::uint32_t(3 * i), std::uint32_t(3 * i + 1), std::uint32_t(3 * i + 2)});
  }
  const TriangleBvh bvh({&m});
  EXPECT_EQ(bvh.TriangleCount(), 2000u);
  int hits = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 o(u(rng) * 2 - 0.5, u(rng) * 2 - 0.5, -1);
    const Vec3 d = Vec3(u(rng) - 0.5, u(rng) - 0.5, 1).normalized();
    const double brute = BruteForce(m, o, d);
    const RayHit hit = bvh.Closest(o, d, 0, INFINITY);
    ASSERT_EQ(hit.Hit(), std::isfinite(brute)) << i;
    ASSERT_EQ(bvh.Any(o, d, 0, INFINITY), hit.Hit());
    if (!hit.Hit()) continue;
    ++hits;
    EXPECT_NEAR(hit.t, brute, 1e-12 * brute);
    EXPECT_FALSE(bvh.Any(o, d, 0, hit.t * (1 - 1e-9)));
  }
  EXPECT_GT(hits, 150);
}

TEST(RasterRaycast, CubeFromTheFrontHasTheHandDepthAndNormal) {
  // Given a unit cube centred at the origin seen from +z at distance 5 (parallel), when ray
  // cast, then every hit lies on the face z = 0.5 (camera depth 4.5) with normal (0, 0, 1).
  Camera c = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(1, 1, 1, 10).Viewport(64, 64);
  const Mesh cube = Box(Vec3(1, 1, 1), true);
  const RaycastImage r = Raycast({&cube}, c);
  int hits = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const std::size_t i = r.Index(x, y);
      const bool inside = std::abs((x + 0.5) / 32 - 1) < 0.5 && std::abs((y + 0.5) / 32 - 1) < 0.5;
      ASSERT_EQ(r.object[i] == 0, inside) << x << " " << y;
      if (!inside) continue;
      ++hits;
      EXPECT_NEAR(r.depth[i], 4.5, 1e-12);
      EXPECT_NEAR((r.normal[i] - Vec3(0, 0, 1)).norm(), 0.0, 1e-12);
    }
  EXPECT_EQ(hits, 32 * 32);
}

TEST(RasterRaycast, AgreesWithTheZBufferOnTrianglesAndDepth) {
  // Given two interpenetrating spheres in perspective, when ray cast and scan converted, then
  // the visible triangle agrees on all pixels but those on triangle edges (where the two
  // methods may pick either neighbour); where they agree the ray cast's depth is that of the
  // pixel ray meeting the triangle's plane (computed here) to 1e-9, and the z-buffer's within
  // 2e-3 of it (it snaps corners to 1/256 pixel and interpolates depth in the image).
  const Mesh a = Sphere(1.0, Tolerance::Chordal(3e-3)).mesh;
  const Mesh b = a.Transformed(Transform::Translate({0.9, 0.3, 0.2}));
  Camera c = Camera::LookAt({1.5, -4, 2.5}, {0.45, 0.1, 0.1}, {0, 0, 1});
  c.Perspective(0.7, 1.0, 0.5, 20).Viewport(200, 200);
  const RaycastImage r = Raycast({&a, &b}, c);
  ZBuffer z(c, {.keepColor = false});
  z.Draw(a, {}, {.shading = Shading::kNone});
  z.Draw(b, {}, {.shading = Shading::kNone});
  int covered = 0, same = 0, mismatchedCoverage = 0, close = 0;
  double worst = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      const std::size_t i = r.Index(x, y);
      const std::uint32_t id = z.TriangleAt(x, y);
      const bool zHit = id != ZBuffer::kNoTriangle, rHit = r.object[i] != RaycastImage::kNone;
      if (zHit != rHit) {
        ++mismatchedCoverage;
        continue;
      }
      if (!rHit) continue;
      ++covered;
      const std::uint32_t rid = r.object[i] == 0 ? r.triangle[i] : std::uint32_t(a.triangles.size()) + r.triangle[i];
      if (rid != id) continue;
      ++same;
      const Mesh& m = r.object[i] == 0 ? a : b;
      const Triangle& t = m.triangles[r.triangle[i]];
      const Vec3 p0 = m.positions[t[0]], n = (m.positions[t[1]] - p0).cross(m.positions[t[2]] - p0);
      const Vec3 o = c.WorldFromPixel({x + 0.5, y + 0.5, -1}), d = c.WorldFromPixel({x + 0.5, y + 0.5, 1}) - o;
      const double plane = c.CameraDepth(o + (n.dot(p0 - o) / n.dot(d)) * d);
      EXPECT_NEAR(r.depth[i], plane, 1e-9 * plane);
      const double e = std::abs(z.CameraDepth(x, y) - plane);
      worst = std::max(worst, e);
      close += e <= 2e-3;
    }
  std::printf("covered %d, same triangle %d (%.2f%%), coverage differs at %d pixels; z-buffer depth worst %.2g\n",
              covered, same, 100.0 * same / covered, mismatchedCoverage, worst);
  EXPECT_EQ(close, same);
  EXPECT_GT(covered, 10000);
  EXPECT_GT(double(same) / covered, 0.97);
  EXPECT_LT(mismatchedCoverage, covered / 200);
}

}  // namespace
}  // namespace gestalt
