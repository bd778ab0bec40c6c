#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

void CheckWindow(const ViewWindow& w, double near, double far, const char* where) {
  if (!(w.right > w.left) || !(w.top > w.bottom) || !(far > near) || !std::isfinite(w.left + w.right + w.top + w.bottom + near + far)) {
    throw InvalidInput(std::string(where) + ": the window must have right > left, top > bottom and far > near (all finite)");
  }
}

}  // namespace

// 4.2.3: the (u, v, n) frame with n toward the eye, v the projection of `up`, u = v x n; the
// rows of M_k^T and the translation -M_k^T a put the eye at the origin.
Camera Camera::LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 forward = target - eye;
  const Vec3 side = forward.cross(up);
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite() || !(forward.norm() > 0.0) ||
      !(side.norm() > 1e-12 * forward.norm() * up.norm())) {
    throw InvalidInput("Camera::LookAt: eye equals target, or up is parallel to the view direction");
  }
  const Vec3 n = -forward.normalized();
  const Vec3 u = side.normalized();
  const Vec3 v = n.cross(u);
  Mat4 m = Mat4::Identity();
  m.block<1, 3>(0, 0) = u.transpose();
  m.block<1, 3>(1, 0) = v.transpose();
  m.block<1, 3>(2, 0) = n.transpose();
  m.block<3, 1>(0, 3) = -(m.block<3, 3>(0, 0) * eye);
  Camera c;
  c.cameraFromWorld_ = Transform::FromMatrix(m);
  c.Orthographic(1, 1, 0.1, 100);
  return c;
}

Camera Camera::FromMatrices(const Transform& cameraFromWorld, const Transform& clipFromCamera, bool perspective) {
  Camera c;
  c.cameraFromWorld_ = cameraFromWorld;
  c.explicitProjection_ = clipFromCamera;
  c.perspective_ = perspective;
  c.aspectMode_ = AspectMode::kStretch;
  // Depth range: where camera points on the axis reach NDC z = -1 and +1 (for reporting only).
  const Mat4& inv = clipFromCamera.InverseMatrix();
  const auto depthAt = [&](double z) {
    const Vec4 p = inv * Vec4(0, 0, z, 1);
    return -p.z() / p.w();
  };
  c.near_ = depthAt(-1);
  c.far_ = depthAt(1);
  return c;
}

Camera& Camera::Orthographic(double halfWidth, double halfHeight, double near, double far) {
  if (!(halfWidth > 0) || !(halfHeight > 0) || !(far > near)) {
    throw InvalidInput("Camera::Orthographic: window half sizes must be positive and far > near");
  }
  return OrthographicWindow({-halfWidth, halfWidth, -halfHeight, halfHeight}, near, far);
}

Camera& Camera::OrthographicWindow(const ViewWindow& window, double near, double far) {
  CheckWindow(window, near, far, "Camera::OrthographicWindow");
  window_ = window;
  near_ = near;
  far_ = far;
  perspective_ = false;
  obliqueX_ = obliqueY_ = obliqueDepth_ = 0;
  explicitProjection_.reset();
  return *this;
}

Camera& Camera::Oblique(const ViewWindow& window, double near, double far, double angle, double factor,
                        double referenceDepth) {
  OrthographicWindow(window, near, far);
  if (!std::isfinite(angle) || !std::isfinite(factor) || !std::isfinite(referenceDepth)) {
    throw InvalidInput("Camera::Oblique: angle, factor and reference depth must be finite");
  }
  obliqueX_ = factor * std::cos(angle);
  obliqueY_ = factor * std::sin(angle);
  obliqueDepth_ = referenceDepth;
  return *this;
}

Camera& Camera::Perspective(double fovY, double aspect, double near, double far) {
  if (!(fovY > 0 && fovY < std::numbers::pi) || !(aspect > 0) || !(near > 0) || !(far > near)) {
    throw InvalidInput("Camera::Perspective: need 0 < fovY < pi, aspect > 0 and 0 < near < far");
  }
  const double top = near * std::tan(0.5 * fovY);
  return Frustum({-top * aspect, top * aspect, -top, top}, near, far);
}

Camera& Camera::Frustum(const ViewWindow& windowAtNear, double near, double far) {
  CheckWindow(windowAtNear, near, far, "Camera::Frustum");
  if (!(near > 0)) throw InvalidInput("Camera::Frustum: near must be positive");
  window_ = windowAtNear;
  near_ = near;
  far_ = far;
  perspective_ = true;
  obliqueX_ = obliqueY_ = obliqueDepth_ = 0;
  explicitProjection_.reset();
  return *this;
}

Camera& Camera::Viewport(int width, int height) {
  if (width <= 0 || height <= 0) throw InvalidInput("Camera::Viewport: width and height must be positive");
  width_ = width;
  height_ = height;
  return *this;
}

Camera& Camera::SetAspectMode(AspectMode mode) {
  aspectMode_ = mode;
  return *this;
}

Camera& Camera::SetPixelAspect(double d) {
  if (!(d > 0) || !std::isfinite(d)) throw InvalidInput("Camera::SetPixelAspect: d must be positive and finite");
  pixelAspect_ = d;
  return *this;
}

