// Primitives tessellated to a tolerance: topology, orientation, the reported bound against the
// measured deviation (kernel/mesh/deviation.h), area and volume within what the tolerance
// implies, minimal segment counts, hard cases and refusals.
#include "kernel/mesh/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "kernel/core/error.h"
#include "kernel/mesh/deviation.h"
#include "kernel/mesh/internal/geodesic.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/mesh/openscad_primitives.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

// Local checks (independent of the validation module): every undirected edge is used exactly
// twice, once in each direction; the Euler characteristic over the used vertices.
struct Shape {
  bool closedOriented = true;
  long euler = 0;
};

Shape CheckShape(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::set<std::uint32_t> used;
  for (const Triangle& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      ++directed[{t[k], t[(k + 1) % 3]}];
      used.insert(t[k]);
    }
  }
  Shape s;
  std::size_t undirected = 0;
  for (const auto& [edge, count] : directed) {
    const auto twin = directed.find({edge.second, edge.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) s.closedOriented = false;
    if (edge.first < edge.second) ++undirected;
  }
  s.euler = long(used.size()) - long(undirected) + long(m.triangles.size());
  return s;
}

double Volume(const Mesh& m) {
  const Vec3 c = m.Bounds().Center();
  double v = 0.0;
  for (const Triangle& t : m.triangles) {
    v += (m.positions[t[0]] - c).dot((m.positions[t[1]] - c).cross(m.positions[t[2]] - c));
  }
  return v / 6.0;
}

double Area(const Mesh& m) {
  double a = 0.0;
  for (const Triangle& t : m.triangles) {
    a += 0.5 * (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]).norm();
  }
  return a;
}

// Given a tessellation and its exact surface, then: closed, oriented, the right Euler
// characteristic, vertices on the surface, positive volume, and the measured deviation (both
// ways) within the reported bound, which is within the tolerance. Returns the measurement.
Deviation CheckTessellation(const Tessellated& t, const ExactSurface& surface, double tol, double size,
                            long euler) {
  const Shape s = CheckShape(t.mesh);
  EXPECT_TRUE(s.closedOriented);
  EXPECT_EQ(s.euler, euler);
  EXPECT_GT(Volume(t.mesh), 0.0);
  EXPECT_EQ(t.mesh.faceIds.size(), t.mesh.triangles.size());
  double offSurface = 0.0;
  for (const Vec3& p : t.mesh.positions) offSurface = std::max(offSurface, surface.distance(p));
  EXPECT_LE(offSurface, 1e-14 * size);
  EXPECT_LE(t.chordalError, tol);
  const Deviation d = MeasureDeviation(t.mesh, surface);
  EXPECT_LE(d.meshToSurface, t.chordalError);
  EXPECT_LE(d.surfaceToMesh, t.chordalError);
  return d;
}

const double kTolerances[] = {1e-1, 1e-2, 1e-3, 1e-4};

TEST(Box, TwelveExactTrianglesWithFaceIds) {
  // Given a box 1 x 2 x 3, when tessellated (also centred), then 12 triangles, closed,
  // outward, volume 6, bounds as asked, and each face id on two triangles of its side.
  for (bool center : {false, true}) {
    const Mesh m = Box({1, 2, 3}, center);
    EXPECT_EQ(m.TriangleCount(), 12u);
    const Shape s = CheckShape(m);
    EXPECT_TRUE(s.closedOriented);
    EXPECT_EQ(s.euler, 2);
    EXPECT_NEAR(Volume(m), 6.0, 1e-14);
    EXPECT_NEAR(Area(m), 22.0, 1e-14);
    const Vec3 lo = center ? Vec3(-0.5, -1, -1.5) : Vec3::Zero();
    EXPECT_TRUE(m.Bounds().min.isApprox(lo));
    for (std::size_t f = 0; f < 12; ++f) {
      const Triangle& t = m.triangles[f];
      const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
      const int axis = int(m.faceIds[f] / 2);
      const double sign = m.faceIds[f] % 2 ? 1.0 : -1.0;
      EXPECT_GT(sign * n[axis], 0.0) << "triangle " << f;
    }
  }
  EXPECT_THROW(Box({0, 1, 1}), InvalidInput);
  EXPECT_THROW(Box({1, -1, 1}), InvalidInput);
  EXPECT_THROW(Box({1, 1, std::numeric_limits<double>::infinity()}), InvalidInput);
}

