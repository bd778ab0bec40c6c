// Camera: the viewing pipeline as 4x4 homogeneous matrices (lecture chapter 4).
//
//   pixelFromWorld = pixelFromClip * clipFromCamera * cameraFromWorld
//
// cameraFromWorld is the look-at change of frame of 4.2.3 (x right, y up, looking down -z, so
// the lecture's n axis points toward the eye). clipFromCamera is the projection with depth
// carried (4.2.4, remark 4.4.4): after the divide by w, x and y lie in [-1, 1] inside the view
// volume and z in [-1 (near), +1 (far)]. pixelFromClip is the viewport of 4.1: pixels have x
// right, y down, pixel (i, j) covers [i, i+1) x [j, j+1), z passes through unchanged.
//
// The window is given in camera units (at the near plane for a perspective projection). How it
// meets an image of another aspect ratio is the AspectMode (4.1): widened to fill the image
// (default), fitted with the lecture's s = min(...) and centred (letterbox), or stretched as
// OpenGL does (remark 4.2).
#pragma once

#include <optional>

#include "kernel/core/transform.h"
#include "kernel/core/vec.h"

namespace gestalt {

// How the projection window is mapped to an image of another aspect ratio (4.1).
enum class AspectMode {
  kWiden,    // the window grows in x or y until it has the image's aspect: no distortion, no margin
  kFit,      // uniform scale s = min(di / (d du), dj / dv), window centred, margin left empty
  kStretch,  // the window fills the image; distorts when the aspects differ (remark 4.2)
};

// A window [left, right] x [bottom, top] in camera units.
struct ViewWindow {
  double left = -1, right = 1, bottom = -1, top = 1;
};

class Camera {
 public:
  // Look from `eye` toward `target`; `up` need not be perpendicular to the view direction but
  // must not be parallel to it (throws InvalidInput). The projection starts orthographic.
  static Camera LookAt(const Vec3& eye, const Vec3& target, const Vec3& up);
  // A camera from explicit matrices (4.4.1 "von Hand"): any invertible cameraFromWorld and a
  // projection clipFromCamera whose view volume is -w <= x, y, z <= w. The window is taken
  // as given (AspectMode::kStretch).
  static Camera FromMatrices(const Transform& cameraFromWorld, const Transform& clipFromCamera,
                             bool perspective);

  // Parallel projection of the window [-halfWidth, halfWidth] x [-halfHeight, halfHeight]
  // (camera units), depth range [near, far] along the view direction (near may be negative).
  Camera& Orthographic(double halfWidth, double halfHeight, double near, double far);
  // Parallel projection of an arbitrary (off-centre) window.
  Camera& OrthographicWindow(const ViewWindow& window, double near, double far);
  // Oblique parallel projection: a point at depth `referenceDepth + t` is shifted by
  // `factor * t` in the image direction `angle` (radians from +x). Cavalier: factor 1,
  // cabinet: factor 0.5, both usually at 45 degrees. Window and depth range as Orthographic.
  Camera& Oblique(const ViewWindow& window, double near, double far, double angle, double factor,
                  double referenceDepth);
  // Perspective projection with a vertical field of view (radians) and width / height aspect.
  Camera& Perspective(double fovY, double aspect, double near, double far);
  // Perspective projection through an arbitrary window on the near plane (glFrustum).
  Camera& Frustum(const ViewWindow& windowAtNear, double near, double far);
  // Output size in pixels (kept with the current AspectMode, kWiden by default).
  Camera& Viewport(int width, int height);
  // How the window meets the image (see AspectMode); default kWiden.
  Camera& SetAspectMode(AspectMode mode);
  // Pixels d times denser in x than in y (4.1); default 1 (square pixels).
  Camera& SetPixelAspect(double d);

  const Transform& CameraFromWorld() const { return cameraFromWorld_; }
  // The projection, with the window adjusted to the image by the AspectMode.
  Transform ClipFromCamera() const;
  Transform ClipFromWorld() const { return ClipFromCamera() * cameraFromWorld_; }
  // The viewport: clip (or NDC) coordinates to pixels, z passes through.
  Transform PixelFromClip() const;
  Transform PixelFromWorld() const { return PixelFromClip() * ClipFromWorld(); }

  // Pixel coordinates (x right, y down) and NDC depth in [-1, 1] of a world point. Builds the
  // matrices on each call: for many points take PixelFromWorld() once.
  Vec3 ToPixel(const Vec3& world) const;
  // The world point at pixel (x, y) and NDC depth z (inverse of ToPixel).
  Vec3 WorldFromPixel(const Vec3& pixelAndDepth) const;
  // Distance in front of the eye plane along the view direction (camera -z) of a world point.
  double CameraDepth(const Vec3& world) const;
  // Camera depth of NDC depth z at pixel (x, y).
  double CameraDepthFromPixel(const Vec3& pixelAndDepth) const;

  // Eye position (perspective) or a point on the central projector (parallel), world.
  Vec3 Eye() const;
  // Unit world direction the camera looks along (from the eye toward the target).
  Vec3 Forward() const;
  // Unit world direction from `world` toward the viewer (the lecture's v in 7.2.3).
  Vec3 ToViewer(const Vec3& world) const;
  // World length of one pixel at camera depth `depth` (the larger of x and y); for a parallel
  // projection independent of depth.
  double PixelSizeAtDepth(double depth) const;

  int Width() const { return width_; }
  int Height() const { return height_; }
  bool IsPerspective() const { return perspective_; }
  double Near() const { return near_; }
  double Far() const { return far_; }
  AspectMode Aspect() const { return aspectMode_; }
  // The window after the AspectMode adjustment (camera units; at the near plane if perspective).
  ViewWindow EffectiveWindow() const;

 private:
  Transform cameraFromWorld_;
  std::optional<Transform> explicitProjection_;
  ViewWindow window_;
  double near_ = 0.1;
  double far_ = 100;
  bool perspective_ = false;
  double obliqueX_ = 0, obliqueY_ = 0, obliqueDepth_ = 0;  // image shift per unit of depth
  AspectMode aspectMode_ = AspectMode::kWiden;
  double pixelAspect_ = 1.0;
  int width_ = 800;
  int height_ = 600;
};

}  // namespace gestalt
