// z-buffer (6.1.3): exact coverage, visibility, the fill rule, clipping before the divide.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "render/camera.h"
#include "render/zbuffer.h"
#include "tests/support/test_meshes.h"

namespace gestalt {
namespace {

int Covered(const ZBuffer& z) {
  int n = 0;
  for (int y = 0; y < z.Height(); ++y)
    for (int x = 0; x < z.Width(); ++x) n += z.TriangleAt(x, y) != ZBuffer::kNoTriangle;
  return n;
}

// Front view of the unit cube where the cube's image spans pixels [lo, lo + 30] in x and y.
Camera CubeFrontCamera(double lo, int n = 64) {
  Camera c = Camera::LookAt({0.5, -5, 0.5}, {0.5, 0, 0.5}, {0, 0, 1});
  const double unitsPerPixel = 1.0 / 30.0;
  const double left = -0.5 - lo * unitsPerPixel, top = 0.5 + lo * unitsPerPixel;
  c.OrthographicWindow({left, left + n * unitsPerPixel, top - n * unitsPerPixel, top}, 1, 10).Viewport(n, n);
  return c;
}

TEST(RasterZBuffer, UnitCubeFrontViewCoversTheSquareOfItsProjectedSize) {
  for (double lo : {10.3, 10.5, 10.0, 7.77}) {
    ZBuffer z(CubeFrontCamera(lo), {.keepColor = false});
    z.Draw(testing::UnitCube(), {}, {.shading = Shading::kNone});
    EXPECT_EQ(Covered(z), 30 * 30) << "cube image from pixel " << lo;
  }
  // with back-face culling only the front face's two triangles show
  ZBuffer z(CubeFrontCamera(10.3));
  z.Draw(testing::UnitCube(), Lighting::Headlight({0, -1, 0}, {0, 0, 1}), {.shading = Shading::kFlat, .cullBackFaces = true});
  EXPECT_EQ(Covered(z), 900);
  const std::uint32_t id = z.TriangleAt(25, 25);
  EXPECT_TRUE(id == 4 || id == 5);  // triangles {0,1,5} and {0,5,4} lie in y = 0
  EXPECT_NEAR(z.CameraDepth(25, 25), 5, 1e-9);
  EXPECT_TRUE(z.Occluded({0.5, 1, 0.5}, 1e-6));    // back face centre
  EXPECT_FALSE(z.Occluded({0.5, 0, 0.5}, 1e-6));   // front face centre
  EXPECT_FALSE(z.Occluded({5, 0, 0.5}, 1e-6));     // outside the image
}

TEST(RasterZBuffer, TheNearerOfTwoOverlappingTrianglesShowsInEitherOrder) {
  Mesh nearTri, farTri;
  nearTri.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  nearTri.triangles = {{0, 1, 2}};
  farTri.positions = {{-1, 1, -1}, {0, -1, -1}, {1, 1, -1}};
  farTri.triangles = {{0, 1, 2}};
  Camera c = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  c.Perspective(0.8, 1, 1, 20).Viewport(50, 50);
  for (bool nearFirst : {true, false}) {
    ZBuffer z(c);
    const Lighting l = Lighting::Headlight({0, 0, 1}, {0, 1, 0});
    const std::uint32_t a = z.Draw(nearFirst ? nearTri : farTri, l);
    const std::uint32_t b = z.Draw(nearFirst ? farTri : nearTri, l);
    const std::uint32_t nearId = nearFirst ? a : b, farId = nearFirst ? b : a;
    EXPECT_EQ(z.TriangleAt(25, 25), nearId);
    EXPECT_NEAR(z.CameraDepth(25, 25), 5, 1e-9);
    // near the top corners only the far triangle is there
    const Vec3 p = c.ToPixel({0.9, 0.9, -1});
    EXPECT_EQ(z.TriangleAt(int(p.x()), int(p.y())), farId);
  }
}

// Each pixel whose centre lies clearly inside the image of the unit square [0,1]^2 x {0}
// got exactly one fragment; clearly outside none; none got two.
void ExpectExactlyOnce(const ZBuffer& z) {
  const Camera& c = z.GetCamera();
  std::vector<Vec2> quad;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}) quad.push_back(c.ToPixel(p).head<2>());
  int inside = 0;
  for (int y = 0; y < z.Height(); ++y)
    for (int x = 0; x < z.Width(); ++x) {
      const Vec2 centre(x + 0.5, y + 0.5);
      double margin = INFINITY;  // signed distance to the quad's edges (positive inside)
      double sign = 0;
      for (int k = 0; k < 4; ++k) {
        const Vec2 e = quad[(k + 1) % 4] - quad[k];
        const double d = (e.x() * (centre.y() - quad[k].y()) - e.y() * (centre.x() - quad[k].x())) / e.norm();
        if (sign == 0) sign = d >= 0 ? 1 : -1;
        margin = std::min(margin, d * sign);
      }
      const int n = z.FragmentCount(x, y);
      ASSERT_LE(n, 1) << x << "," << y;
      if (margin > 0.01) {
        ASSERT_EQ(n, 1) << "crack at " << x << "," << y;
        ++inside;
      }
      if (margin < -0.01) {
        ASSERT_EQ(n, 0) << x << "," << y;
      }
    }
  EXPECT_GT(inside, 100);
}

