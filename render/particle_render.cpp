#include "render/particle_render.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

// The projector of a frame: pixel coordinates, and whether a point is in front of the eye.
struct Projector {
  Transform pixelFromWorld;
  const Camera* camera;
  bool InFront(const Vec3& p) const { return !camera->IsPerspective() || camera->CameraDepth(p) > camera->Near(); }
  Vec2 Pixel(const Vec3& p) const { return pixelFromWorld.Point(p).head<2>(); }
};

void Splat(Image& image, const Vec2& p, const Color& c, double w) {
  // Pixel (i, j) is centred at (i + 0.5, j + 0.5): bilinear weights to the four nearest centres.
  const double x = p.x() - 0.5, y = p.y() - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  if (!(std::abs(fx) < 1e9 && std::abs(fy) < 1e9)) return;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double ax = x - fx, ay = y - fy;
  const double weights[4] = {(1 - ax) * (1 - ay) * w, ax * (1 - ay) * w, (1 - ax) * ay * w, ax * ay * w};
  const int di[4] = {0, 1, 0, 1}, dj[4] = {0, 0, 1, 1};
  for (int q = 0; q < 4; ++q) {
    if (!image.Contains(i + di[q], j + dj[q])) continue;
    Color& px = image.At(i + di[q], j + dj[q]);
    px.r += static_cast<float>(c.r * weights[q]);
    px.g += static_cast<float>(c.g * weights[q]);
    px.b += static_cast<float>(c.b * weights[q]);
  }
}

}  // namespace

Color RampColor(const std::vector<Color>& ramp, double a) {
  if (ramp.empty()) throw InvalidInput("ParticleLook: the colour ramp is empty");
  if (ramp.size() == 1 || !(a > 0.0)) return ramp.front();
  if (a >= 1.0) return ramp.back();
  const double x = a * static_cast<double>(ramp.size() - 1);
  const auto i = static_cast<std::size_t>(x);
  const float f = static_cast<float>(x - static_cast<double>(i));
  const Color &p = ramp[i], &q = ramp[i + 1];
  return {p.r + f * (q.r - p.r), p.g + f * (q.g - p.g), p.b + f * (q.b - p.b), p.a + f * (q.a - p.a)};
}

std::size_t AccumulateParticles(Image& image, const ParticleFrame& frame, const Camera& camera, const ParticleLook& look) {
  if (image.Width() != camera.Width() || image.Height() != camera.Height()) {
    throw InvalidInput("AccumulateParticles: image " + std::to_string(image.Width()) + "x" + std::to_string(image.Height()) +
                       " does not match the camera's viewport " + std::to_string(camera.Width()) + "x" +
                       std::to_string(camera.Height()));
  }
  if (!(look.intensity >= 0.0) || !(look.pointSize >= 0.0)) throw InvalidInput("ParticleLook: negative intensity or point size");
  const Projector proj{camera.PixelFromWorld(), &camera};
  std::size_t samples = 0;
  for (const Particle& p : frame.particles) {
    const Color c = RampColor(look.ramp, p.age / p.lifetime);
    if (p.streak.size() < 2) {
      if (proj.InFront(p.state.position)) Splat(image, proj.Pixel(p.state.position), c, look.intensity * look.pointSize), ++samples;
      continue;
    }
    for (std::size_t i = 1; i < p.streak.size(); ++i) {
      if (!proj.InFront(p.streak[i - 1]) || !proj.InFront(p.streak[i])) continue;
      const Vec2 a = proj.Pixel(p.streak[i - 1]), b = proj.Pixel(p.streak[i]);
      const double len = (b - a).norm();
      if (!std::isfinite(len) || len > 1e5) continue;  // a segment across the eye plane's neighbourhood
      const int n = std::max(1, static_cast<int>(std::ceil(2.0 * len)));
      const double w = look.intensity * std::max(len, 1e-3) / n;
      for (int s = 0; s < n; ++s) Splat(image, a + ((s + 0.5) / n) * (b - a), c, w);
      samples += static_cast<std::size_t>(n);
    }
  }
  return samples;
}

Drawing ParticleDrawing(const ParticleFrame& frame, const Camera& camera, const ParticleLook& look) {
  Drawing d;
  d.width = camera.Width();
  d.height = camera.Height();
  const Projector proj{camera.PixelFromWorld(), &camera};
  std::uint32_t emitters = 0;
  for (const Particle& p : frame.particles) emitters = std::max(emitters, p.emitter + 1);
  for (std::uint32_t e = 0; e < emitters; ++e) d.objects.push_back("emitter-" + std::to_string(e));
  const double r = 0.5 * look.pointSize;
  for (const Particle& p : frame.particles) {
    if (p.streak.size() < 2) {
      if (!proj.InFront(p.state.position)) continue;
      const Vec2 c = proj.Pixel(p.state.position);
      d.lines.push_back({{c - Vec2(r, r), c + Vec2(r, r)}, LineKind::kVisible, EdgeClass::kCurve, p.emitter});
      d.lines.push_back({{c - Vec2(r, -r), c + Vec2(r, -r)}, LineKind::kVisible, EdgeClass::kCurve, p.emitter});
      continue;
    }
    Polyline line{{}, LineKind::kVisible, EdgeClass::kCurve, p.emitter};
    for (const Vec3& q : p.streak) {
      if (!proj.InFront(q)) {
        if (line.points.size() >= 2) d.lines.push_back(line);
        line.points.clear();
        continue;
      }
      line.points.push_back(proj.Pixel(q));
    }
    if (line.points.size() >= 2) d.lines.push_back(std::move(line));
  }
  return d;
}

}  // namespace gestalt
