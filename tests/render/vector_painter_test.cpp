// Painter's algorithm: the drawn order agrees with the nearest surface at sample pixels (an
// independent per-pixel depth reference), a cyclic overlap is split, interpenetrating
// triangles are split, degenerate input does not crash.
#include <gtest/gtest.h>

#include <cmath>

#include "render/painter.h"
#include "support/test_meshes.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

// 2D point in convex polygon (either orientation), strictly inside by `margin` pixels.
bool Inside(const std::vector<Vec2>& poly, const Vec2& q, double margin) {
  int sign = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const Vec2 e = b - a;
    const double len = e.norm();
    if (len == 0) continue;
    const double c = (e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x())) / len;
    if (std::abs(c) < margin) return false;
    const int s = c > 0 ? 1 : -1;
    if (sign == 0) sign = s;
    else if (s != sign) return false;
  }
  return true;
}

struct Hit {
  int object = -1;
  int face = -1;
};

// Nearest triangle at pixel q: screen-space depth interpolated over each projected triangle;
// `ambiguous` when q is within `band` pixels of a projected triangle edge.
struct ScreenTriangle {
  Vec3 s[3];
  int object, face;
};

std::vector<ScreenTriangle> Project(const std::vector<const Mesh*>& objects, const Camera& cam) {
  std::vector<ScreenTriangle> out;
  for (int o = 0; o < int(objects.size()); ++o)
    for (int f = 0; f < int(objects[o]->triangles.size()); ++f) {
      ScreenTriangle t{{}, o, f};
      for (int k = 0; k < 3; ++k) t.s[k] = cam.ToPixel(objects[o]->positions[objects[o]->triangles[f][k]]);
      out.push_back(t);
    }
  return out;
}

Hit Nearest(const std::vector<ScreenTriangle>& tris, const Vec2& q, double band, bool& ambiguous) {
  Hit best;
  double bestDepth = INFINITY;
  ambiguous = false;
  {
    for (const ScreenTriangle& t : tris) {
      const Vec3* s = t.s;
      const int o = t.object, f = t.face;
      const Vec2 a = s[0].head<2>(), b = s[1].head<2>(), c = s[2].head<2>();
      const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
      if (std::abs(area) < 1e-12) continue;
      const double l0 = ((b - q).x() * (c - q).y() - (b - q).y() * (c - q).x()) / area;
      const double l1 = ((c - q).x() * (a - q).y() - (c - q).y() * (a - q).x()) / area;
      const double l2 = 1 - l0 - l1;
      const bool in = l0 >= 0 && l1 >= 0 && l2 >= 0;
      const std::vector<Vec2> tri{a, b, c};
      if (in != Inside(tri, q, band) && (in || testing::SegmentDistance(q, a, b) < band ||
                                         testing::SegmentDistance(q, b, c) < band ||
                                         testing::SegmentDistance(q, c, a) < band))
        ambiguous = true;
      if (!in) continue;
      const double depth = l0 * s[0].z() + l1 * s[1].z() + l2 * s[2].z();
      if (depth < bestDepth) bestDepth = depth, best = {o, f};
    }
  }
  return best;
}

// Fraction of unambiguous sample pixels whose last (topmost) painted polygon is the nearest
// triangle.
double Agreement(const std::vector<const Mesh*>& objects, const Camera& cam, const Drawing& d, int* samples) {
  int agree = 0, total = 0;
  const std::vector<ScreenTriangle> tris = Project(objects, cam);
  for (double y = 0.5; y < cam.Height(); y += 3)
    for (double x = 0.5; x < cam.Width(); x += 3) {
      const Vec2 q(x, y);
      bool ambiguous;
      const Hit ref = Nearest(tris, q, 1.0, ambiguous);
      if (ambiguous) continue;
      Hit top;
      for (const FilledPolygon& p : d.polygons)
        if (Inside(p.points, q, 0.0)) top = {int(p.object), int(p.sourceFace)};
      ++total;
      agree += top.object == ref.object && top.face == ref.face;
    }
  *samples = total;
  return total ? double(agree) / total : 1.0;
}