Mesh JitteredGrid(int n, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      m.positions.push_back({(i + (border ? 0 : u(rng))) / n, (j + (border ? 0 : u(rng))) / n, 0});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      if ((i + j) % 2) {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({a, d, c});
      } else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({b, d, c});
      }
    }
  return m;
}

TEST(RasterZBuffer, SharedEdgesHaveNoCracksAndNoDoubleCoverage) {
  // Given a jittered grid of 2 x 24^2 triangles seen in perspective at an odd angle
  Camera c = Camera::LookAt({0.3, -0.7, 1.6}, {0.5, 0.5, 0}, {0, 0, 1});
  c.Perspective(0.9, 4.0 / 3.0, 0.1, 10).Viewport(160, 120);
  ZBuffer z(c, {.keepColor = false, .countFragments = true});
  z.Draw(JitteredGrid(24, 0.4, 7), {}, {.shading = Shading::kNone});
  ExpectExactlyOnce(z);
  // And a regular grid whose vertices and edges lie exactly on pixel centres
  Camera exact = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  exact.OrthographicWindow({-0.5 / 64, 1 + 0.5 / 64, 1 + 0.5 / 64 - 66.0 / 64, 1 + 0.5 / 64}, 1, 10).Viewport(66, 66);
  ZBuffer e(exact, {.keepColor = false, .countFragments = true});
  e.Draw(JitteredGrid(8, 0, 1), {}, {.shading = Shading::kNone});
  ExpectExactlyOnce(e);
  // 65 x 65 pixel centres lie in the closed square; the half-open rule keeps 64 x 64 of them
  EXPECT_EQ(Covered(e), 64 * 64);
}

TEST(RasterZBuffer, LongThinTrianglesFanWithoutGaps) {
  // A fan of 600 slivers from the corner (0, 0) to the far edges of the unit square
  Mesh m;
  m.positions.push_back({0, 0, 0});
  const int k = 300;
  for (int i = 0; i <= k; ++i) m.positions.push_back({1, double(i) / k, 0});
  for (int i = k - 1; i >= 0; --i) m.positions.push_back({double(i) / k, 1, 0});
  for (std::uint32_t i = 1; i + 1 < m.positions.size(); ++i) m.triangles.push_back({0, i, i + 1});
  Camera c = Camera::LookAt({0.5, 0.5, 3}, {0.5, 0.5, 0}, {0, 1, 0});
  c.Orthographic(0.55, 0.55, 1, 5).Viewport(97, 97);
  ZBuffer z(c, {.keepColor = false, .countFragments = true});
  z.Draw(m, {}, {.shading = Shading::kNone});
  ExpectExactlyOnce(z);
}

