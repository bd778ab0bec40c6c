// Camera, framing and view tolerance against hand-computed values (lecture 4.1-4.2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "render/camera.h"
#include "render/framing.h"
#include "render/view_tolerance.h"

namespace gestalt {
namespace {

constexpr double kEps = 1e-12;

void ExpectNear3(const Vec3& a, const Vec3& b, double eps = 1e-9) {
  EXPECT_NEAR(a.x(), b.x(), eps);
  EXPECT_NEAR(a.y(), b.y(), eps);
  EXPECT_NEAR(a.z(), b.z(), eps);
}

TEST(RasterCamera, PointOnTheAxisMapsToTheViewportCentreWithDepthCarried) {
  // Given an orthographic camera 5 units from the origin, depth range [1, 9], 100 x 100 pixels
  Camera c = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(1, 1, 1, 9).Viewport(100, 100);
  // then the target is the centre at NDC depth 0 (the middle of [1, 9]), corners go to corners
  ExpectNear3(c.ToPixel({0, 0, 0}), {50, 50, 0});
  ExpectNear3(c.ToPixel({1, 1, 4}), {100, 0, -1});   // on the near plane, top right
  ExpectNear3(c.ToPixel({-1, -1, -4}), {0, 100, 1});  // on the far plane, bottom left
  EXPECT_NEAR(c.CameraDepth({0, 0, 0}), 5, kEps);
  ExpectNear3(c.WorldFromPixel(c.ToPixel({0.3, -0.2, 1.5})), {0.3, -0.2, 1.5});
  EXPECT_NEAR(c.CameraDepthFromPixel(c.ToPixel({0.3, -0.2, 1.5})), 3.5, 1e-9);
  ExpectNear3(c.Eye(), {0, 0, 5});
  ExpectNear3(c.Forward(), {0, 0, -1});
}

TEST(RasterCamera, AspectHandlingWidensFitsOrStretches) {
  Camera c = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  c.Orthographic(1, 1, 1, 9).Viewport(200, 100);
  // kWiden: the window grows to [-2, 2] x [-1, 1]; no distortion
  ExpectNear3(c.ToPixel({1, 0, 0}), {150, 50, 0});
  ExpectNear3(c.ToPixel({0, 1, 0}), {100, 0, 0});
  EXPECT_NEAR(c.EffectiveWindow().left, -2, kEps);
  // kFit (4.1): s = min(200 / 2, 100 / 2) = 50, window centred in pixels [50, 150]
  c.SetAspectMode(AspectMode::kFit);
  ExpectNear3(c.ToPixel({1, 1, 0}), {150, 0, 0});
  ExpectNear3(c.ToPixel({-1, -1, 0}), {50, 100, 0});
  // kStretch (remark 4.2): the window fills the image, x scaled twice as much as y
  c.SetAspectMode(AspectMode::kStretch);
  ExpectNear3(c.ToPixel({1, 1, 0}), {200, 0, 0});
  // pixels twice as dense in x (d = 2) with kFit: s = min(200 / (2 * 2), 100 / 2) = 50 fills all
  c.SetAspectMode(AspectMode::kFit).SetPixelAspect(2);
  ExpectNear3(c.ToPixel({1, 1, 0}), {200, 0, 0});
}

TEST(RasterCamera, PerspectiveDivideMatchesTheRayTheorem) {
  // Given a 90 degree perspective from the origin down -z, near 1, far 10
  Camera c = Camera::LookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  c.Perspective(std::numbers::pi / 2, 1, 1, 10).Viewport(100, 100);
  // u = z_p x / z (4.2.2): x = 2 at depth 4 lies half way to the edge
  ExpectNear3(c.ToPixel({0, 0, -5}), {50, 50, 7.0 / 9.0});
  ExpectNear3(c.ToPixel({2, 0, -4}), {75, 50, c.ToPixel({0, 0, -4}).z()});
  ExpectNear3(c.ToPixel({5, 5, -5}), {100, 0, 7.0 / 9.0});
  EXPECT_NEAR(c.ToPixel({0, 0, -1}).z(), -1, kEps);
  EXPECT_NEAR(c.ToPixel({0, 0, -10}).z(), 1, kEps);
  EXPECT_NEAR(c.CameraDepthFromPixel(c.ToPixel({1, 2, -7})), 7, 1e-9);
  // the whole pipeline is one 4x4 matrix
  const Vec4 h = c.PixelFromWorld().Homogeneous({2, 0, -4, 1});
  EXPECT_NEAR(h.x() / h.w(), 75, 1e-12);
  EXPECT_NEAR(h.w(), 4, 1e-12);
  // pixel size grows with depth: the window at depth z is 2z wide over 100 pixels
  EXPECT_NEAR(c.PixelSizeAtDepth(5), 0.1, 1e-12);
  EXPECT_NEAR(c.PixelSizeAtDepth(10), 0.2, 1e-12);
}

TEST(RasterCamera, ExplicitMatricesAndObliqueProjection) {
  const Camera a = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}).Orthographic(1, 1, 1, 9).Viewport(64, 64);
  Camera b = Camera::FromMatrices(a.CameraFromWorld(), a.ClipFromCamera(), false);
  b.Viewport(64, 64);
  ExpectNear3(a.ToPixel({0.3, 0.7, -1}), b.ToPixel({0.3, 0.7, -1}));
  EXPECT_NEAR(b.Near(), 1, 1e-12);
  EXPECT_NEAR(b.Far(), 9, 1e-12);
  // Cabinet projection: one unit deeper than the reference depth moves 0.5 along 45 degrees
  Camera o = Camera::LookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
  o.Oblique({-1, 1, -1, 1}, 1, 9, std::numbers::pi / 4, 0.5, 5).Viewport(100, 100);
  ExpectNear3(o.ToPixel({0, 0, 0}), {50, 50, 0});
  const Vec3 p = o.ToPixel({0, 0, -1});
  EXPECT_NEAR(p.x(), 50 + 50 * 0.5 * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(p.y(), 50 - 50 * 0.5 * std::sqrt(0.5), 1e-9);
}

TEST(RasterCamera, StandardViewsShowTheUnitCubeAsExpected) {
  BBox cube;
  cube.Add(Vec3(0, 0, 0));
  cube.Add(Vec3(1, 1, 1));
  const FrameOptions tight{.margin = 0};
  // front: x right, z up
  const Camera front = FrameBox(cube, ViewDirection(StandardView::kFront), 100, 100, tight);
  ExpectNear3(front.ToPixel({0, 0, 0}).head<2>().homogeneous(), {0, 100, 1});
  ExpectNear3(front.ToPixel({1, 0, 1}).head<2>().homogeneous(), {100, 0, 1});
  EXPECT_LT(front.ToPixel({0, 0, 0}).z(), front.ToPixel({0, 1, 0}).z());  // y = 0 is nearer
  // top: x right, y up
  const Camera top = FrameBox(cube, ViewDirection(StandardView::kTop), 100, 100, tight);
  ExpectNear3(top.ToPixel({1, 1, 0.5}).head<2>().homogeneous(), {100, 0, 1});
  // right: y right, z up
  const Camera right = FrameBox(cube, ViewDirection(StandardView::kRight), 100, 100, tight);
  ExpectNear3(right.ToPixel({0.5, 1, 1}).head<2>().homogeneous(), {100, 0, 1});
  // iso: the centre in the middle, vertical edges stay vertical, every corner inside
  const Camera iso = FrameBox(cube, ViewDirection(StandardView::kIso), 100, 80);
  ExpectNear3(iso.ToPixel({0.5, 0.5, 0.5}).head<2>().homogeneous(), {50, 40, 1});
  EXPECT_NEAR(iso.ToPixel({1, 0, 0}).x(), iso.ToPixel({1, 0, 1}).x(), 1e-9);
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = iso.ToPixel(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    EXPECT_TRUE(p.x() >= 0 && p.x() <= 100 && p.y() >= 0 && p.y() <= 80 && p.z() > -1 && p.z() < 1);
  }
  // perspective framing keeps every corner in the view volume too
  const Camera persp = FrameBox(cube, Vec3(1, 2, 3), 64, 48, {.perspective = true});
  for (int i = 0; i < 8; ++i) {
    const Vec3 p = persp.ToPixel(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    EXPECT_TRUE(p.x() >= 0 && p.x() <= 64 && p.y() >= 0 && p.y() <= 48 && p.z() > -1 && p.z() < 1);
  }
  ExpectNear3(ParseViewDirection("1,-1,1"), ViewDirection(StandardView::kIso));
  ExpectNear3(ParseViewDirection("top"), {0, 0, 1});
  EXPECT_THROW(ParseViewDirection("0,0,0"), InvalidInput);
  EXPECT_THROW(ParseViewDirection("diagonal"), InvalidInput);
  EXPECT_THROW(Camera::LookAt({0, 0, 1}, {0, 0, 0}, {0, 0, 2}), InvalidInput);
}

TEST(RasterCamera, ViewToleranceIsHalfAPixelAtTheNearestDepth) {
  BBox box;
  box.Add(Vec3(-1, -1, -11));
  box.Add(Vec3(1, 1, -9));
  // parallel: constant, half a pixel of the 2-unit window over 100 pixels
  Camera ortho = Camera::LookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  ortho.Orthographic(1, 1, 0.5, 100).Viewport(100, 100);
  EXPECT_NEAR(ViewChordalTolerance(ortho, box), 0.01, 1e-12);
  // perspective: proportional to the nearest depth (9 here, then 18)
  Camera persp = Camera::LookAt({0, 0, 0}, {0, 0, -1}, {0, 1, 0});
  persp.Perspective(std::numbers::pi / 2, 1, 0.5, 100).Viewport(100, 100);
  const double t9 = ViewChordalTolerance(persp, box);
  EXPECT_NEAR(t9, 0.5 * 2 * 9 / 100.0, 1e-12);
  BBox far = box;
  far.min.z() = -22, far.max.z() = -18;
  EXPECT_NEAR(ViewChordalTolerance(persp, far), 2 * t9, 1e-12);
  EXPECT_NEAR(ViewChordalTolerance(persp, Vec3(0, 0, -10), 1), t9, 1e-12);
  // a box around the eye is taken at the near plane
  BBox around;
  around.Add(Vec3(-1, -1, -1));
  around.Add(Vec3(1, 1, 1));
  EXPECT_NEAR(ViewChordalTolerance(persp, around), 0.5 * 2 * 0.5 / 100.0, 1e-12);
  // culling: in front is in view, behind the eye or beyond the far plane is not
  EXPECT_TRUE(BoxInView(persp, box));
  EXPECT_TRUE(BoxInView(persp, around));
  BBox behind = box;
  behind.min.z() = 9, behind.max.z() = 11;
  EXPECT_FALSE(BoxInView(persp, behind));
  BBox beyond = box;
  beyond.min.z() = -300, beyond.max.z() = -200;
  EXPECT_FALSE(BoxInView(persp, beyond));
  BBox aside = box;
  aside.min.x() = 50, aside.max.x() = 60;
  EXPECT_FALSE(BoxInView(persp, aside));
}

}  // namespace
}  // namespace gestalt
