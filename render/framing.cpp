#include "render/framing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "kernel/core/error.h"

namespace gestalt {

Vec3 ViewDirection(StandardView view) {
  switch (view) {
    case StandardView::kFront: return {0, -1, 0};
    case StandardView::kBack: return {0, 1, 0};
    case StandardView::kTop: return {0, 0, 1};
    case StandardView::kBottom: return {0, 0, -1};
    case StandardView::kRight: return {1, 0, 0};
    case StandardView::kLeft: return {-1, 0, 0};
    case StandardView::kIso: return Vec3(1, -1, 1).normalized();
  }
  throw InvalidInput("ViewDirection: unknown view");
}

Vec3 ParseViewDirection(const std::string& text) {
  static const std::array<std::pair<const char*, StandardView>, 7> kNames = {{{"front", StandardView::kFront},
      {"back", StandardView::kBack}, {"top", StandardView::kTop}, {"bottom", StandardView::kBottom},
      {"right", StandardView::kRight}, {"left", StandardView::kLeft}, {"iso", StandardView::kIso}}};
  for (const auto& [name, view] : kNames)
    if (text == name) return ViewDirection(view);
  std::istringstream in(text);
  Vec3 d;
  char c1 = 0, c2 = 0;
  if (in >> d.x() >> c1 >> d.y() >> c2 >> d.z() && c1 == ',' && c2 == ',' && (in >> std::ws).eof() && d.allFinite() &&
      d.norm() > 0) {
    return d.normalized();
  }
  throw InvalidInput("view '" + text + "': expected front, back, top, bottom, right, left, iso or x,y,z (not all zero)");
}

Vec3 UpForViewDirection(const Vec3& towardEye) {
  const Vec3 d = towardEye.normalized();
  return std::abs(d.z()) > 1 - 1e-9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
}

Camera FrameBox(const BBox& bounds, const Vec3& towardEye, int width, int height, const FrameOptions& options) {
  if (bounds.Empty()) throw InvalidInput("FrameBox: the bounding box is empty");
  if (!towardEye.allFinite() || !(towardEye.norm() > 0)) throw InvalidInput("FrameBox: the view direction is zero");
  if (width <= 0 || height <= 0) throw InvalidInput("FrameBox: width and height must be positive");
  if (!(options.margin >= 0 && options.margin < 0.5)) throw InvalidInput("FrameBox: margin must lie in [0, 0.5)");
  const Vec3 dir = towardEye.normalized();
  const Vec3 centre = bounds.Center();
  const double radius = std::max(0.5 * bounds.Diagonal(), 1e-9 * std::max(1.0, centre.norm()));
  const double grow = 1.0 / (1.0 - 2.0 * options.margin);
  if (options.perspective) {
    if (!(options.fovY > 0 && options.fovY < std::numbers::pi)) throw InvalidInput("FrameBox: fovY must lie in (0, pi)");
    const double aspect = double(width) / height;
    const double halfY = 0.5 * options.fovY;
    const double halfX = std::atan(std::tan(halfY) * aspect);
    const double half = std::min(halfX, halfY);
    // The sphere of radius r at distance d subtends asin(r / d); shrink the angle by the margin.
    const double d = radius * grow / std::sin(half);
    Camera c = Camera::LookAt(centre + d * dir, centre, UpForViewDirection(dir));
    c.Perspective(options.fovY, aspect, std::max(d - 1.01 * radius, 1e-3 * d), d + 1.01 * radius);
    c.Viewport(width, height);
    return c;
  }
  const double distance = 2.0 * radius;
  Camera c = Camera::LookAt(centre + distance * dir, centre, UpForViewDirection(dir));
  BBox inCamera;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? bounds.max.x() : bounds.min.x(), (i & 2) ? bounds.max.y() : bounds.min.y(),
                      (i & 4) ? bounds.max.z() : bounds.min.z());
    inCamera.Add(c.CameraFromWorld().Point(corner));
  }
  const double floor = 1e-9 * radius;
  const double hu = 0.5 * std::max(inCamera.max.x() - inCamera.min.x(), floor) * grow;
  const double hv = 0.5 * std::max(inCamera.max.y() - inCamera.min.y(), floor) * grow;
  const double cu = 0.5 * (inCamera.max.x() + inCamera.min.x()), cv = 0.5 * (inCamera.max.y() + inCamera.min.y());
  // Camera depth is -z; keep a little slack so faces on the box do not touch the planes.
  const double slack = 0.01 * radius;
  c.OrthographicWindow({cu - hu, cu + hu, cv - hv, cv + hv}, -inCamera.max.z() - slack, -inCamera.min.z() + slack);
  c.Viewport(width, height);
  return c;
}

}  // namespace gestalt
