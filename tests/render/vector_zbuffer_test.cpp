// Hidden-line output against the raster engineer's z-buffer (render/zbuffer.h) at high
// resolution: every sample of every visible and hidden piece, away from a 1-pixel band around
// the other edges, must agree with the depth buffer in >= 99.5% of the samples.
#include <gtest/gtest.h>

#include <cstdio>

#include "kernel/mesh/primitives.h"
#include "render/hidden_line.h"
#include "render/zbuffer.h"
#include "support/test_meshes.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

testing::Agreement AgainstZBuffer(const std::vector<const Mesh*>& objects, const Camera& cam) {
  const std::vector<ScreenSegment> segs = HiddenLineSegments(objects, cam);
  ZBuffer zb(cam, {.keepColor = false});
  for (const Mesh* m : objects) zb.Draw(*m, Lighting{}, {.shading = Shading::kNone});
  return testing::CheckAgainst(objects, cam, segs, [&](const Vec3& p) {
    // The sample lies on its own triangles, which may be steep (at a silhouette): it counts as
    // hidden when the buffer holds something nearer at its pixel and at all eight neighbours
    // (the 1-pixel band), with a pixel of depth slack.
    const Vec3 s = cam.ToPixel(p);
    const double tolerance = cam.PixelSizeAtDepth(cam.CameraDepth(p));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (!zb.Occluded(cam.WorldFromPixel(s + Vec3(dx, dy, 0)), tolerance)) return false;
    return true;
  });
}

TEST(VectorZBuffer, HiddenLinesAgreeWithTheDepthBuffer) {
  const Mesh cube = testing::UnitCube();
  const Mesh box2 = cube.Transformed(Transform::Translate({0.5, 0.5, 0.5}));
  const Mesh torus = testing::GridTorus(40, 16).Transformed(Transform::RotateDegrees(35, {1, 0.3, 0}));
  const Tessellated c1 = Cylinder(0.5, 3.0, Tolerance::Chordal(5e-3), true);
  const Mesh c2 = Cylinder(0.5, 3.0, Tolerance::Chordal(5e-3), true).mesh.Transformed(Transform::RotateDegrees(90, {1, 0, 0}));
  struct Scene {
    std::vector<const Mesh*> objects;
    Camera camera;
  };
  const std::vector<Scene> scenes = {
      {{&cube}, testing::ParallelCamera({0.5, 0.5, 0.5}, {1, -1, 1}, 1500, 600.0)},
      {{&cube, &box2}, testing::ParallelCamera({0.75, 0.75, 0.75}, {1, -2, 0.5}, 1500, 500.0)},
      {{&torus}, testing::ParallelCamera(Vec3::Zero(), {0.2, -1, 0.6}, 1500, 280.0)},
      {{&torus}, testing::PerspectiveCamera({1.5, -5, 3}, Vec3::Zero(), 1600, 1200)},
      {{&c1.mesh, &c2}, testing::ParallelCamera(Vec3::Zero(), {1, -1.5, 0.8}, 1500, 400.0)},
  };
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const testing::Agreement a = AgainstZBuffer(scenes[i].objects, scenes[i].camera);
    std::printf("scene %zu: %d of %d samples agree with the z-buffer\n", i, a.agree, a.total);
    EXPECT_GE(a.Ratio(), 0.995) << "scene " << i << ": " << a.agree << "/" << a.total;
    EXPECT_GT(a.total, 1000) << "scene " << i;
  }
}

}  // namespace
}  // namespace gestalt
