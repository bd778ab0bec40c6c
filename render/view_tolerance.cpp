#include "render/view_tolerance.h"

#include <algorithm>
#include <cmath>

#include "kernel/core/error.h"
#include "render/clip.h"

namespace gestalt {
namespace {

double ToleranceAtDepth(const Camera& camera, double nearestDepth, double pixels) {
  if (!(pixels > 0) || !std::isfinite(pixels)) throw InvalidInput("ViewChordalTolerance: pixels must be positive");
  return pixels * camera.PixelSizeAtDepth(nearestDepth);
}

}  // namespace

double ViewChordalTolerance(const Camera& camera, const BBox& bounds, double pixels) {
  if (bounds.Empty()) throw InvalidInput("ViewChordalTolerance: the bounding box is empty");
  double nearest = INFINITY;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? bounds.max.x() : bounds.min.x(), (i & 2) ? bounds.max.y() : bounds.min.y(),
                      (i & 4) ? bounds.max.z() : bounds.min.z());
    nearest = std::min(nearest, camera.CameraDepth(corner));
  }
  return ToleranceAtDepth(camera, nearest, pixels);  // clamped to the near plane if perspective
}

double ViewChordalTolerance(const Camera& camera, const Vec3& centre, double radius, double pixels) {
  if (!(radius >= 0) || !centre.allFinite()) throw InvalidInput("ViewChordalTolerance: bad sphere");
  return ToleranceAtDepth(camera, camera.CameraDepth(centre) - radius, pixels);
}

Tolerance ViewTolerance(const Camera& camera, const BBox& bounds, double pixels) {
  Tolerance t;
  t.chordal = ViewChordalTolerance(camera, bounds, pixels);
  return t;
}

bool BoxInView(const Camera& camera, const BBox& bounds) {
  if (bounds.Empty()) return false;
  const Mat4 clipFromWorld = camera.ClipFromWorld().Matrix();
  unsigned all = ~0u;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? bounds.max.x() : bounds.min.x(), (i & 2) ? bounds.max.y() : bounds.min.y(),
                      (i & 4) ? bounds.max.z() : bounds.min.z());
    all &= ClipOutcode(clipFromWorld * corner.homogeneous());
  }
  return all == 0;
}

}  // namespace gestalt
