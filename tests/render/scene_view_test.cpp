// Scenes for a view: the graph's transforms and instancing, culling (nothing outside the view
// volume is tessellated), tolerance by distance (a far sphere gets fewer triangles), and the
// screen-space error of a rendered sphere measured against its exact silhouette (<= 0.5 px).
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kernel/core/error.h"
#include "kernel/core/transform_stack.h"
#include "kernel/mesh/primitives.h"
#include "io/render_file.h"
#include "kernel/scene/scene.h"
#include "render/scene_render.h"
#include "render/view_tolerance.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

using testing::PerspectiveCamera;

// A sphere that counts its tessellations.
class CountingSphere final : public Shape {
 public:
  explicit CountingSphere(double r) : r_(r) {}
  BBox Bounds() const override { return {Vec3::Constant(-r_), Vec3::Constant(r_)}; }
  Tessellated Tessellate(const Tolerance& tol) const override {
    ++calls;
    return Sphere(r_, tol);
  }
  std::string Describe() const override { return "counting sphere"; }
  mutable std::atomic<int> calls = 0;

 private:
  double r_;
};

TEST(SceneGraph, TransformsComposeRootFirstAndShapesAreShared) {
  // Given root -> translate -> rotate -> cube, and the same cube again under a scale, when
  // evaluated, then the first world transform is translate * rotate and both share one shape.
  Scene scene;
  const ShapePtr cube = MeshShape(Box({1, 1, 1}, true));
  const auto moved = scene.AddTransform(Scene::kRoot, Transform::Translate({5, 0, 0}), "moved");
  const auto turned = scene.AddTransform(moved, Transform::RotateDegrees(90, {0, 0, 1}));
  const auto a = scene.AddGeometry(turned, cube);
  const auto b = scene.Add(cube, Transform::Scale(2.0), "big");
  const std::vector<ShapeInstance> inst = scene.Instances();
  ASSERT_EQ(inst.size(), 2u);
  EXPECT_EQ(inst[0].node, a);
  EXPECT_EQ(inst[1].node, b);
  EXPECT_EQ(inst[0].shape, inst[1].shape);
  EXPECT_EQ(inst[0].name, "moved-" + std::to_string(a));
  EXPECT_EQ(inst[1].name, "big");
  EXPECT_LT((inst[0].worldFromShape.Point({1, 0, 0}) - Vec3(5, 1, 0)).norm(), 1e-12);
  EXPECT_LT((inst[1].worldFromShape.Point({1, 0, 0}) - Vec3(2, 0, 0)).norm(), 1e-12);
  const BBox box = scene.Bounds();
  EXPECT_LT((box.min - Vec3(-1, -1, -1)).norm(), 1e-12);
  EXPECT_LT((box.max - Vec3(5.5, 1, 1)).norm(), 1e-12);
  EXPECT_NEAR(LargestScale(Transform::Scale({3, 1, 0.5}) * Transform::RotateDegrees(30, {1, 1, 0})), 3.0, 1e-12);
}

TEST(SceneGraph, RefusesBadNodesAndShapes) {
  Scene scene;
  const auto g = scene.AddGeometry(Scene::kRoot, SphereShape(1));
  EXPECT_THROW(scene.AddGeometry(g, SphereShape(1)), InvalidInput);  // under a geometry node
  EXPECT_THROW(scene.AddTransform(99, Transform()), InvalidInput);
  EXPECT_THROW(scene.AddGeometry(Scene::kRoot, nullptr), InvalidInput);
  Mat4 projective = Mat4::Identity();
  projective(3, 2) = 1;
  projective(3, 3) = 2;
  EXPECT_THROW(scene.AddTransform(Scene::kRoot, Transform::FromMatrix(projective)), InvalidInput);
  EXPECT_THROW(SphereShape(-1), InvalidInput);
  EXPECT_THROW(TorusShape(1, 2), InvalidInput);
  EXPECT_THROW(ConeShape(0, 0, 1), InvalidInput);
  EXPECT_THROW(MeshShape(Mesh{}), InvalidInput);
}

