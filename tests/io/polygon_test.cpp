// Polygons of OBJ, OFF and PLY triangulated with their own corners (io/internal/polygons.h):
// a concave polygon is covered exactly (the issue-16 L-shaped prism: area 22, not the fan's 23
// with 12 self-intersections), a polygon crossing itself is refused at its line or byte.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "io/mesh_io.h"
#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "tests/io/io_test_support.h"

namespace gestalt {
namespace {

// The L of area 3, corners listed from the reflex corner (1, 1) so that a fan from corner 0
// would cover the notch, extruded to z = 2: area 2 * 3 + perimeter 8 * 2 = 22, volume 6.
const double kL[6][2] = {{1, 1}, {1, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 1}};

std::string LPrism(MeshFormat f) {
  std::string v, faces;
  for (double z : {0.0, 2.0})
    for (const auto& c : kL) v += std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(z) + "\n";
  const bool obj = f == MeshFormat::kObj;
  const int base = obj ? 1 : 0;
  auto face = [&](std::vector<int> c) {
    std::string s = obj ? "f" : std::to_string(c.size());
    for (int i : c) s += " " + std::to_string(i + base);
    faces += s + "\n";
  };
  face({5, 4, 3, 2, 1, 0});      // bottom, seen from below
  face({6, 7, 8, 9, 10, 11});    // top
  for (int k = 0; k < 6; ++k) face({k, (k + 1) % 6, (k + 1) % 6 + 6, k + 6});
  if (obj) {
    std::string out;
    for (std::size_t at = 0, end; (end = v.find('\n', at)) != std::string::npos; at = end + 1) out += "v " + v.substr(at, end - at + 1);
    return out + faces;
  }
  if (f == MeshFormat::kOff) return "OFF\n12 8 0\n" + v + faces;
  // PLY: the face element first (allowed), so the positions come after the polygons
  return "ply\nformat ascii 1.0\nelement face 8\nproperty list uchar int vertex_indices\nelement vertex 12\nproperty double x\n"
         "property double y\nproperty double z\nend_header\n" + faces + v;
}

TEST(Polygons, ConcaveLPrismIsCoveredExactlyInEveryFormat) {
  for (MeshFormat f : {MeshFormat::kObj, MeshFormat::kOff, MeshFormat::kPly}) {
    // Given the L-shaped prism with concave caps
    const Mesh m = ReadMeshFromMemory(LPrism(f), f, "l");
    // then the analytic area and volume, and a valid solid (no self-intersection)
    EXPECT_EQ(m.TriangleCount(), 2u * 4 + 6 * 2);
    EXPECT_NEAR(Area(m), 22.0, 1e-12);
    EXPECT_NEAR(SignedVolume(m), 6.0, 1e-12);
    const ValidationReport r = Validate(m);
    EXPECT_TRUE(r.ValidSolid()) << int(f);
    EXPECT_EQ(r.Count(DefectKind::kSelfIntersection), 0u);
  }
}

TEST(Polygons, BinaryPlyConcaveFacesBeforeVertices) {
  // Given a binary PLY whose single concave pentagon comes before its vertices
  std::string body;
  auto put = [&](auto v) { body.append(reinterpret_cast<const char*>(&v), sizeof v); };
  const double pts[5][2] = {{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}};  // a dart: area 16 - 6 = 10
  put(std::uint8_t{5});
  for (int i = 0; i < 5; ++i) put(std::int32_t(i));
  for (const auto& p : pts) put(p[0]), put(p[1]), put(0.0);
  const std::string ply = "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int vertex_indices\nelement vertex 5\n"
                          "property double x\nproperty double y\nproperty double z\nend_header\n" + body;
  const Mesh m = ReadMeshFromMemory(ply, MeshFormat::kPly, "t.ply");
  ASSERT_EQ(m.TriangleCount(), 3u);
  EXPECT_NEAR(Area(m), 10.0, 1e-12);
  for (const Triangle& t : m.triangles) {
    const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(n.z(), 0.0);  // all counter-clockwise, as the polygon
  }
}

TEST(Polygons, RandomStarPolygonsInRandomPlanes) {
  // Given star-shaped polygons (random radii: mostly concave) in random planes
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> radius(0.2, 1.0), unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + trial % 17;
    Vec3 axis(unit(rng), unit(rng), unit(rng));
    axis.normalize();
    const Vec3 u = axis.cross(std::fabs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized(), v = axis.cross(u);
    std::string obj;
    double area = 0.0;
    std::vector<Vec2> flat;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / n, r = radius(rng);
      flat.emplace_back(r * std::cos(a), r * std::sin(a));
      const Vec3 p = 10.0 * axis + flat.back().x() * u + flat.back().y() * v;
      obj += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
    }
    const Mesh m0 = ReadMeshFromMemory(obj + "f" + [&] { std::string s; for (int k = 1; k <= n; ++k) s += " " + std::to_string(k); return s; }() + "\n",
                                       MeshFormat::kObj, "s.obj");
    // then n - 2 triangles, each turning with the polygon, whose areas sum to its area
    // (shoelace of the positions as read: the decimals round)
    for (int k = 0; k < n; ++k) {
      const Vec3 &p = m0.positions[k], &q = m0.positions[(k + 1) % n];
      area += 0.5 * p.cross(q).dot(axis);
    }
    ASSERT_EQ(m0.TriangleCount(), std::size_t(n - 2));
    double sum = 0.0;
    for (const Triangle& t : m0.triangles) {
      const double twice = (m0.positions[t[1]] - m0.positions[t[0]]).cross(m0.positions[t[2]] - m0.positions[t[0]]).dot(axis);
      EXPECT_GT(twice, 0.0) << trial;
      sum += 0.5 * twice;
    }
    EXPECT_NEAR(sum, area, 1e-9) << trial;
  }
}

TEST(Polygons, SelfCrossingPolygonIsRefusedAtItsLine) {
  // A bow tie (its corners in the wrong order) and a concave pentagon crossing itself
  testing::ExpectErrorAtLine("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 4\n", MeshFormat::kObj, "t.obj", 5,
                             "a polygon of 4 corners crosses itself");
  testing::ExpectErrorAtLine("OFF\n5 1 0\n0 0 0\n4 0 0\n0 4 0\n4 4 0\n2 -1 0\n5 0 1 2 3 4\n", MeshFormat::kOff, "t.off", 8,
                             "a polygon of 5 corners crosses itself");
}

}  // namespace
}  // namespace gestalt
