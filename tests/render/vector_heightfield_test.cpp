// Silhouette algorithm for height fields (6.3.2): a plane seen from above hides nothing; a
// bumpy field agrees with a ray cast against its triangulated grid; hidden pieces on request.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "kernel/core/error.h"
#include "render/heightfield.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

Mesh GridMesh(const HeightField& h) {
  Mesh m;
  for (int j = 0; j < h.ny; ++j)
    for (int i = 0; i < h.nx; ++i) m.positions.push_back({h.X(i), h.Y(j), h.At(i, j)});
  for (int j = 0; j + 1 < h.ny; ++j)
    for (int i = 0; i + 1 < h.nx; ++i) {
      const std::uint32_t v = j * h.nx + i;
      m.triangles.push_back({v, v + 1, v + 1 + std::uint32_t(h.nx)});
      m.triangles.push_back({v, v + 1 + std::uint32_t(h.nx), v + std::uint32_t(h.nx)});
    }
  return m;
}

Camera FieldCamera(double elevation) {
  Camera c = Camera::LookAt({0.3, -3.0, elevation}, {0, 0, 0}, {0, 0, 1});
  c.Orthographic(1.6, 1.6, 0.1, 20).Viewport(400, 300);
  return c;
}

TEST(VectorHeightField, APlaneSeenFromAboveHidesNothing) {
  const HeightField h = HeightField::Sample([](double, double) { return 0.0; }, -1, 1, -1, 1, 12, 10);
  const Camera cam = FieldCamera(2.0);
  HeightFieldOptions opt;
  opt.keepHidden = true;
  const Drawing d = DrawHeightField(h, cam, opt);
  double expect = 0;
  for (int j = 0; j < h.ny; ++j)
    expect += (cam.ToPixel({h.X(h.nx - 1), h.Y(j), 0}) - cam.ToPixel({h.X(0), h.Y(j), 0})).head<2>().norm();
  EXPECT_NEAR(TotalLength(d, LineKind::kVisible), expect, expect * 1e-9);
  EXPECT_NEAR(TotalLength(d, LineKind::kHidden), 0.0, 1e-9);
  EXPECT_EQ(d.lines.size(), std::size_t(h.ny));  // one polyline per curve
}

// Sample points along every curve of `h` drawn by `cam` (with hidden pieces): the fraction
// whose kind agrees with the ray cast against the triangulated grid, away from a 1-pixel band
// around the other curves (where a sample cannot tell its own line from a crossing one).
struct Agreement {
  int agree = 0, total = 0;
  double Ratio() const { return total ? double(agree) / total : 0.0; }
};

Agreement RayCastAgreement(const HeightField& h, const Camera& cam, bool alongX = true) {
  HeightFieldOptions opt;
  opt.keepHidden = true;
  opt.alongX = alongX;
  const Drawing d = DrawHeightField(h, cam, opt);
  const Mesh mesh = GridMesh(h);
  const int curveCount = alongX ? h.ny : h.nx, sampleCount = alongX ? h.nx : h.ny;
  auto world = [&](int c, int k) {
    const int i = alongX ? k : c, j = alongX ? c : k;
    return Vec3(h.X(i), h.Y(j), h.At(i, j));
  };
  std::vector<std::vector<Vec2>> curves(curveCount);  // projected, for the band
  for (int c = 0; c < curveCount; ++c)
    for (int k = 0; k < sampleCount; ++k) curves[c].push_back(cam.ToPixel(world(c, k)).head<2>());
  auto kindAt = [&](const Vec2& q, bool& found) {
    found = false;
    for (const Polyline& l : d.lines)
      for (std::size_t k = 1; k < l.points.size(); ++k)
        if (testing::SegmentDistance(q, l.points[k - 1], l.points[k]) < 1e-6) {
          found = true;
          return l.kind;
        }
    return LineKind::kVisible;
  };
  Agreement r;
  for (int c = 0; c < curveCount; ++c)
    for (int k = 0; k + 1 < sampleCount; ++k)
      for (double t : {0.25, 0.75}) {
        const Vec3 p = (1 - t) * world(c, k) + t * world(c, k + 1);
        const Vec2 q = cam.ToPixel(p).head<2>();
        bool near = false;
        for (int o = 0; o < curveCount && !near; ++o)
          if (o != c)
            for (std::size_t m = 1; m < curves[o].size() && !near; ++m)
              near = testing::SegmentDistance(q, curves[o][m - 1], curves[o][m]) < 1.0;
        if (near) continue;
        bool found;
        const LineKind kind = kindAt(q, found);
        EXPECT_TRUE(found) << q.transpose();
        ++r.total;
        r.agree += (kind == LineKind::kHidden) == testing::PointHidden({&mesh}, cam, p);
      }
  return r;
}