TEST(SceneView, AFarSphereGetsFewerTrianglesThanANearOne) {
  // Given one sphere instanced at distance 4 and 40 in a perspective view, then the far one
  // is asked for a ~10x coarser tolerance and gets far fewer triangles; both stay <= 0.5 px.
  Scene scene;
  const ShapePtr sphere = SphereShape(1.0);
  scene.Add(sphere, Transform::Translate({0, 0, 0}), "near");
  scene.Add(sphere, Transform::Translate({0, 36, 0}), "far");
  const Camera cam = PerspectiveCamera({0, -4, 0}, {0, 0, 0}, 800, 600, 0.8);
  const SceneMeshes m = TessellateForView(scene, cam);
  ASSERT_EQ(m.nodes.size(), 2u);
  const NodeViewStats& nearStats = m.nodes[0];
  const NodeViewStats& farStats = m.nodes[1];
  EXPECT_FALSE(nearStats.culled || farStats.culled);
  EXPECT_GT(farStats.tolerance, 6.0 * nearStats.tolerance);
  EXPECT_GT(nearStats.triangles, 4 * farStats.triangles) << nearStats.triangles << " vs " << farStats.triangles;
  for (const NodeViewStats& s : m.nodes) {
    const BBox box = m.meshes[s.mesh].Bounds();
    EXPECT_LE(s.worldError, ViewChordalTolerance(cam, box, 0.5) * (1 + 1e-9)) << s.name;
  }
  EXPECT_EQ(m.tessellations, 2u);
}

TEST(SceneView, NodesOutsideTheViewVolumeAreNeverTessellated) {
  // Given spheres behind the eye, beyond the far plane, off to the side and one in view, when
  // evaluated (and drawn), then only the one in view is tessellated, once per evaluation.
  auto inView = std::make_shared<CountingSphere>(1.0);
  auto outside = std::make_shared<CountingSphere>(1.0);
  Scene scene;
  scene.AddGeometry(Scene::kRoot, inView, "seen");
  const auto group = scene.AddTransform(Scene::kRoot, Transform::RotateDegrees(10, {0, 0, 1}), "outside");
  scene.Add(outside, Transform::Translate({0, -10, 0}), "behind", group);
  scene.Add(outside, Transform::Translate({0, 200, 0}), "beyond-far", group);
  scene.Add(outside, Transform::Translate({30, 0, 0}), "side", group);
  const Camera cam = PerspectiveCamera({0, -5, 0}, {0, 0, 0}, 400, 300, 0.8);  // far plane 100
  const SceneMeshes m = TessellateForView(scene, cam);
  EXPECT_EQ(inView->calls.load(), 1);
  EXPECT_EQ(outside->calls.load(), 0);
  ASSERT_EQ(m.nodes.size(), 4u);
  EXPECT_FALSE(m.nodes[0].culled);
  for (int i = 1; i < 4; ++i) {
    EXPECT_TRUE(m.nodes[i].culled) << m.nodes[i].name;
    EXPECT_EQ(m.nodes[i].triangles, 0u);
    EXPECT_EQ(m.nodes[i].mesh, -1);
  }
  ASSERT_EQ(m.meshes.size(), 1u);
  const Drawing d = HiddenLineDrawing(scene, cam);
  EXPECT_EQ(d.objects, std::vector<std::string>{"seen"});
  EXPECT_GT(TotalLength(d, LineKind::kVisible), 100.0);
  EXPECT_EQ(outside->calls.load(), 0);
  // A scene wholly outside draws nothing and tessellates nothing.
  Scene empty;
  empty.Add(outside, Transform::Translate({0, -10, 0}));
  EXPECT_TRUE(TessellateForView(empty, cam).meshes.empty());
  EXPECT_TRUE(HiddenLineDrawing(empty, cam).lines.empty());
  EXPECT_TRUE(Paint(empty, cam).drawing.polygons.empty());
  EXPECT_EQ(outside->calls.load(), 0);
}

