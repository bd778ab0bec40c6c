// Hidden-line removal: exact line lengths of a cube from every standard view, the sphere's
// silhouette against 2 pi r, intersection curves, hard cases, and agreement with an independent
// ray-cast reference.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/mesh/primitives.h"
#include "render/edges.h"
#include "render/hidden_line.h"
#include "support/test_meshes.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

using testing::ParallelCamera;
using testing::PerspectiveCamera;

constexpr double kScale = 100.0;  // pixels per model unit
const Vec3 kCubeCentre(0.5, 0.5, 0.5);

double Length(const std::vector<ScreenSegment>& segs, LineKind kind, EdgeClass* only = nullptr) {
  double sum = 0;
  for (const ScreenSegment& s : segs)
    if (s.kind == kind && (only == nullptr || s.edgeClass == *only)) sum += (s.b - s.a).head<2>().norm();
  return sum;
}

Mesh Square(double x0, double y0, double size, double z) {
  Mesh m;
  m.positions = {{x0, y0, z}, {x0 + size, y0, z}, {x0 + size, y0 + size, z}, {x0, y0 + size, z}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(VectorHiddenLine, CubeFromTheSixAxisViewsShowsTheSquare) {
  // Given the unit cube, when seen along each axis, then the visible lines are the four edges
  // of the square (length 4 units) and the hidden ones the square behind it (4 units).
  const Mesh cube = testing::UnitCube();
  const Vec3 dirs[] = {{0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : dirs) {
    const auto segs = HiddenLineSegments({&cube}, ParallelCamera(kCubeCentre, d, 300, kScale));
    EXPECT_NEAR(Length(segs, LineKind::kVisible), 4 * kScale, 4 * kScale * 1e-9) << d.transpose();
    EXPECT_NEAR(Length(segs, LineKind::kHidden), 4 * kScale, 4 * kScale * 1e-9) << d.transpose();
  }
}

TEST(VectorHiddenLine, CubeFromTheEightIsoViewsShowsNineEdges) {
  // Seen along a space diagonal each edge projects to length sqrt(1 - 1/3) = sqrt(2/3): nine
  // visible edges (the hexagon outline and the three edges at the near corner), three hidden
  // (at the far corner, whose projection falls exactly on the near corner's: a T-junction of
  // the hidden edges with front-face diagonals).
  const Mesh cube = testing::UnitCube();
  const double edge = std::sqrt(2.0 / 3.0) * kScale;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        const Vec3 d(sx, sy, sz);
        const auto segs = HiddenLineSegments({&cube}, ParallelCamera(kCubeCentre, d, 300, kScale));
        EXPECT_NEAR(Length(segs, LineKind::kVisible), 9 * edge, 9 * edge * 1e-9) << d.transpose();
        EXPECT_NEAR(Length(segs, LineKind::kHidden), 3 * edge, 3 * edge * 1e-9) << d.transpose();
      }
}

TEST(VectorHiddenLine, CubeInPerspectiveMatchesTheConvexReference) {
  // For a convex polyhedron an edge is visible exactly when one of its faces faces the eye.
  const Mesh cube = testing::UnitCube();
  for (const Vec3& eye : {Vec3(3, -2, 2.5), Vec3(-2, -3, 1.5), Vec3(0.5, -3, 0.5), Vec3(2.2, 1.7, -2.9)}) {
    const Camera cam = PerspectiveCamera(eye, kCubeCentre, 400, 300);
    double expectVisible = 0, expectHidden = 0;
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < 4; ++k) {
        const int a = quads[f][k], b = quads[f][(k + 1) % 4];
        if (a > b) continue;  // each edge once, from the face that runs it upward
        // The other face on edge (a, b) runs it as (b, a).
        int g = -1;
        for (int h = 0; h < 6; ++h)
          for (int j = 0; j < 4; ++j)
            if (quads[h][j] == b && quads[h][(j + 1) % 4] == a) g = h;
        auto front = [&](int q) {
          const Vec3 p0 = cube.positions[quads[q][0]], p1 = cube.positions[quads[q][1]], p2 = cube.positions[quads[q][2]];
          return (p1 - p0).cross(p2 - p0).dot(eye - p0) > 0;
        };
        const double len = (cam.ToPixel(cube.positions[a]) - cam.ToPixel(cube.positions[b])).head<2>().norm();
        (front(f) || front(g) ? expectVisible : expectHidden) += len;
      }
    const auto segs = HiddenLineSegments({&cube}, cam);
    EXPECT_NEAR(Length(segs, LineKind::kVisible), expectVisible, expectVisible * 1e-9) << eye.transpose();
    EXPECT_NEAR(Length(segs, LineKind::kHidden), expectHidden, expectHidden * 1e-9) << eye.transpose();
  }
}

TEST(VectorHiddenLine, SphereSilhouetteIsTwoPiRWithinTheTessellationBound) {
  // The projection of a convex polyhedron inscribed in the sphere (vertices on it, every point
  // within chordalError of it) is a convex polygon between the circles of radius r - err and
  // r, so its perimeter lies between 2 pi (r - err) and 2 pi r.
  const double r = 1.0;
  const Tessellated s = Sphere(r, Tolerance::Chordal(2e-3));
  for (const Vec3& d : {Vec3(1, 2, 3), Vec3(0, -1, 0), Vec3(-0.3, 0.2, 1)}) {
    const auto segs = HiddenLineSegments({&s.mesh}, ParallelCamera(Vec3::Zero(), d, 300, kScale));
    EdgeClass sil = EdgeClass::kSilhouette;
    const double visible = Length(segs, LineKind::kVisible, &sil);
    EXPECT_LE(visible, 2 * std::numbers::pi * r * kScale * (1 + 1e-12)) << d.transpose();
    EXPECT_GE(visible, 2 * std::numbers::pi * (r - s.chordalError) * kScale) << d.transpose();
    EXPECT_NEAR(Length(segs, LineKind::kVisible), visible, 1e-9);  // no other lines on a sphere
  }
}

TEST(VectorHiddenLine, InterpenetratingBoxesShowTheirIntersectionLines) {
  // Given [0,1]^3 and [0.5,1.5]^3, their surfaces cross in six segments of length 0.5.
  const Mesh a = testing::UnitCube();
  const Mesh b = a.Transformed(Transform::Translate({0.5, 0.5, 0.5}));
  const Camera cam = ParallelCamera({0.75, 0.75, 0.75}, {1, -2, 0.5}, 400, kScale);
  double total3d = 0;
  for (const FeatureEdge& e : FeatureEdges({&a, &b}, cam))
    if (e.edgeClass == EdgeClass::kIntersection) total3d += (e.b - e.a).norm();
  EXPECT_NEAR(total3d, 3.0, 1e-12);
  const auto segs = HiddenLineSegments({&a, &b}, cam);
  EdgeClass cls = EdgeClass::kIntersection;
  EXPECT_GT(Length(segs, LineKind::kVisible, &cls), 0.4 * kScale);
  EXPECT_GT(Length(segs, LineKind::kHidden, &cls), 0.4 * kScale);
  const testing::Agreement agreement = testing::CheckAgainstRayCast({&a, &b}, cam, segs);
  EXPECT_GE(agreement.Ratio(), 0.995) << agreement.agree << "/" << agreement.total;
  EXPECT_GT(agreement.total, 300);
}

TEST(VectorHiddenLine, InterpenetratingCylindersShowTheirIntersectionCurve) {
  // Two perpendicular cylinders of radius 0.5 through each other (a Steinmetz cross).
  const Tessellated c1 = Cylinder(0.5, 3.0, Tolerance::Chordal(5e-3), true);
  const Mesh c2 = Cylinder(0.5, 3.0, Tolerance::Chordal(5e-3), true).mesh.Transformed(Transform::RotateDegrees(90, {1, 0, 0}));
  const Camera cam = ParallelCamera(Vec3::Zero(), {1, -1.5, 0.8}, 500, kScale);
  const auto segs = HiddenLineSegments({&c1.mesh, &c2}, cam);
  EdgeClass cls = EdgeClass::kIntersection;
  const double visible = Length(segs, LineKind::kVisible, &cls), hidden = Length(segs, LineKind::kHidden, &cls);
  EXPECT_GT(visible, 1.0 * kScale);
  EXPECT_GT(hidden, 1.0 * kScale);
  const testing::Agreement agreement = testing::CheckAgainstRayCast({&c1.mesh, &c2}, cam, segs);
  EXPECT_GE(agreement.Ratio(), 0.995) << agreement.agree << "/" << agreement.total;
}

TEST(VectorHiddenLine, AgreesWithRayCastOnATorusAndInPerspective) {
  const Mesh torus = testing::GridTorus(32, 14).Transformed(Transform::RotateDegrees(35, {1, 0.3, 0}));
  for (const Camera& cam : {ParallelCamera(Vec3::Zero(), {0.2, -1, 0.6}, 500, 90.0),
                            PerspectiveCamera({1.5, -5, 3}, Vec3::Zero(), 500, 400)}) {
    HiddenLineOptions opt;
    opt.edges.creaseAngle = 0.5;  // the grid torus shows some creases too
    const auto segs = HiddenLineSegments({&torus}, cam, opt);
    EXPECT_GT(Length(segs, LineKind::kHidden), 10.0);
    const testing::Agreement agreement = testing::CheckAgainstRayCast({&torus}, cam, segs);
    EXPECT_GE(agreement.Ratio(), 0.995) << agreement.agree << "/" << agreement.total;
    EXPECT_GT(agreement.total, 500);
  }
}

TEST(VectorHiddenLine, CoplanarOverlappingFacesHideNothing) {
  // Two overlapping squares in the plane z = 0, seen from above and obliquely: edges lying in
  // the other square's plane are not behind it, so both outlines stay visible.
  const Mesh a = Square(0, 0, 1, 0), b = Square(0.5, 0.25, 1, 0);
  for (const Vec3& d : {Vec3(0, 0, 1), Vec3(0.3, -0.5, 1)}) {
    const Camera cam = ParallelCamera({0.75, 0.6, 0}, d, 400, kScale);
    HiddenLineOptions opt;
    opt.edges.intersections = true;
    const auto segs = HiddenLineSegments({&a, &b}, cam, opt);
    EXPECT_EQ(Length(segs, LineKind::kHidden), 0.0);
    double expect = 0;
    for (const Mesh* m : {&a, &b})
      for (int k = 0; k < 4; ++k)
        expect += (cam.ToPixel(m->positions[k]) - cam.ToPixel(m->positions[(k + 1) % 4])).head<2>().norm();
    EXPECT_NEAR(Length(segs, LineKind::kVisible), expect, expect * 1e-9);
  }
}

TEST(VectorHiddenLine, EdgeExactlyAlongAnOccludersBorder) {
  // The lower square's left edge lies exactly below the upper square's right edge; over
  // y in [0.5, 1] it is behind that border (hidden, drawn by the border), above y = 1 visible.
  const Mesh upper = Square(0, 0, 1, 1), lower = Square(1, 0.5, 1, 0);
  const Camera cam = ParallelCamera({1, 0.75, 0.5}, {0, 0, 1}, 400, kScale);
  const auto segs = HiddenLineSegments({&upper, &lower}, cam);
  EXPECT_NEAR(Length(segs, LineKind::kVisible), 7.5 * kScale, 7.5 * kScale * 1e-9);
  EXPECT_NEAR(Length(segs, LineKind::kHidden), 0.5 * kScale, 0.5 * kScale * 1e-9);
  // Swapped in depth, nothing is hidden.
  const Mesh lower2 = Square(1, 0.5, 1, 2);
  const auto segs2 = HiddenLineSegments({&upper, &lower2}, cam);
  EXPECT_NEAR(Length(segs2, LineKind::kVisible), 7.5 * kScale, 7.5 * kScale * 1e-9);
  EXPECT_NEAR(Length(segs2, LineKind::kHidden), 0.5 * kScale, 0.5 * kScale * 1e-9);  // the upper's edge now
}

TEST(VectorHiddenLine, LongThinTrianglesHideExactlyTheirWidth) {
  // A strip 1e-4 wide and 10 long (two triangles of aspect 1e5) in front of a unit square
  // crosses its left and right edges: hidden length 2e-4.
  const double w = 1e-4;
  Mesh strip;
  strip.positions = {{-5, 0.5, 1}, {5, 0.5, 1}, {5, 0.5 + w, 1}, {-5, 0.5 + w, 1}};
  strip.triangles = {{0, 1, 2}, {0, 2, 3}};
  const Mesh square = Square(0, 0, 1, 0);
  const Camera cam = ParallelCamera({0.5, 0.5, 0.5}, {0, 0, 1}, 400, kScale);
  HiddenLineOptions opt;
  const auto segs = HiddenLineSegments({&strip, &square}, cam, opt);
  EXPECT_NEAR(Length(segs, LineKind::kHidden), 2 * w * kScale, 2 * w * kScale * 1e-6);
}

TEST(VectorHiddenLine, DegenerateTrianglesNeitherCrashNorOcclude) {
  // The cube with zero-area triangles added (repeated index, collinear corners, a needle across
  // the front): the same lines as the plain cube.
  Mesh cube = testing::UnitCube();
  cube.positions.push_back({0.5, 0, 0});
  cube.positions.push_back({0.5, 0.5, 2});
  cube.positions.push_back({0.5, 0.5, -1});
  cube.positions.push_back({0.5, 0.5, 0.5});
  cube.triangles.push_back({0, 1, 8});    // collinear along an edge
  cube.triangles.push_back({6, 6, 2});    // repeated index
  cube.triangles.push_back({9, 10, 11});  // a needle through the cube
  const Mesh plain = testing::UnitCube();
  const Camera cam = ParallelCamera(kCubeCentre, {1, -1, 1}, 300, kScale);
  const auto segs = HiddenLineSegments({&cube}, cam);
  const auto ref = HiddenLineSegments({&plain}, cam);
  EXPECT_NEAR(Length(segs, LineKind::kVisible), Length(ref, LineKind::kVisible), 1e-9);
  // Not closed any more only through the degenerate ones: their edges are skipped, the rest is
  // closed, so culling still applies and the hidden lines match too.
  EXPECT_NEAR(Length(segs, LineKind::kHidden), Length(ref, LineKind::kHidden), 1e-9);
}

TEST(VectorHiddenLine, CameraInsideAndNextToTheModel) {
  // Eye inside the cube and just outside a face: no crash, everything inside the viewport.
  const Mesh cube = testing::UnitCube();
  for (const Vec3& eye : {Vec3(0.5, 0.5, 0.5), Vec3(0.5, -0.06, 0.5), Vec3(1.02, 0.5, 1.01)}) {
    const Camera cam = PerspectiveCamera(eye, eye + Vec3(0.1, 1, 0.05), 320, 240, 1.4);
    const auto segs = HiddenLineSegments({&cube}, cam);
    for (const ScreenSegment& s : segs)
      for (const Vec3& p : {s.a, s.b}) {
        EXPECT_GE(p.x(), -1e-6);
        EXPECT_LE(p.x(), 320 + 1e-6);
        EXPECT_GE(p.y(), -1e-6);
        EXPECT_LE(p.y(), 240 + 1e-6);
      }
    const testing::Agreement agreement = testing::CheckAgainstRayCast({&cube}, cam, segs);
    EXPECT_GE(agreement.Ratio(), 0.995) << eye.transpose() << " " << agreement.agree << "/" << agreement.total;
  }
}

TEST(VectorHiddenLine, FlatRegionsShowNoInnerEdgesAndChainsJoin) {
  // A square split into a 4 x 4 grid of triangles draws only its outline, as one polyline.
  Mesh grid;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) grid.positions.push_back({i / 4.0, j / 4.0, 0});
  for (std::uint32_t j = 0; j < 4; ++j)
    for (std::uint32_t i = 0; i < 4; ++i) {
      const std::uint32_t v = j * 5 + i;
      grid.triangles.push_back({v, v + 1, v + 6});
      grid.triangles.push_back({v, v + 6, v + 5});
    }
  const Camera cam = ParallelCamera({0.5, 0.5, 0}, {0.2, -0.3, 1}, 300, kScale);
  const Drawing d = HiddenLineDrawing(grid, cam);
  ASSERT_EQ(d.lines.size(), 1u);
  EXPECT_EQ(d.lines[0].points.size(), 17u);  // closed loop of 16 boundary segments
  EXPECT_EQ(d.lines[0].edgeClass, EdgeClass::kBoundary);
  EXPECT_EQ(d.lines[0].points.front(), d.lines[0].points.back());
}