TEST(VectorHeightField, BumpsAgreeWithARayCast) {
  // Given a bumpy field seen from low, when drawn with hidden pieces, then sample points along
  // every curve are visible or hidden as the ray cast against the triangulated grid says.
  const HeightField h = HeightField::Sample(
      [](double x, double y) { return 0.35 * std::exp(-8 * ((x - 0.2) * (x - 0.2) + (y + 0.4) * (y + 0.4))) + 0.1 * std::sin(3 * x); },
      -1, 1, -1, 1, 40, 24);
  const Agreement r = RayCastAgreement(h, FieldCamera(0.8));
  EXPECT_GT(r.total, 300);
  EXPECT_GE(r.Ratio(), 0.98) << r.agree << "/" << r.total;
}

// A parallel camera looking at the origin from direction `towardEye`.
Camera ViewFrom(const Vec3& towardEye, bool perspective = false) {
  Camera c = Camera::LookAt(3.0 * towardEye.normalized(), {0, 0, 0}, {0, 0, 1});
  if (perspective) c.Perspective(0.9, 4.0 / 3.0, 0.1, 20);
  else c.Orthographic(1.7, 1.7, 0.1, 20);
  c.Viewport(400, 300);
  return c;
}

TEST(VectorHeightField, SteepRidgeAt45DegreesAgreesWithARayCast) {
  // Given a steep ridge along x (height 0.6, half-width ~0.15) seen at 45 degrees from either
  // side, when drawn, then its front slope is visible and what lies behind it hidden as the
  // ray cast says. Measured: 100% agreement; the order by each curve's middle depth, before,
  // drew the ridge's top row ahead of its front slope and agreed on 71% (front slope hidden).
  const HeightField h = HeightField::Sample([](double, double y) { return 0.6 * std::exp(-(y * y) / (0.15 * 0.15)); },
                                            -1, 1, -1, 1, 30, 41);
  for (const Vec3& d : {Vec3(0, -1, 1), Vec3(0.2, 1, 1)}) {
    const Agreement r = RayCastAgreement(h, ViewFrom(d));
    std::printf("ridge from (%g, %g, %g): %d / %d agree\n", d.x(), d.y(), d.z(), r.agree, r.total);
    EXPECT_GT(r.total, 300);
    EXPECT_GE(r.Ratio(), 0.98) << d.transpose();
  }
}

TEST(VectorHeightField, CraterAgreesWithARayCastInEveryOrientation) {
  // Given a crater (a rim of height 0.5 at radius 0.5 round a bowl 0.2 deep), when drawn at
  // 45 degrees with curves along x and along y and in perspective, then the far inner wall is
  // visible and the near one hidden as the ray cast says. Measured: 99.6-100% (49-50% with the
  // order by middle depth).
  const HeightField h = HeightField::Sample(
      [](double x, double y) {
        const double r = std::hypot(x, y);
        return 0.5 * std::exp(-std::pow((r - 0.5) / 0.15, 2)) - 0.2 * std::exp(-std::pow(r / 0.3, 2));
      },
      -1, 1, -1, 1, 36, 36);
  struct Case {
    Vec3 d;
    bool alongX, perspective;
  };
  for (const Case& c : {Case{Vec3(0.1, -1, 1), true, false}, Case{Vec3(1, 0.15, 1), false, false},
                        Case{Vec3(-0.3, 1, 1.2), true, true}}) {
    const Agreement r = RayCastAgreement(h, ViewFrom(c.d, c.perspective), c.alongX);
    std::printf("crater from (%g, %g, %g)%s: %d / %d agree\n", c.d.x(), c.d.y(), c.d.z(), c.perspective ? " perspective" : "",
                r.agree, r.total);
    EXPECT_GT(r.total, 300);
    EXPECT_GE(r.Ratio(), 0.98) << c.d.transpose();
  }
}

TEST(VectorHeightField, MalformedFieldsAreRefused) {
  HeightField h;
  h.nx = 1;
  h.ny = 3;
  h.z = {0, 0, 0};
  EXPECT_THROW(DrawHeightField(h, FieldCamera(1)), InvalidInput);
  EXPECT_THROW(HeightField::Sample([](double, double) { return 0.0; }, 0, 1, 0, 1, 1, 5), InvalidInput);
}

}  // namespace
}  // namespace gestalt