// Signed screen distance (pixels) from pixel q to the exact silhouette of the sphere
// (centre, r), measured along the line from the projected centre through q (an upper bound
// of the distance to the silhouette curve, which is convex around the projected centre).
double SilhouetteDistance(const Camera& cam, const Vec3& centre, double r, const Vec2& q) {
  const Vec3 c3 = cam.ToPixel(centre);
  const Vec2 p0(c3.x(), c3.y());
  const Vec2 u = (q - p0).normalized();
  auto inside = [&](double s) {
    const Vec2 p = p0 + s * u;
    const Vec3 on = cam.WorldFromPixel({p.x(), p.y(), 0.0});
    const Vec3 dir = (on - cam.Eye()).normalized();
    const Vec3 toC = centre - cam.Eye();
    return (toC - toC.dot(dir) * dir).norm() < r;
  };
  double lo = 0, hi = 1;
  while (inside(hi)) hi *= 2;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return (q - p0).norm() - lo;
}

TEST(SceneView, RenderedSphereSilhouetteIsWithinHalfAPixel) {
  // Given a sphere on and off the view axis in perspective (and one in a parallel view), when
  // tessellated for the view and drawn, then every point of its drawn silhouette (vertices and
  // chord middles, sampled every 0.1 px) lies within 0.5 px of the exact silhouette, and the
  // error is not far below that (the tolerance is not wastefully fine).
  struct Case {
    Vec3 centre;
    double r;
    bool perspective;
  };
  for (const Case& c : {Case{{0, 0, 0}, 1.0, true}, Case{{1.3, 1.5, 0.6}, 0.7, true}, Case{{0, 0, 0}, 1.0, false}}) {
    Scene scene;
    scene.Add(SphereShape(c.r), Transform::Translate(c.centre));
    Camera cam = c.perspective ? PerspectiveCamera({0, -4, 0}, {0, 0, 0}, 800, 600, 0.8)
                               : testing::ParallelCamera({0, 0, 0}, {0.3, -1, 0.2}, 600, 250);
    const SceneMeshes m = TessellateForView(scene, cam);
    ASSERT_EQ(m.meshes.size(), 1u);
    HiddenLineOptions visibleOnly;
    visibleOnly.keepHidden = false;
    const std::vector<ScreenSegment> segs = HiddenLineSegments(m.Objects(), cam, visibleOnly);
    double worst = 0, length = 0;
    for (const ScreenSegment& s : segs) {
      ASSERT_EQ(s.edgeClass, EdgeClass::kSilhouette);
      const Vec2 a = s.a.head<2>(), b = s.b.head<2>();
      length += (b - a).norm();
      const int n = std::max(2, static_cast<int>((b - a).norm() / 0.1));
      for (int i = 0; i <= n; ++i) {
        const Vec2 q = a + (double(i) / n) * (b - a);
        if (!c.perspective) {
          // Parallel: the exact silhouette is the circle of radius r * scale about the centre.
          const Vec3 c3 = cam.ToPixel(c.centre);
          worst = std::max(worst, std::abs((q - c3.head<2>()).norm() - c.r * 250));
        } else {
          worst = std::max(worst, std::abs(SilhouetteDistance(cam, c.centre, c.r, q)));
        }
      }
    }
    EXPECT_GT(length, 300.0);
    EXPECT_LE(worst, 0.5) << c.centre.transpose() << " triangles " << m.Triangles();
    EXPECT_GE(worst, 0.1) << c.centre.transpose() << " triangles " << m.Triangles();
    RecordProperty("worst_px", std::to_string(worst));
    std::printf("sphere at (%g, %g, %g)%s: %zu triangles, worst silhouette error %.3f px\n", c.centre.x(),
                c.centre.y(), c.centre.z(), c.perspective ? " perspective" : " parallel", m.Triangles(), worst);
  }
}