TEST(Sphere, MeetsEachToleranceWithExactBoundAndFewTriangles) {
  for (double tol : kTolerances) {
    SCOPED_TRACE(tol);
    const Tessellated t = Sphere(1.0, Tolerance::Chordal(tol));
    const Deviation d = CheckTessellation(t, SphereSurface(1.0), tol, 1.0, 2);
    // The bound is exact for an inscribed polyhedron: the measurement finds nearly all of it.
    EXPECT_GE(d.Max(), 0.98 * t.chordalError);
    // Inscribed and convex: between the balls of radius 1 - bound and 1.
    const double inner = 1.0 - t.chordalError;
    EXPECT_LT(Volume(t.mesh), 4.0 / 3.0 * kPi);
    EXPECT_GT(Volume(t.mesh), 4.0 / 3.0 * kPi * inner * inner * inner);
    EXPECT_LT(Area(t.mesh), 4.0 * kPi);
    EXPECT_GT(Area(t.mesh), 4.0 * kPi * inner * inner);
    // Minimal within the family: every geodesic sphere with fewer triangles misses tol.
    using internal::GeodesicBase;
    for (GeodesicBase base : {GeodesicBase::kTetrahedron, GeodesicBase::kOctahedron, GeodesicBase::kIcosahedron}) {
      for (int n = 1; internal::BaseFaceCount(base) * n * n < int(t.mesh.TriangleCount()); ++n) {
        EXPECT_GT(internal::MaxInscribedSag(internal::GeodesicSphere(base, n, 1.0, 1.1), 1.0).sag, tol);
      }
    }
    // Fewer triangles than OpenSCAD's UV sphere with the smallest $fn meeting tol.
    int fn = 3;
    while (internal::MaxInscribedSag(OpenScadSphere(1.0, {double(fn)}), 1.0).sag > tol) ++fn;
    EXPECT_LT(t.mesh.TriangleCount(), OpenScadSphere(1.0, {double(fn)}).TriangleCount());
  }
}

TEST(SphereHausdorff, ExactForInscribedSpheresAndBoxes) {
  // An inscribed geodesic sphere deviates by its exact sag, which Sphere reports.
  const Tessellated s = Sphere(2.0, Tolerance::Chordal(1e-3));
  EXPECT_NEAR(SphereHausdorff(s.mesh, Vec3::Zero(), 2.0), s.chordalError, 1e-12);
  // The cube [-1, 1]^3 against the unit sphere: its corners are sqrt(3) - 1 out, its face
  // centres touch; against a sphere of radius 2 its face centres are 1 in.
  const Mesh cube = Box({2, 2, 2}, true).Transformed(Transform::Translate({5, 0, 0}));
  EXPECT_NEAR(SphereHausdorff(cube, {5, 0, 0}, 1.0), std::sqrt(3.0) - 1.0, 1e-12);
  EXPECT_NEAR(SphereHausdorff(cube, {5, 0, 0}, 2.0), 1.0, 1e-12);
  EXPECT_THROW(SphereHausdorff(Mesh{}, Vec3::Zero(), 1.0), InvalidInput);
}

TEST(Sphere, HonoursTheAngleTolerance) {
  // Given a coarse chordal tolerance but a 5 degree angle limit, then the angle decides.
  const double angle = 5.0 * kPi / 180.0;
  const Tessellated coarse = Sphere(1.0, Tolerance::Chordal(0.1));
  const Tessellated t = Sphere(1.0, {0.1, angle});
  EXPECT_GT(coarse.angleError, angle);
  EXPECT_LE(t.angleError, angle);
  EXPECT_NEAR(t.angleError, internal::MaxNormalAngle(t.mesh), 0.0);
  EXPECT_GT(t.mesh.TriangleCount(), coarse.mesh.TriangleCount());
}