TEST(VectorHiddenLine, ParallelResultEqualsTheSerialOneExactly) {
  // Given a scene with thousands of drawn edges (a creased torus through a sphere, so there
  // are many chunks of edges and intersection lines), from a parallel and a perspective
  // camera, when the edges are tested by 2 to 8 threads, then the pieces are exactly the
  // serial ones, in the same order.
  const Mesh torus = testing::GridTorus(96, 40).Transformed(Transform::RotateDegrees(35, {1, 0.3, 0}));
  const Mesh sphere = Sphere(0.6, Tolerance::Chordal(1e-3)).mesh.Transformed(Transform::Translate({0.9, 0, 0}));
  for (const Camera& cam : {ParallelCamera(Vec3::Zero(), {0.2, -1, 0.6}, 800, 150.0),
                            PerspectiveCamera({1.5, -5, 3}, Vec3::Zero(), 800, 600)}) {
    HiddenLineOptions opt;
    opt.edges.creaseAngle = 0.1;  // the rings of the torus are creases
    opt.threads = 1;
    const std::vector<ScreenSegment> serial = HiddenLineSegments({&torus, &sphere}, cam, opt);
    ASSERT_GT(serial.size(), 2000u);
    for (int threads : {2, 3, 8}) {
      opt.threads = threads;
      const std::vector<ScreenSegment> parallel = HiddenLineSegments({&torus, &sphere}, cam, opt);
      ASSERT_EQ(parallel.size(), serial.size()) << threads;
      for (std::size_t i = 0; i < serial.size(); ++i) {
        const ScreenSegment& x = serial[i];
        const ScreenSegment& y = parallel[i];
        ASSERT_TRUE(x.a == y.a && x.b == y.b && x.kind == y.kind && x.edgeClass == y.edgeClass && x.object == y.object)
            << "segment " << i << " with " << threads << " threads";
      }
    }
  }
}

}  // namespace
}  // namespace gestalt