TEST(SceneView, NonUniformScaleMapsTheToleranceBack) {
  // Given a sphere stretched 4x along x, then the world error bound stays within half a
  // pixel: the local tolerance is the world one divided by the largest scale.
  Scene scene;
  scene.Add(SphereShape(0.5), Transform::Scale({4, 1, 1}));
  const Camera cam = testing::ParallelCamera({0, 0, 0}, {0, -1, 0.3}, 600, 120);
  const SceneMeshes m = TessellateForView(scene, cam);
  ASSERT_EQ(m.nodes.size(), 1u);
  const double asked = ViewChordalTolerance(cam, TransformedBounds(SphereShape(0.5)->Bounds(), Transform::Scale({4, 1, 1})));
  EXPECT_LE(m.nodes[0].worldError, asked * (1 + 1e-12));
  EXPECT_LE(m.nodes[0].tolerance, asked / 4 * (1 + 1e-12));
  EXPECT_GT(m.nodes[0].tolerance, asked / 4 / std::sqrt(2.0) * (1 - 1e-12));  // quantized down at most sqrt 2
}

TEST(SceneView, ACameraInsideASphereIsFlooredNotExploded) {
  // Given the eye inside a large sphere, the nearest depth clamps to the near plane; the
  // relative floor keeps the triangle count bounded and says so.
  Scene scene;
  scene.Add(SphereShape(10.0), Transform());
  const Camera cam = PerspectiveCamera({0, -1, 0}, {0, 0, 0}, 400, 300, 0.8);
  const SceneMeshes m = TessellateForView(scene, cam, {.pixels = 0.5, .minRelativeChordal = 1e-3, .shareTessellations = true});
  ASSERT_EQ(m.nodes.size(), 1u);
  EXPECT_TRUE(m.nodes[0].floored);
  EXPECT_LT(m.nodes[0].triangles, 200000u);
  EXPECT_THROW(TessellateForView(scene, cam, {.pixels = 0, .minRelativeChordal = 0, .shareTessellations = true}), InvalidInput);
}

TEST(SceneView, RenderToFileWritesOneNamedGroupPerVisibleNode) {
  // Given a scene of a hub and two instanced boxes, when written as hidden-dashed SVG and
  // shaded PNG, then the SVG has one object group per node, named after it, each holding a
  // visible group; a shaded SVG is refused as for meshes.
  Scene scene;
  const ShapePtr box = MeshShape(Box({1, 1, 1}, true));
  scene.Add(CylinderShape(0.4, 0.5, true), Transform(), "hub");
  scene.Add(box, Transform::Translate({1.5, 0, 0}), "left");
  scene.Add(box, Transform::Translate({-1.5, 0, 0}), "right");
  // Per process: other checkouts may run this test at the same time.
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("gestalt_scene_render_test_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  RenderOptions options;
  options.width = 400;
  options.height = 300;
  RenderToFile(scene, options, dir + "/scene.svg");
  std::ifstream in(dir + "/scene.svg");
  std::stringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  for (const char* name : {"hub", "left", "right"}) {
    const std::string open = std::string("<g class=\"object\" id=\"") + name + "\"";
    const auto at = svg.find(open);
    ASSERT_NE(at, std::string::npos) << name;
    EXPECT_EQ(svg.find(open, at + 1), std::string::npos) << name;
  }
  EXPECT_NE(svg.find("<g class=\"visible\""), std::string::npos);
  EXPECT_NE(svg.find("<g class=\"hidden\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"visible silhouette\""), std::string::npos);
  options.style = RenderStyle::kShaded;
  RenderToFile(scene, options, dir + "/scene.png");
  EXPECT_GT(std::filesystem::file_size(dir + "/scene.png"), 1000u);
  EXPECT_THROW(RenderToFile(scene, options, dir + "/shaded.svg"), InvalidInput);
  EXPECT_THROW(RenderToFile(Scene(), options, dir + "/empty.png"), InvalidInput);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gestalt
