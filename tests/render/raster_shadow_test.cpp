// Shadow maps (7.5.1) for directional, spot and point lights, hard and filtered, against the
// exact shadows of a box over a floor (its corners projected onto the floor from the light,
// the shadow their convex hull); Warn's flaps (7.2.6) and a shaded picture by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernel/mesh/primitives.h"
#include "render/shadow_map.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

Mesh Floor(double half) {
  Mesh m;
  m.positions = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

Mesh BoxAt(const Vec3& lo, const Vec3& hi) { return Box(hi - lo).Transformed(Transform::Translate(lo)); }

// The convex hull (counter-clockwise) of 2D points, by the monotone chain.
std::vector<Vec2> Hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance of q to the convex polygon's boundary: negative inside.
double SignedDistance(const std::vector<Vec2>& hull, const Vec2& q) {
  double inside = -INFINITY, edge = INFINITY;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()], d = b - a;
    const Vec2 outward(d.y(), -d.x());
    inside = std::max(inside, outward.normalized().dot(q - a));
    const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    edge = std::min(edge, (a + t * d - q).norm());
  }
  return inside <= 0 ? -edge : edge;
}

struct Check {
  int samples = 0, wrongFar = 0, penumbra = 0, penumbraFar = 0;
};

// Samples the floor on a grid: `lit(p)` against the exact shadow `hull`; a wrong answer counts
// only farther than `band` from the shadow's edge, as does a value strictly between 0 and 1.
template <typename Lit>
Check Compare(const std::vector<Vec2>& hull, double half, double band, Lit&& lit) {
  Check c;
  const int n = 240;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 q(-half + 2 * half * (i + 0.5) / n, -half + 2 * half * (j + 0.5) / n);
      const double v = lit(Vec3(q.x(), q.y(), 0));
      const double s = SignedDistance(hull, q);
      ++c.samples;
      const bool far = std::abs(s) > band;
      if (v > 0 && v < 1) {
        ++c.penumbra;
        c.penumbraFar += far;
      } else if (far && (v == 1) != (s > 0)) {
        ++c.wrongFar;
      }
    }
  return c;
}

std::vector<Vec3> Corners(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> out;
  for (int k = 0; k < 8; ++k) out.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  return out;
}

TEST(RasterShadow, DirectionalHardAndFilteredMatchTheExactShadow) {
  // Given a box floating over a floor and a directional light, when shadow-mapped hard and with
  // 3x3 and 5x5 filtering, then the floor is shadowed exactly inside the box's projection along
  // the light, except within a band of 3 texels (stretched by the light's slant) round its edge,
  // where the filtered maps have their penumbra.
  const Vec3 lo(-0.5, -0.4, 0.5), hi(0.5, 0.6, 1.2);
  const Mesh floor = Floor(3), box = BoxAt(lo, hi);
  Light light;
  light.direction = Vec3(0.35, -0.2, 1).normalized();
  std::vector<Vec2> shadow;
  for (const Vec3& p : Corners(lo, hi)) shadow.push_back((p - (p.z() / light.direction.z()) * light.direction).head<2>());
  const std::vector<Vec2> hull = Hull(shadow);
  for (int pcf : {0, 1, 2}) {
    const ShadowMap map(light, {&floor, &box}, {.resolution = 1024, .pcf = pcf});
    const double texel = 2 * 0.5 * Vec3(6, 6, 1.2).norm() / 1024;  // the map frames the scene's sphere
    const double band = (pcf + 3) * texel / light.direction.z();
    const Check c = Compare(hull, 3, band, [&](const Vec3& p) { return map.Lit(p, Vec3::UnitZ()); });
    std::printf("pcf %d: %d samples, %d wrong beyond %.3g of the edge, %d in penumbra (%d beyond)\n", pcf, c.samples, c.wrongFar,
                band, c.penumbra, c.penumbraFar);
    EXPECT_EQ(c.wrongFar, 0) << "pcf " << pcf;
    EXPECT_EQ(c.penumbraFar, 0) << "pcf " << pcf;
    if (pcf == 0) EXPECT_EQ(c.penumbra, 0);
    else EXPECT_GT(c.penumbra, 50);
  }
}