// 4.1: s = min(di / (d du), dj / dv). kWiden grows the window to di / (d s) x dj / s.
ViewWindow Camera::EffectiveWindow() const {
  if (aspectMode_ != AspectMode::kWiden || explicitProjection_) return window_;
  const double du = window_.right - window_.left, dv = window_.top - window_.bottom;
  const double s = std::min(width_ / (pixelAspect_ * du), height_ / dv);
  const double hu = 0.5 * width_ / (pixelAspect_ * s), hv = 0.5 * height_ / s;
  const double cu = 0.5 * (window_.left + window_.right), cv = 0.5 * (window_.bottom + window_.top);
  return {cu - hu, cu + hu, cv - hv, cv + hv};
}

Transform Camera::ClipFromCamera() const {
  if (explicitProjection_) return *explicitProjection_;
  const ViewWindow w = EffectiveWindow();
  const double n = near_, f = far_;
  Mat4 m = Mat4::Zero();
  if (perspective_) {
    // glFrustum: x_clip = 2n x / (r - l) + (r + l) / (r - l) z, w_clip = -z.
    m(0, 0) = 2 * n / (w.right - w.left);
    m(0, 2) = (w.right + w.left) / (w.right - w.left);
    m(1, 1) = 2 * n / (w.top - w.bottom);
    m(1, 2) = (w.top + w.bottom) / (w.top - w.bottom);
    m(2, 2) = -(f + n) / (f - n);
    m(2, 3) = -2 * f * n / (f - n);
    m(3, 2) = -1;
    return Transform::FromMatrix(m);
  }
  m(0, 0) = 2 / (w.right - w.left);
  m(0, 3) = -(w.right + w.left) / (w.right - w.left);
  m(1, 1) = 2 / (w.top - w.bottom);
  m(1, 3) = -(w.top + w.bottom) / (w.top - w.bottom);
  m(2, 2) = -2 / (f - n);
  m(2, 3) = -(f + n) / (f - n);
  m(3, 3) = 1;
  if (obliqueX_ == 0 && obliqueY_ == 0) return Transform::FromMatrix(m);
  // Oblique: shear x, y by the depth (-z) beyond the reference depth before the orthographic map.
  Mat4 shear = Mat4::Identity();
  shear(0, 2) = -obliqueX_;
  shear(0, 3) = -obliqueX_ * obliqueDepth_;
  shear(1, 2) = -obliqueY_;
  shear(1, 3) = -obliqueY_ * obliqueDepth_;
  return Transform::FromMatrix(m * shear);
}

Transform Camera::PixelFromClip() const {
  double wf = width_, hf = height_, ox = 0, oy = 0;
  if (aspectMode_ == AspectMode::kFit && !explicitProjection_) {
    const double du = window_.right - window_.left, dv = window_.top - window_.bottom;
    const double s = std::min(width_ / (pixelAspect_ * du), height_ / dv);
    wf = pixelAspect_ * s * du;
    hf = s * dv;
    ox = 0.5 * (width_ - wf);
    oy = 0.5 * (height_ - hf);
  }
  Mat4 m = Mat4::Identity();
  m(0, 0) = 0.5 * wf;
  m(0, 3) = ox + 0.5 * wf;
  m(1, 1) = -0.5 * hf;
  m(1, 3) = oy + 0.5 * hf;
  return Transform::FromMatrix(m);
}

Vec3 Camera::ToPixel(const Vec3& world) const { return PixelFromWorld().Point(world); }

Vec3 Camera::WorldFromPixel(const Vec3& pixelAndDepth) const {
  const Vec4 p = PixelFromWorld().InverseMatrix() * pixelAndDepth.homogeneous();
  return p.head<3>() / p.w();
}

double Camera::CameraDepth(const Vec3& world) const { return -cameraFromWorld_.Point(world).z(); }

double Camera::CameraDepthFromPixel(const Vec3& pixelAndDepth) const {
  const Vec4 p = (PixelFromClip() * ClipFromCamera()).InverseMatrix() * pixelAndDepth.homogeneous();
  return -p.z() / p.w();
}

Vec3 Camera::Eye() const { return cameraFromWorld_.Inverse().Point(Vec3::Zero()); }

Vec3 Camera::Forward() const { return cameraFromWorld_.Inverse().Vector(Vec3(0, 0, -1)).normalized(); }

Vec3 Camera::ToViewer(const Vec3& world) const {
  if (!perspective_) return -Forward();
  const Vec3 d = Eye() - world;
  const double len = d.norm();
  return len > 0 ? Vec3(d / len) : Vec3(-Forward());
}

double Camera::PixelSizeAtDepth(double depth) const {
  // At a fixed camera depth the map camera x, y -> pixel x, y is affine: measure its scale.
  if (perspective_) depth = std::max(depth, near_);
  const Transform pixelFromCamera = PixelFromClip() * ClipFromCamera();
  const Vec3 o = pixelFromCamera.Point({0, 0, -depth});
  const Vec3 ex = pixelFromCamera.Point({1, 0, -depth});
  const Vec3 ey = pixelFromCamera.Point({0, 1, -depth});
  const double pixelsPerUnit = std::min((ex - o).head<2>().norm(), (ey - o).head<2>().norm());
  return 1.0 / pixelsPerUnit;
}

}  // namespace gestalt
