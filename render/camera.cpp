#include "render/camera.h"

#include <cmath>

#include "kernel/core/error.h"

namespace gestalt {

Camera Camera::LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 forward = target - eye;
  const Vec3 side = forward.cross(up);
  if (!(forward.norm() > 0.0) || !(side.norm() > 1e-12 * forward.norm() * up.norm())) {
    throw InvalidInput("Camera::LookAt: eye equals target, or up is parallel to the view direction");
  }
  // Camera frame: x right, y up, looking down -z (the lecture's standard projection).
  const Vec3 z = -forward.normalized();
  const Vec3 x = side.normalized();
  const Vec3 y = z.cross(x);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = x.transpose();
  m.block<1, 3>(1, 0) = y.transpose();
  m.block<1, 3>(2, 0) = z.transpose();
  m.block<3, 1>(0, 3) = -(m.block<3, 3>(0, 0) * eye);
  Camera c;
  c.cameraFromWorld_ = Transform::FromMatrix(m);
  c.Orthographic(1, 1, 0.1, 100);
  return c;
}

Camera& Camera::Orthographic(double halfWidth, double halfHeight, double near, double far) {
  if (!(halfWidth > 0) || !(halfHeight > 0) || !(far > near)) {
    throw InvalidInput("Camera::Orthographic: window half sizes must be positive and far > near");
  }
  Mat4 m = Mat4::Identity();
  m(0, 0) = 1.0 / halfWidth;
  m(1, 1) = 1.0 / halfHeight;
  m(2, 2) = -2.0 / (far - near);
  m(2, 3) = -(far + near) / (far - near);
  projection_ = Transform::FromMatrix(m);
  perspective_ = false;
  return *this;
}

Camera& Camera::Perspective(double fovY, double aspect, double near, double far) {
  if (!(fovY > 0 && fovY < M_PI) || !(aspect > 0) || !(near > 0) || !(far > near)) {
    throw InvalidInput("Camera::Perspective: need 0 < fovY < pi, aspect > 0 and 0 < near < far");
  }
  const double f = 1.0 / std::tan(0.5 * fovY);
  Mat4 m = Mat4::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = -(far + near) / (far - near);
  m(2, 3) = -2.0 * far * near / (far - near);
  m(3, 2) = -1.0;
  projection_ = Transform::FromMatrix(m);
  perspective_ = true;
  return *this;
}

Camera& Camera::Viewport(int width, int height) {
  if (width <= 0 || height <= 0) throw InvalidInput("Camera::Viewport: width and height must be positive");
  width_ = width;
  height_ = height;
  return *this;
}

Vec3 Camera::ToPixel(const Vec3& world) const {
  const Vec3 ndc = ClipFromWorld().Point(world);
  // Keep the aspect ratio: the shorter side of the viewport spans [-1, 1].
  const double s = 0.5 * std::min(width_, height_);
  return {0.5 * width_ + s * ndc.x(), 0.5 * height_ - s * ndc.y(), ndc.z()};
}

}  // namespace gestalt
