// Silhouette algorithm for height fields (6.3.2): a plane seen from above hides nothing; a
// bumpy field agrees with a ray cast against its triangulated grid; hidden pieces on request.
#include <gtest/gtest.h>

#include <cmath>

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

TEST(VectorHeightField, BumpsAgreeWithARayCast) {
  // Given a bumpy field seen from low, when drawn with hidden pieces, then sample points along
  // every curve are visible or hidden as the ray cast against the triangulated grid says,
  // away from a 1-pixel band around the other curves.
  const HeightField h = HeightField::Sample(
      [](double x, double y) { return 0.35 * std::exp(-8 * ((x - 0.2) * (x - 0.2) + (y + 0.4) * (y + 0.4))) + 0.1 * std::sin(3 * x); },
      -1, 1, -1, 1, 40, 24);
  const Camera cam = FieldCamera(0.8);
  HeightFieldOptions opt;
  opt.keepHidden = true;
  const Drawing d = DrawHeightField(h, cam, opt);
  EXPECT_GT(TotalLength(d, LineKind::kHidden), 50.0);
  const Mesh mesh = GridMesh(h);
  // Projected curves, for the band.
  std::vector<std::vector<Vec2>> curves(h.ny);
  for (int j = 0; j < h.ny; ++j)
    for (int i = 0; i < h.nx; ++i) curves[j].push_back(cam.ToPixel({h.X(i), h.Y(j), h.At(i, j)}).head<2>());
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
  int agree = 0, total = 0;
  for (int j = 0; j < h.ny; ++j)
    for (int i = 0; i + 1 < h.nx; ++i)
      for (double t : {0.25, 0.75}) {
        const Vec3 p = (1 - t) * Vec3(h.X(i), h.Y(j), h.At(i, j)) + t * Vec3(h.X(i + 1), h.Y(j), h.At(i + 1, j));
        const Vec2 q = cam.ToPixel(p).head<2>();
        bool near = false;
        for (int o = 0; o < h.ny && !near; ++o)
          if (o != j)
            for (std::size_t k = 1; k < curves[o].size() && !near; ++k)
              near = testing::SegmentDistance(q, curves[o][k - 1], curves[o][k]) < 1.0;
        if (near) continue;
        bool found;
        const LineKind kind = kindAt(q, found);
        ASSERT_TRUE(found) << q.transpose();
        ++total;
        agree += (kind == LineKind::kHidden) == testing::PointHidden({&mesh}, cam, p);
      }
  EXPECT_GT(total, 300);
  EXPECT_GE(double(agree) / total, 0.98) << agree << "/" << total;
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