TEST(RasterShadow, SpotAndPointLightsMatchTheCentralProjection) {
  // Given a box near a light above the floor, when shadow-mapped for a spot light (one
  // perspective map) and a point light (six maps: the shadow crosses from the -z face to the
  // +x face at x - Lx = 3), then the shadow is the box projected from the light onto the floor.
  const Vec3 lo(1.0, -0.5, 1.5), hi(2.0, 0.5, 2.0);
  const Mesh floor = Floor(7), box = BoxAt(lo, hi);
  Light light;
  light.kind = Light::Kind::kPoint;
  light.position = Vec3(0.2, -0.1, 3.0);
  std::vector<Vec2> shadow;
  for (const Vec3& p : Corners(lo, hi)) {
    const Vec3 d = p - light.position;
    shadow.push_back((light.position - (light.position.z() / d.z()) * d).head<2>());
  }
  const std::vector<Vec2> hull = Hull(shadow);
  Light spot = light;
  spot.spotDirection = Vec3(0.5, 0, -1);
  spot.spotCone = 1.2;  // 69 degrees
  for (const Light& l : {spot, light}) {
    const ShadowMap map(l, {&floor, &box}, {.resolution = 1024, .pcf = 0});
    EXPECT_EQ(map.Cameras().size(), l.spotDirection.squaredNorm() > 0 ? 1u : 6u);
    // 3 texels where the shadow's edge falls (light 3 to 6 above and beside it), slanted by up
    // to a factor 2: 3 x 2 x 4.5 x 2 tan(half angle) / 1024.
    const double band = 3 * 2 * 4.5 * 2 * std::tan(l.spotDirection.squaredNorm() > 0 ? 1.2 : std::numbers::pi / 4) / 1024;
    const Check c = Compare(hull, 7, band, [&](const Vec3& p) {
      const Vec3 toLight = (l.position - p).normalized();
      return SpotFactor(l, toLight) > 0 ? map.Lit(p, Vec3::UnitZ()) : (SignedDistance(hull, p.head<2>()) > 0 ? 1.0 : 0.0);
    });
    std::printf("%s: %d samples, %d wrong beyond %.3g of the edge\n", map.Cameras().size() == 1 ? "spot" : "point",
                c.samples, c.wrongFar, band);
    EXPECT_EQ(c.wrongFar, 0);
  }
  double xmax = -INFINITY;
  for (const Vec2& p : hull) xmax = std::max(xmax, p.x());
  EXPECT_GT(xmax - light.position.x(), 3.0);  // the point light's shadow spans two cube faces
}

TEST(RasterShadow, FlapsAndAShadedFloorByHand) {
  // Given a floor lit by a directional light from straight above (ambient 0.2, diffuse 1) with
  // a box casting its shadow, when drawn by the z-buffer with Phong shading, then a floor pixel
  // in the shadow has the ambient 0.2 and one outside it 1.2 (clamped to 1); with flaps limiting
  // the light to x < 0, a lit-side pixel at x > 0 is ambient too.
  const Mesh floor = Floor(2), box = BoxAt(Vec3(-0.5, -0.5, 0.5), Vec3(0.5, 0.5, 1.0));
  Lighting lighting;
  lighting.ambient = Vec3(0.2, 0.2, 0.2);
  Light sun;
  sun.direction = Vec3(0, 0, 1);
  lighting.lights = {sun};
  const Material m{.ambient = Vec3::Ones(), .diffuse = Vec3::Constant(0.5), .specular = Vec3::Zero()};
  Camera c = Camera::LookAt({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(2, 2, 1, 20).Viewport(80, 80);
  auto pixel = [&](const Lighting& l, const Vec3& world) {
    ZBuffer z(c, {.background = {0, 0, 0, 1}});
    z.Draw(floor, l, {.shading = Shading::kPhong, .material = m});
    const Vec3 p = c.ToPixel(world);
    return z.GetImage().At(static_cast<int>(p.x()), static_cast<int>(p.y())).r;
  };
  // Seen from above the box hides its own shadow: look at the floor beside it, and under it
  // only with the box in the shadow map (not drawn).
  const Lighting shadowed = WithShadows(lighting, {&floor, &box}, {.resolution = 512, .pcf = 0});
  EXPECT_NEAR(pixel(shadowed, {0.1, 0.1, 0}), 0.2f, 1e-6);   // under the box: shadow
  EXPECT_NEAR(pixel(shadowed, {1.5, 1.5, 0}), 0.7f, 1e-6);   // beside it: 0.2 + 0.5
  EXPECT_NEAR(pixel(lighting, {0.1, 0.1, 0}), 0.7f, 1e-6);   // no shadow map: lit
  Lighting flapped = lighting;
  flapped.lights[0].flapHigh.x() = 0.0;
  EXPECT_NEAR(pixel(flapped, {1.5, 1.5, 0}), 0.2f, 1e-6);
  EXPECT_NEAR(pixel(flapped, {-1.5, 1.5, 0}), 0.7f, 1e-6);
  EXPECT_TRUE(InsideFlaps(flapped.lights[0], Vec3(-1, 5, 3)));
  EXPECT_FALSE(InsideFlaps(flapped.lights[0], Vec3(1e-9, 5, 3)));
}

}  // namespace
}  // namespace gestalt