TEST(UvSphere, ClosedGenusZeroWithEveryVertexOnTheSphere) {
  const Mesh m = UvSphere(2.0, 12, 5);
  EXPECT_EQ(m.positions.size(), 2u + 12u * 4u);
  EXPECT_EQ(m.TriangleCount(), 2u * 12u * 4u);
  EXPECT_EQ(m.faceIds.size(), m.TriangleCount());
  for (const Vec3& p : m.positions) EXPECT_NEAR(p.norm(), 2.0, 1e-15);
  const Shape s = CheckShape(m);
  EXPECT_TRUE(s.closedOriented);
  EXPECT_EQ(s.euler, 2);
  // Inscribed and convex: positive volume below the ball's.
  EXPECT_GT(Volume(m), 0.0);
  EXPECT_LT(Volume(m), 4.0 / 3.0 * kPi * 8.0);
  EXPECT_THROW(UvSphere(1.0, 2, 4), InvalidInput);
  EXPECT_THROW(UvSphere(1.0, 8, 1), InvalidInput);
  EXPECT_THROW(UvSphere(-1.0, 8, 4), InvalidInput);
  EXPECT_THROW(UvSphere(std::numeric_limits<double>::quiet_NaN(), 8, 4), InvalidInput);
}

TEST(Cylinder, MeetsEachToleranceWithMinimalSegments) {
  for (double tol : kTolerances) {
    SCOPED_TRACE(tol);
    const double r = 1.0, h = 2.0;
    const Tessellated t = Cylinder(r, h, Tolerance::Chordal(tol));
    const Deviation d = CheckTessellation(t, FrustumSurface(r, r, 0.0, h), tol, h, 2);
    EXPECT_GE(d.Max(), 0.98 * t.chordalError);
    // Side 2n and caps n - 2 each; n - 1 segments would miss the tolerance.
    const int n = int(t.mesh.TriangleCount() + 4) / 4;
    EXPECT_EQ(t.mesh.TriangleCount(), std::size_t(4 * n - 4));
    EXPECT_GT(internal::CircleSag(r, n - 1), tol);
    EXPECT_DOUBLE_EQ(t.chordalError, internal::CircleSag(r, n) + 8.0 * std::numeric_limits<double>::epsilon() * h);
    // The inscribed n-gon prism: volume pi r^2 h f exactly, f = n sin(2 pi / n) / 2 pi.
    const double f = n * std::sin(2.0 * kPi / n) / (2.0 * kPi);
    EXPECT_NEAR(Volume(t.mesh), kPi * r * r * h * f, 1e-12);
    EXPECT_GT(f, (1.0 - tol) * (1.0 - tol));
    const double inner = r - tol;
    EXPECT_LT(Area(t.mesh), 2.0 * kPi * r * (r + h));
    EXPECT_GT(Area(t.mesh), 2.0 * kPi * inner * (inner + h));
  }
  // Centred: z from -h/2 to h/2; face ids 0 side, 1 bottom, 2 top.
  const Tessellated c = Cylinder(1.0, 2.0, Tolerance::Chordal(1e-2), true);
  EXPECT_DOUBLE_EQ(c.mesh.Bounds().min.z(), -1.0);
  EXPECT_DOUBLE_EQ(c.mesh.Bounds().max.z(), 1.0);
  for (std::size_t f = 0; f < c.mesh.TriangleCount(); ++f) {
    const Triangle& tri = c.mesh.triangles[f];
    const double z = (c.mesh.positions[tri[0]] + c.mesh.positions[tri[1]] + c.mesh.positions[tri[2]]).z() / 3.0;
    const std::uint32_t expected = std::abs(z) < 0.99 ? 0u : (z < 0 ? 1u : 2u);
    EXPECT_EQ(c.mesh.faceIds[f], expected);
  }
}

TEST(Cylinder, QuarterPointsAreExactAndTheAngleLimitHolds) {
  const Tessellated t = Cylinder(2.0, 1.0, {1e-1, kPi / 16});  // 32 segments from the angle
  EXPECT_LE(t.angleError, kPi / 16 + 1e-15);
  EXPECT_EQ(t.mesh.TriangleCount(), std::size_t(4 * 32 - 4));
  std::set<std::pair<double, double>> xy;
  for (const Vec3& p : t.mesh.positions) xy.insert({p.x(), p.y()});
  for (auto q : {std::pair{2.0, 0.0}, {0.0, 2.0}, {-2.0, 0.0}, {0.0, -2.0}}) EXPECT_TRUE(xy.count(q));
}

