// Clipping (lecture chapter 5): 2D segments and polygons, 3D in homogeneous coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "render/camera.h"
#include "render/clip.h"

namespace gestalt {
namespace {

double Area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * a;
}

void ExpectSegment(const std::optional<ClippedSegment2>& s, const Vec2& a, const Vec2& b) {
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR((s->a - a).norm(), 0, 1e-12) << s->a.transpose();
  EXPECT_NEAR((s->b - b).norm(), 0, 1e-12) << s->b.transpose();
}

TEST(RasterClip, CohenSutherlandAndLiangBarskyMatchHandCases) {
  const ClipRect w{-1, -1, 1, 1};
  for (auto clip : {ClipSegmentCohenSutherland, ClipSegmentLiangBarsky}) {
    ExpectSegment(clip({-0.5, 0}, {0.5, 0.5}, w), {-0.5, 0}, {0.5, 0.5});      // inside
    EXPECT_FALSE(clip({-3, 2}, {3, 2}, w).has_value());                         // above
    EXPECT_FALSE(clip({-3, 0}, {0, 3}, w).has_value());                         // misses the corner
    ExpectSegment(clip({-2, -2}, {2, 2}, w), {-1, -1}, {1, 1});                 // through two corners
    ExpectSegment(clip({-2, 0}, {0, 2}, w), {-1, 1}, {-1, 1});                  // touches a corner
    ExpectSegment(clip({1, -2}, {1, 2}, w), {1, -1}, {1, 1});                   // on the east edge
    ExpectSegment(clip({-5, -1}, {5, -1}, w), {-1, -1}, {1, -1});               // on the south edge
    EXPECT_FALSE(clip({1.5, -2}, {1.5, 2}, w).has_value());                     // parallel outside
    ExpectSegment(clip({0, 0}, {3, 0.5}, w), {0, 0}, {1, 1.0 / 6.0});           // leaves east
    const auto s = clip({-3, 0}, {3, 0}, w);
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->t0, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(s->t1, 2.0 / 3.0, 1e-15);
  }
}

TEST(RasterClip, CohenSutherlandAndLiangBarskyAgreeOnRandomSegments) {
  std::mt19937 rng(20240605);
  std::uniform_real_distribution<double> u(-3, 3);
  const ClipRect w{-1, -0.5, 1.5, 2};
  int visible = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec2 a(u(rng), u(rng)), b(u(rng), u(rng));
    if (i % 10 == 0) a.x() = w.xMax;  // some on a window line
    const auto cs = ClipSegmentCohenSutherland(a, b, w);
    const auto lb = ClipSegmentLiangBarsky(a, b, w);
    ASSERT_EQ(cs.has_value(), lb.has_value()) << a.transpose() << " " << b.transpose();
    if (!cs) continue;
    ++visible;
    EXPECT_NEAR((cs->a - lb->a).norm(), 0, 1e-12);
    EXPECT_NEAR((cs->b - lb->b).norm(), 0, 1e-12);
    EXPECT_NEAR(cs->t0, lb->t0, 1e-12);
    EXPECT_NEAR(cs->t1, lb->t1, 1e-12);
    for (const Vec2& p : {cs->a, cs->b}) {
      EXPECT_TRUE(p.x() >= w.xMin && p.x() <= w.xMax && p.y() >= w.yMin && p.y() <= w.yMax);
    }
  }
  EXPECT_GT(visible, 4000);
}

TEST(RasterClip, SutherlandHodgmanTriangleAgainstRectangleHasTheKnownArea) {
  // The triangle (0,0) (4,0) (0,4) cut by [1,3]^2 leaves the triangle (1,1) (3,1) (1,3): area 2
  const std::vector<Vec2> tri = {{0, 0}, {4, 0}, {0, 4}};
  const std::vector<Vec2> out = ClipPolygon(tri, {1, 1, 3, 3});
  EXPECT_NEAR(Area(out), 2.0, 1e-12);
  EXPECT_EQ(out.size(), 3u);
  // wholly inside: unchanged area; wholly outside: empty; containing the window: the window
  EXPECT_NEAR(Area(ClipPolygon(tri, {-1, -1, 5, 5})), 8.0, 1e-12);
  EXPECT_TRUE(ClipPolygon(tri, {5, 5, 6, 6}).empty());
  EXPECT_NEAR(Area(ClipPolygon({{-10, -10}, {10, -10}, {10, 10}, {-10, 10}}, {0, 0, 1, 2})), 2.0, 1e-12);
}

