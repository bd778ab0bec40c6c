#include "render/shadow_map.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "kernel/core/bbox.h"
#include "kernel/core/error.h"
#include "render/zbuffer.h"

namespace gestalt {
namespace {

// A spot whose cone is narrower than this gets one perspective map, wider ones the cube.
constexpr double kMaxSpotHalfAngle = 80.0 * std::numbers::pi / 180.0;

Vec3 UpFor(const Vec3& forward) {
  return std::abs(forward.normalized().z()) > 0.9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
}

}  // namespace

ShadowMap::ShadowMap(const Light& light, const std::vector<const Mesh*>& objects, const ShadowOptions& options)
    : light_(light), options_(options) {
  if (options.resolution < 1 || options.resolution > 8192)
    throw InvalidInput("ShadowMap: resolution must be 1 .. 8192, got " + std::to_string(options.resolution));
  if (options.pcf < 0 || options.pcf > 16) throw InvalidInput("ShadowMap: pcf must be 0 .. 16, got " + std::to_string(options.pcf));
  if (!(options.bias >= 0) || !std::isfinite(options.bias)) throw InvalidInput("ShadowMap: bias must be finite and >= 0");
  light_.shadow.reset();
  BBox box;
  for (const Mesh* m : objects) {
    m->CheckIndices("ShadowMap");
    box.Add(m->Bounds());
  }
  if (box.Empty()) throw InvalidInput("ShadowMap: the scene has no vertices");
  const Vec3 centre = 0.5 * (box.min + box.max);
  const double radius = std::max(0.5 * (box.max - box.min).norm(), 1e-300);
  const int n = options.resolution;
  std::vector<Camera> cameras;
  if (light.kind == Light::Kind::kDirectional) {
    const Vec3 d = light.direction.normalized();
    Camera c = Camera::LookAt(centre + 2 * radius * d, centre, UpFor(d));
    c.Orthographic(radius, radius, 0.5 * radius, 3.5 * radius).Viewport(n, n);
    cameras.push_back(c);
  } else {
    const double reach = (light.position - centre).norm() + radius;
    const double nearPlane = 1e-4 * reach, farPlane = 1.01 * reach;
    const bool spot = light.spotDirection.squaredNorm() > 0 && light.spotCone <= kMaxSpotHalfAngle;
    if (spot) {
      const Vec3 d = light.spotDirection.normalized();
      Camera c = Camera::LookAt(light.position, light.position + d, UpFor(d));
      c.Perspective(2 * light.spotCone, 1.0, nearPlane, farPlane).Viewport(n, n);
      cameras.push_back(c);
    } else {
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {1.0, -1.0}) {
          const Vec3 d = sign * Vec3::Unit(axis);
          Camera c = Camera::LookAt(light.position, light.position + d, UpFor(d));
          c.Perspective(std::numbers::pi / 2, 1.0, nearPlane, farPlane).Viewport(n, n);
          cameras.push_back(c);
        }
    }
  }
  for (const Camera& c : cameras) {
    ZBuffer z(c, {.keepColor = false});
    for (const Mesh* m : objects) z.Draw(*m, Lighting{}, {.shading = Shading::kNone});
    Map map{c, std::vector<double>(static_cast<std::size_t>(n) * n), 0.0, 0.0};
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) map.depth[static_cast<std::size_t>(y) * n + x] = z.CameraDepth(x, y);
    // The world size of a texel: from the pixel size at camera depth 1 (perspective) or anywhere.
    const Vec3 a = c.WorldFromPixel({0.0, 0.0, 0.0}), b = c.WorldFromPixel({1.0, 0.0, 0.0});
    if (c.IsPerspective()) map.texelPerDepth = (b - a).norm() / c.CameraDepth(a);
    else map.texel = (b - a).norm();
    maps_.push_back(std::move(map));
  }
}

double ShadowMap::Test(const Map& map, const Vec3& point, const Vec3& normal) const {
  const Camera& c = map.camera;
  const double size = c.IsPerspective() ? map.texelPerDepth * std::max(c.CameraDepth(point), 0.0) : map.texel;
  // Filtered tests look pcf texels aside, where a surface tilted to the light is nearer to it:
  // the offset grows by a texel and a half per texel of filter radius.
  const Vec3 q = point + (options_.bias + 1.5 * options_.pcf) * size * normal;
  const double depth = c.CameraDepth(q);
  if (!(depth > 0)) return 1.0;  // behind the light's map
  const Vec3 pixel = c.ToPixel(q);
  const int n = options_.resolution, r = options_.pcf;
  const int ix = static_cast<int>(std::floor(pixel.x())), iy = static_cast<int>(std::floor(pixel.y()));
  if (ix < -r || iy < -r || ix >= n + r || iy >= n + r) return 1.0;  // outside the map
  int lit = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const int x = std::clamp(ix + dx, 0, n - 1), y = std::clamp(iy + dy, 0, n - 1);
      lit += map.depth[static_cast<std::size_t>(y) * n + x] >= depth;  // nothing nearer to the light
    }
  return double(lit) / ((2 * r + 1) * (2 * r + 1));
}

double ShadowMap::Lit(const Vec3& point, const Vec3& normal) const {
  if (maps_.size() == 1) return Test(maps_[0], point, normal);
  // The cube: the face whose axis the direction from the light is nearest to.
  const Vec3 d = point - light_.position;
  int axis = 0;
  d.cwiseAbs().maxCoeff(&axis);
  return Test(maps_[2 * axis + (d[axis] >= 0 ? 0 : 1)], point, normal);
}

std::vector<Camera> ShadowMap::Cameras() const {
  std::vector<Camera> out;
  for (const Map& m : maps_) out.push_back(m.camera);
  return out;
}

Lighting WithShadows(Lighting lighting, const std::vector<const Mesh*>& objects, const ShadowOptions& options) {
  for (Light& light : lighting.lights) light.shadow = std::make_shared<const ShadowMap>(light, objects, options);
  return lighting;
}

}  // namespace gestalt