TEST(Cone, FrustaAndApexConesMeetEachTolerance) {
  struct Case {
    double r1, r2;
  };
  for (Case c : {Case{1.0, 0.5}, Case{1.0, 0.0}, Case{0.0, 1.0}, Case{0.25, 1.0}}) {
    for (double tol : kTolerances) {
      SCOPED_TRACE(testing::Message() << c.r1 << " " << c.r2 << " " << tol);
      const double h = 1.5;
      const Tessellated t = Cone(c.r1, c.r2, h, Tolerance::Chordal(tol));
      const Deviation d = CheckTessellation(t, FrustumSurface(c.r1, c.r2, 0.0, h), tol, h, 2);
      EXPECT_GE(d.Max(), 0.98 * t.chordalError);
      const bool apex = c.r1 == 0.0 || c.r2 == 0.0;
      const std::size_t tri = t.mesh.TriangleCount();
      const int n = apex ? int(tri + 2) / 2 : int(tri + 4) / 4;  // apex: n side + n - 2 cap
      EXPECT_EQ(tri, apex ? std::size_t(2 * n - 2) : std::size_t(4 * n - 4));
      EXPECT_EQ(t.mesh.VertexCount(), apex ? std::size_t(n + 1) : std::size_t(2 * n));
      EXPECT_GT(internal::CircleSag(std::max(c.r1, c.r2), n - 1), tol);
      const double f = n * std::sin(2.0 * kPi / n) / (2.0 * kPi);
      const double exact = kPi * h / 3.0 * (c.r1 * c.r1 + c.r1 * c.r2 + c.r2 * c.r2);
      EXPECT_NEAR(Volume(t.mesh), exact * f, 1e-12);
    }
  }
}

TEST(Cone, AngleLimitUsesTheTiltedNormals) {
  // A flat cone's side normals are nearly vertical, so few segments keep them within 10
  // degrees; a cylinder needs 36.
  const double angle = 10.0 * kPi / 180.0;
  const Tessellated flat = Cone(1.0, 0.0, 0.1, {0.5, angle});
  const Tessellated cyl = Cylinder(1.0, 0.1, {0.5, angle});
  EXPECT_LE(flat.angleError, angle);
  EXPECT_LE(cyl.angleError, angle + 1e-15);
  EXPECT_EQ(cyl.mesh.TriangleCount(), std::size_t(4 * 36 - 4));
  EXPECT_LT(flat.mesh.TriangleCount(), cyl.mesh.TriangleCount() / 2);
}

TEST(Torus, GenusOneWithinTheDerivedBound) {
  const double major = 1.0, minor = 0.4;
  for (double tol : kTolerances) {
    SCOPED_TRACE(tol);
    const Tessellated t = Torus(major, minor, Tolerance::Chordal(tol));
    const Deviation d = CheckTessellation(t, TorusSurface(major, minor), tol, major + minor, 0);
    // The two-stage bound is nearly tight at the outer equator.
    EXPECT_GE(d.Max(), 0.9 * t.chordalError);
    // The surface lies in the shell minor +- tol around the centre circle.
    const double v = Volume(t.mesh);
    EXPECT_LT(v, 2.0 * kPi * kPi * major * (minor + tol) * (minor + tol));
    EXPECT_GT(v, 2.0 * kPi * kPi * major * (minor - tol) * (minor - tol));
  }
}

TEST(Torus, SegmentCountsMinimiseTheTriangleCount) {
  // Given the bound a (1 - cos(pi / M)) + (R + a cos(pi / M)) (1 - cos(pi / N)), when the counts
  // are chosen, then no pair (N', M') with fewer triangles meets the same tolerance.
  const double major = 2.0, minor = 0.5, tol = 1e-3;
  const Tessellated t = Torus(major, minor, Tolerance::Chordal(tol));
  const long triangles = long(t.mesh.TriangleCount());
  for (long m = 3; m < 400; ++m) {
    const double rho = major + minor * std::cos(kPi / m);
    for (long n = 3; 2 * n * m < triangles; ++n) {
      EXPECT_GT(internal::CircleSag(minor, int(m)) + internal::CircleSag(rho, int(n)), tol) << n << " x " << m;
    }
  }
}

TEST(Torus, HonoursTheAngleTolerance) {
  const double angle = 3.0 * kPi / 180.0;
  const Tessellated t = Torus(1.0, 0.25, {0.05, angle});
  // 120 meridians: the angle is met exactly, up to the rounding of the normals.
  EXPECT_LE(t.angleError, angle * (1.0 + 1e-12));
  EXPECT_EQ(CheckShape(t.mesh).euler, 0);
}