TEST(RasterClip, HomogeneousClippingKeepsTheFinitePartOfAnEdgeThroughTheEyePlane) {
  // Given a perspective camera at the origin looking down -z, near 1, far 10, 90 degrees
  Camera c = Camera::LookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  c.Perspective(std::numbers::pi / 2, 1, 1, 10).Viewport(100, 100);
  const Transform clipFromWorld = c.ClipFromWorld();
  // an edge from behind the eye (3, 0, 2) to (-3, 0, -4) crosses the eye plane at x = 1, w = 0
  const Vec3 a(3, 0, 2), b(-3, 0, -4);
  const Vec4 ha = clipFromWorld.Homogeneous(a.homogeneous());
  const Vec4 hb = clipFromWorld.Homogeneous(b.homogeneous());
  EXPECT_LT(ha.w(), 0);
  const auto s = ClipSegmentHomogeneous(ha, hb);
  ASSERT_TRUE(s.has_value());
  // then the visible part starts on the near plane z = -1 (t = 1/2) and ends at b
  EXPECT_NEAR(s->t0, 0.5, 1e-12);
  EXPECT_NEAR(s->t1, 1.0, 1e-12);
  const Vec3 start = s->a.head<3>() / s->a.w();
  EXPECT_TRUE(start.allFinite());
  EXPECT_NEAR(start.z(), -1, 1e-12);  // NDC near plane
  EXPECT_NEAR(c.WorldFromPixel(c.PixelFromClip().Point(start)).z(), -1, 1e-9);
  // an edge wholly behind the eye, and one exactly in the eye plane, are invisible
  EXPECT_FALSE(ClipSegmentHomogeneous(clipFromWorld.Homogeneous(Vec4(0, 0, 1, 1)),
                                      clipFromWorld.Homogeneous(Vec4(1, 1, 3, 1))).has_value());
  EXPECT_FALSE(ClipSegmentHomogeneous(clipFromWorld.Homogeneous(Vec4(-1, 0, 0, 1)),
                                      clipFromWorld.Homogeneous(Vec4(1, 0, 0, 1))).has_value());
  // the same triangle with polygon clipping: every vertex finite and in the volume
  const Vec4 hc = clipFromWorld.Homogeneous(Vec4(-3, 1, -4, 1));
  std::vector<ClipVertex> poly = {{ha, {1, 0, 0}}, {hb, {0, 1, 0}}, {hc, {0, 0, 1}}};
  poly = ClipPolygonHomogeneous(poly);
  ASSERT_GE(poly.size(), 3u);
  for (const ClipVertex& v : poly) {
    EXPECT_GT(v.position.w(), 0);
    for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(v.position[i]), v.position.w() * (1 + 1e-12));
    EXPECT_NEAR(v.weights.sum(), 1, 1e-12);
    // the weights reproduce the clipped point from the original corners
    const Vec4 fromWeights = v.weights[0] * ha + v.weights[1] * hb + v.weights[2] * hc;
    EXPECT_NEAR((fromWeights - v.position).norm(), 0, 1e-9);
  }
}

TEST(RasterClip, SharedEdgesAreCutAtIdenticalPoints) {
  // Two triangles sharing the edge p-q, listed in opposite directions, cut by the x = w plane
  const Vec4 p(-0.5, -0.3, 0.1, 1), q(2.5, 0.7, 0.2, 1.3);
  const Vec4 r(0.1, 0.9, 0.0, 1), s(0.2, -0.9, 0.3, 1);
  const auto a = ClipPolygonHomogeneous({{p, {1, 0, 0}}, {q, {0, 1, 0}}, {r, {0, 0, 1}}});
  const auto b = ClipPolygonHomogeneous({{q, {1, 0, 0}}, {p, {0, 1, 0}}, {s, {0, 0, 1}}});
  int shared = 0;
  for (const ClipVertex& u : a)
    for (const ClipVertex& v : b) shared += u.position == v.position;
  EXPECT_EQ(shared, 2);  // p and the cut point on p-q, bit for bit
}

}  // namespace
}  // namespace gestalt
