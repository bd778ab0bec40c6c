#include "render/raycast.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "kernel/mesh/crease_normals.h"
#include "render/bvh.h"
#include "render/color_model.h"
#include "render/internal/parallel.h"

namespace gestalt {

RaycastImage Raycast(const std::vector<const Mesh*>& objects, const Camera& camera, const RaycastOptions& options) {
  const TriangleBvh bvh(objects);
  std::vector<std::vector<std::array<Vec3, 3>>> corners;
  for (const Mesh* m : objects) corners.push_back(CreaseCornerNormals(*m));
  RaycastImage out;
  out.width = camera.Width();
  out.height = camera.Height();
  const std::size_t n = static_cast<std::size_t>(out.width) * out.height;
  out.depth.assign(n, INFINITY);
  out.normal.assign(n, Vec3::Zero());
  out.object.assign(n, RaycastImage::kNone);
  out.triangle.assign(n, RaycastImage::kNone);
  const Transform& cameraFromWorld = camera.CameraFromWorld();
  internal::ParallelChunks(out.height, 8, internal::ThreadsFor(out.height, 8, options.threads),
                           [&](unsigned, std::size_t, std::size_t begin, std::size_t end) {
    for (int y = static_cast<int>(begin); y < static_cast<int>(end); ++y)
      for (int x = 0; x < out.width; ++x) {
        // The pixel's ray from the near to the far plane, t in [0, 1] across the view volume.
        const Vec3 nearPoint = camera.WorldFromPixel({x + 0.5, y + 0.5, -1.0});
        const Vec3 farPoint = camera.WorldFromPixel({x + 0.5, y + 0.5, 1.0});
        const Vec3 dir = farPoint - nearPoint;
        const RayHit hit = bvh.Closest(nearPoint, dir, 0.0, 1.0);
        if (!hit.Hit()) continue;
        const std::size_t i = out.Index(x, y);
        const Vec3 p = nearPoint + hit.t * dir;
        const std::array<Vec3, 3>& c = corners[hit.object][hit.triangle];
        Vec3 normal = ((1 - hit.u - hit.v) * c[0] + hit.u * c[1] + hit.v * c[2]);
        const Mesh& m = *objects[hit.object];
        const Triangle& t = m.triangles[hit.triangle];
        const Vec3 face = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
        if (face.dot(dir) > 0) normal = -normal;  // two-sided: toward the eye
        if (normal.squaredNorm() == 0) normal = face.dot(dir) > 0 ? Vec3(-face) : face;
        out.depth[i] = camera.CameraDepth(p);
        out.normal[i] = cameraFromWorld.Normal(normal).normalized();
        out.object[i] = hit.object;
        out.triangle[i] = hit.triangle;
      }
  });
  return out;
}

Image RaycastImage::DepthImage() const {
  Image image(width, height, Color{1, 1, 1, 1});
  double lo = INFINITY, hi = -INFINITY;
  for (double d : depth)
    if (std::isfinite(d)) lo = std::min(lo, d), hi = std::max(hi, d);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double d = depth[Index(x, y)];
      if (!std::isfinite(d)) continue;
      const double t = hi > lo ? (d - lo) / (hi - lo) : 0.0;
      image.At(x, y) = Color::Gray(static_cast<float>(0.95 - 0.75 * t));
    }
  return image;
}

Image RaycastImage::NormalImage() const {
  Image image(width, height, Color{1, 1, 1, 1});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (object[Index(x, y)] == kNone) continue;
      const Vec3 c = 0.5 * (normal[Index(x, y)] + Vec3::Ones());
      image.At(x, y) = {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()), 1.0f};
    }
  return image;
}

Image RaycastImage::ObjectImage(const std::vector<Color>& colors) const {
  Image image(width, height, Color{1, 1, 1, 1});
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint32_t o = object[Index(x, y)];
      if (o != kNone) image.At(x, y) = o < colors.size() ? colors[o] : ObjectColor(o);
    }
  return image;
}

}  // namespace gestalt