TEST(Primitives, TinyAndHugeSizesWithProportionalTolerance) {
  for (double s : {1e-6, 1e6}) {
    SCOPED_TRACE(s);
    const double tol = 1e-3 * s;
    const Tessellated sphere = Sphere(s, Tolerance::Chordal(tol));
    const Tessellated unitSphere = Sphere(1.0, Tolerance::Chordal(1e-3));
    EXPECT_EQ(sphere.mesh.TriangleCount(), unitSphere.mesh.TriangleCount());
    CheckTessellation(sphere, SphereSurface(s), tol, s, 2);
    CheckTessellation(Cylinder(s, s, Tolerance::Chordal(tol)), FrustumSurface(s, s, 0.0, s), tol, s, 2);
    CheckTessellation(Cone(s, 0.0, s, Tolerance::Chordal(tol)), FrustumSurface(s, 0.0, 0.0, s), tol, s, 2);
    CheckTessellation(Torus(2 * s, s, Tolerance::Chordal(tol)), TorusSurface(2 * s, s), tol, 3 * s, 0);
  }
}

TEST(Primitives, ToleranceJustBelowTheRadius) {
  // Given tol = 0.999 r, then the coarsest closed shapes: a tetrahedron (sag 2r/3), a
  // triangular prism or pyramid, a 3 x 3 torus.
  const Tolerance tol = Tolerance::Chordal(0.999);
  const Tessellated s = Sphere(1.0, tol);
  EXPECT_EQ(s.mesh.TriangleCount(), 4u);
  EXPECT_NEAR(s.chordalError, 2.0 / 3.0, 1e-12);
  CheckTessellation(s, SphereSurface(1.0), 0.999, 1.0, 2);
  EXPECT_EQ(Cylinder(1.0, 1.0, tol).mesh.TriangleCount(), 8u);
  EXPECT_EQ(Cone(1.0, 0.0, 1.0, tol).mesh.TriangleCount(), 4u);
  const Tessellated t = Torus(3.0, 1.0, tol);
  CheckTessellation(t, TorusSurface(3.0, 1.0), 0.999, 4.0, 0);
}

TEST(Primitives, RefuseBadParameters) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const Tolerance ok = Tolerance::Chordal(1e-2);
  for (double bad : {0.0, -1.0, inf, nan}) {
    EXPECT_THROW(Sphere(bad, ok), InvalidInput);
    EXPECT_THROW(Cylinder(bad, 1.0, ok), InvalidInput);
    EXPECT_THROW(Cylinder(1.0, bad, ok), InvalidInput);
    EXPECT_THROW(Cone(1.0, 1.0, bad, ok), InvalidInput);
    EXPECT_THROW(Torus(bad, 0.5, ok), InvalidInput);
    EXPECT_THROW(Torus(1.0, bad, ok), InvalidInput);
    EXPECT_THROW(Sphere(1.0, Tolerance::Chordal(bad)), InvalidInput);
  }
  EXPECT_THROW(Cone(-1.0, 1.0, 1.0, ok), InvalidInput);
  EXPECT_THROW(Cone(0.0, 0.0, 1.0, ok), InvalidInput);
  EXPECT_THROW(Cone(nan, 1.0, 1.0, ok), InvalidInput);
  EXPECT_THROW(Torus(1.0, 1.0, ok), InvalidInput);  // major <= minor
  EXPECT_THROW(Torus(1.0, 2.0, ok), InvalidInput);
  EXPECT_THROW(Sphere(1.0, Tolerance::Chordal(1.0)), InvalidInput);  // tolerance >= size
  EXPECT_THROW(Cylinder(1.0, 5.0, Tolerance::Chordal(2.0)), InvalidInput);
  EXPECT_THROW(Torus(2.0, 0.5, Tolerance::Chordal(0.5)), InvalidInput);
  EXPECT_THROW(Sphere(1.0, {1e-2, nan}), InvalidInput);
  // More than eps::kMaxSegments segments, or more than kMaxPrimitiveTriangles triangles.
  EXPECT_THROW(Cylinder(1.0, 1.0, Tolerance::Chordal(2e-12)), InvalidInput);
  EXPECT_THROW(Cylinder(1.0, 1.0, {0.1, 1e-7}), InvalidInput);
  EXPECT_THROW(Torus(2.0, 1.0, Tolerance::Chordal(2e-12)), InvalidInput);
  EXPECT_THROW(Sphere(1.0, Tolerance::Chordal(1e-9)), InvalidInput);
}

}  // namespace
}  // namespace gestalt
