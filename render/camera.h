// Camera: the viewing pipeline as 4x4 homogeneous matrices (lecture chapter 4).
//
// clipFromWorld = projection * cameraFromWorld; after the divide by w, x and y lie in
// [-1, 1] inside the view volume and z carries depth (-1 near, +1 far). The viewport maps
// [-1, 1]^2 to pixels with y down, keeping the aspect ratio of the window (4.1).
#pragma once

#include "kernel/core/transform.h"
#include "kernel/core/vec.h"

namespace gestalt {

class Camera {
 public:
  // Look from `eye` toward `target`; `up` need not be perpendicular to the view direction but
  // must not be parallel to it (throws InvalidInput).
  static Camera LookAt(const Vec3& eye, const Vec3& target, const Vec3& up);

  // Parallel projection of the window [-halfWidth, halfWidth] x [-halfHeight, halfHeight]
  // (camera units), depth range [near, far] along the view direction.
  Camera& Orthographic(double halfWidth, double halfHeight, double near, double far);
  // Perspective projection with a vertical field of view (radians) and width / height aspect.
  Camera& Perspective(double fovY, double aspect, double near, double far);
  // Output size in pixels; the window is widened in x or y to keep its aspect ratio.
  Camera& Viewport(int width, int height);

  const Transform& CameraFromWorld() const { return cameraFromWorld_; }
  Transform ClipFromWorld() const { return projection_ * cameraFromWorld_; }
  // Pixel coordinates (x right, y down) and depth in [-1, 1] of a world point.
  Vec3 ToPixel(const Vec3& world) const;
  int Width() const { return width_; }
  int Height() const { return height_; }
  bool IsPerspective() const { return perspective_; }

 private:
  Transform cameraFromWorld_;
  Transform projection_;
  bool perspective_ = false;
  int width_ = 800;
  int height_ = 600;
};

}  // namespace gestalt