TEST(RasterZBuffer, DegenerateTrianglesCoverNothing) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 0, 3}, {3, 3, 3}, {1, 2, 0}};
  Camera c = Camera::LookAt({0.5, 0.5, 3}, {0.5, 0.5, 0}, {0, 1, 0});
  c.Orthographic(2, 2, 1, 5).Viewport(64, 64);
  ZBuffer z(c, {.countFragments = true});
  z.Draw(m, Lighting::Headlight({0, 0, 1}, {0, 1, 0}));
  EXPECT_EQ(Covered(z), 0);
  // and a NaN vertex is refused at the door
  m.positions[1].x() = NAN;
  EXPECT_ANY_THROW(z.Draw(m, {}));
}

TEST(RasterZBuffer, CameraInsideTheModelSeesTheWallsAllAround) {
  // Given the eye at the centre of the cube [-1, 1]^3 looking down -z, 90 degrees
  const Mesh cube = testing::UnitCube().Transformed(Transform::Scale(2) * Transform::Translate({-0.5, -0.5, -0.5}));
  Camera c = Camera::LookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  c.Perspective(std::numbers::pi / 2, 1, 0.05, 10).Viewport(64, 64);
  ZBuffer z(c);
  z.Draw(cube, Lighting::Headlight({0, 0, 1}, {0, 1, 0}));
  // then every pixel shows a wall; the one ahead at depth 1, the side walls nearer the border
  EXPECT_EQ(Covered(z), 64 * 64);
  EXPECT_NEAR(z.CameraDepth(32, 32), 1, 1e-9);
  EXPECT_NEAR(z.CameraDepth(0, 32), 1, 0.05);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_LE(z.CameraDepth(x, y), 1 + 1e-9);
  // from right next to a wall (inside the near distance of another) the picture is still whole
  Camera close = Camera::LookAt({0, 0, -0.99}, {0, 0, -2}, {0, 1, 0});
  close.Perspective(std::numbers::pi / 2, 1, 0.005, 10).Viewport(32, 32);
  ZBuffer zc(close, {.keepColor = false});
  zc.Draw(cube, {}, {.shading = Shading::kNone});
  EXPECT_EQ(Covered(zc), 32 * 32);
}

TEST(RasterZBuffer, TriangleThroughTheEyePlaneIsDrawnWhereItIsVisible) {
  // Given a floor triangle in y = -1 with one corner behind the eye (z = +5, w < 0)
  Mesh m;
  m.positions = {{-1, -1, -3}, {1, -1, -3}, {0, -1, 5}};
  m.triangles = {{0, 1, 2}};
  Camera c = Camera::LookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  c.Perspective(std::numbers::pi / 2, 1, 0.1, 10).Viewport(80, 80);
  ZBuffer z(c);
  z.Draw(m, Lighting::Headlight({0, 0, 1}, {0, 1, 0}));
  // then each covered pixel unprojects to a point of the triangle in front of the near plane
  int n = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x) {
      if (z.TriangleAt(x, y) == ZBuffer::kNoTriangle) continue;
      ++n;
      const Vec3 p = c.WorldFromPixel({x + 0.5, y + 0.5, z.Depth(x, y)});
      ASSERT_NEAR(p.y(), -1, 1e-3 * -p.z());  // depth from 1/256-pixel snapped vertices
      ASSERT_LE(p.z(), -0.1 + 1e-9);
      // inside the triangle: |x| <= (5 - z) / 8 in the floor plane
      ASSERT_LE(std::abs(p.x()), (5 - p.z()) / 8 + 1e-6);
      ASSERT_FALSE(std::isnan(z.GetImage().At(x, y).r));
    }
  // and it fills the lower part of the image: the rows below the horizon, near the middle
  EXPECT_GT(n, 400);
  EXPECT_NE(z.TriangleAt(40, 79), ZBuffer::kNoTriangle);
}

}  // namespace
}  // namespace gestalt