// A bar (two triangles) from a to b of half-width w, its depth z going from za to zb.
Mesh Bar(const Vec2& a, const Vec2& b, double w, double za, double zb) {
  const Vec2 dir = (b - a).normalized();
  const Vec2 n(-dir.y() * w, dir.x() * w);
  Mesh m;
  m.positions = {{a.x() - n.x(), a.y() - n.y(), za}, {b.x() - n.x(), b.y() - n.y(), zb},
                 {b.x() + n.x(), b.y() + n.y(), zb}, {a.x() + n.x(), a.y() + n.y(), za}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(VectorPainter, ThreeMutuallyOverlappingBarsNeedASplit) {
  // Given three bars along the sides of a triangle, each high at its start and low at its end,
  // so that each lies on top of the next and below the previous (no order exists), when
  // painted, then some polygon was split and the drawn order matches the nearest surface.
  std::vector<Vec2> corner;
  for (int i = 0; i < 3; ++i) corner.push_back({std::cos(2 * M_PI * i / 3 + 0.3), std::sin(2 * M_PI * i / 3 + 0.3)});
  std::vector<Mesh> bars;
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = corner[i], b = corner[(i + 1) % 3];
    const Vec2 ext = 0.25 * (b - a).normalized();
    bars.push_back(Bar(a - ext, b + ext, 0.12, 1.0, 0.0));
  }
  const std::vector<const Mesh*> objects{&bars[0], &bars[1], &bars[2]};
  const Camera cam = testing::ParallelCamera({0, 0, 0.5}, {0, 0, 1}, 240, 90.0);
  const PainterResult r = Paint(objects, cam);
  EXPECT_GT(r.splits, 0u);
  EXPECT_GT(r.drawing.polygons.size(), 6u);
  int samples;
  EXPECT_GE(Agreement(objects, cam, r.drawing, &samples), 0.995);
  EXPECT_GT(samples, 500);
}

TEST(VectorPainter, InterpenetratingTrianglesAreSplit) {
  Mesh a, b;
  a.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 1}};
  a.triangles = {{0, 1, 2}};
  b.positions = {{-1, 1, 0}, {1, 1, 0}, {0, -1, 1}};
  b.triangles = {{0, 2, 1}};
  const std::vector<const Mesh*> objects{&a, &b};
  const Camera cam = testing::ParallelCamera({0, 0, 0.5}, {0.1, -0.2, 1}, 200, 80.0);
  const PainterResult r = Paint(objects, cam);
  EXPECT_GT(r.splits, 0u);
  int samples;
  EXPECT_GE(Agreement(objects, cam, r.drawing, &samples), 0.995);
  EXPECT_GT(samples, 300);
}

TEST(VectorPainter, TorusAndCubeAgreeWithTheNearestSurface) {
  const Mesh torus = testing::GridTorus(18, 9).Transformed(Transform::RotateDegrees(55, {1, 0.2, 0}));
  const Mesh cube = testing::UnitCube().Transformed(Transform::Translate({-0.5, -0.5, -0.5}));
  for (const Camera& cam : {testing::ParallelCamera(Vec3::Zero(), {0.3, -1, 0.4}, 260, 45.0),
                            testing::PerspectiveCamera({2, -6, 3}, Vec3::Zero(), 260, 200)}) {
    const std::vector<const Mesh*> objects{&torus, &cube};
    const PainterResult r = Paint(objects, cam);
    int samples;
    EXPECT_GE(Agreement(objects, cam, r.drawing, &samples), 0.995);
    EXPECT_GT(samples, 1000);
  }
}

TEST(VectorPainter, FlatShadedAndCulled) {
  // The iso cube: three faces (six triangles) after culling, three distinct shades.
  const Mesh cube = testing::UnitCube();
  const PainterResult r = Paint({&cube}, testing::ParallelCamera({0.5, 0.5, 0.5}, {1, -1, 1}, 200, 80.0));
  ASSERT_EQ(r.drawing.polygons.size(), 6u);
  EXPECT_EQ(r.splits, 0u);
  for (const FilledPolygon& p : r.drawing.polygons) {
    EXPECT_GT(p.fill.r, 0.0);
    EXPECT_LE(p.fill.r, 1.0);
  }
}

TEST(VectorPainter, DegenerateTrianglesDoNotCrash) {
  Mesh m = testing::Tetrahedron();
  m.positions.push_back({0.5, 0, 0});
  m.triangles.push_back({0, 1, 4});
  m.triangles.push_back({2, 2, 2});
  const PainterResult r = Paint({&m}, testing::ParallelCamera({0.3, 0.3, 0.3}, {1, 2, 3}, 100, 50.0));
  EXPECT_LE(r.drawing.polygons.size(), 4u);
  EXPECT_GE(r.drawing.polygons.size(), 1u);
}

}  // namespace
}  // namespace gestalt
