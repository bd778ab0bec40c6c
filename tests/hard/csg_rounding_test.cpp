// Hard cases for the exit from exact arithmetic: results whose exact form is valid but whose
// rounding to double is not without repair (kernel/csg/rounding.cpp). Every Mesh out of
// Solid::ToMesh must be a valid solid (Validate with the exact self-intersection test), and
// volumes must agree with inclusion-exclusion over the other booleans (exact results rounded
// once: 1e-12) and with the analytic value within the tessellation's bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectValid(const Solid& s, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(s.Empty());
  const ValidationReport r = Validate(s.ToMesh());
  EXPECT_TRUE(r.ValidSolid()) << r.Count(DefectKind::kSelfIntersection) << " self-intersections, "
                              << r.Count(DefectKind::kDegenerateTriangle) << " degenerate";
}

// Given A and B, the three booleans are valid and their volumes satisfy inclusion-exclusion.
void ExpectConsistentBooleans(const Solid& a, const Solid& b, const char* what) {
  SCOPED_TRACE(what);
  const Solid u = a + b, i = a & b, d = a - b;
  ExpectValid(u, "union");
  ExpectValid(i, "intersection");
  ExpectValid(d, "difference");
  const double tol = 1e-12 * (a.Volume() + b.Volume());
  EXPECT_NEAR(u.Volume(), a.Volume() + b.Volume() - i.Volume(), tol);
  EXPECT_NEAR(d.Volume(), a.Volume() - i.Volume(), tol);
}

// The chordal error of an OpenSCAD circle of radius r with n segments (vertices on the circle).
double Chordal(double r, int n) { return r * (1.0 - std::cos(kPi / n)); }

// The planes (n, d: n.p <= d inside) of a convex closed mesh's triangles.
std::vector<std::pair<Vec3, double>> Planes(const Mesh& m) {
  std::vector<std::pair<Vec3, double>> planes;
  for (const Triangle& t : m.triangles) {
    const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    if (n.norm() > 0) planes.emplace_back(n, n.dot(m.positions[t[0]]));
  }
  return planes;
}

// The z-interval of the line (x, y, z) inside the convex polyhedron `planes` (empty: lo >= hi).
std::pair<double, double> ZInterval(const std::vector<std::pair<Vec3, double>>& planes, double x, double y) {
  double lo = -1e9, hi = 1e9;
  for (const auto& [n, d] : planes) {
    const double rest = d - n.x() * x - n.y() * y;
    if (n.z() > 0) hi = std::min(hi, rest / n.z());
    else if (n.z() < 0) lo = std::max(lo, rest / n.z());
    else if (rest < 0) return {0, 0};
  }
  return {lo, hi};
}

// The volume of convex `a` minus the union of convex `cutters`, integrated without the boolean
// engines: along each vertical line the length is exact (intervals of convex sets), summed
// by the midpoint rule on an n x n grid over [-r, r]^2.
double ConvexDifferenceVolume(const Mesh& a, const std::vector<Mesh>& cutters, double r, int n) {
  const auto pa = Planes(a);
  std::vector<std::vector<std::pair<Vec3, double>>> pc;
  for (const Mesh& c : cutters) pc.push_back(Planes(c));
  const double h = 2 * r / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -r + (i + 0.5) * h, y = -r + (j + 0.5) * h;
      const auto [lo, hi] = ZInterval(pa, x, y);
      if (!(hi > lo)) continue;
      std::vector<std::pair<double, double>> cut;
      for (const auto& p : pc) {
        auto [clo, chi] = ZInterval(p, x, y);
        clo = std::max(clo, lo), chi = std::min(chi, hi);
        if (chi > clo) cut.emplace_back(clo, chi);
      }
      std::sort(cut.begin(), cut.end());
      double covered = 0.0, end = lo;
      for (const auto& [clo, chi] : cut) {
        covered += std::max(0.0, chi - std::max(clo, end));
        end = std::max(end, chi);
      }
      sum += (hi - lo) - covered;
    }
  }
  return sum * h * h;
}

TEST(CsgRounding, SphereMinusThreeOrthogonalCylinders) {
  // Given the bench's part at $fn = 32 (cylinder edges pass within 1e-17 of sphere vertices),
  // when it is evaluated, then the mesh is a valid solid, the volume agrees with
  // sphere - (sphere & cylinders) and with the analytic value within the tessellation bound.
  const int fn = 32;
  const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
  const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = double(fn)}));
  const std::vector<CsgTree> cutters = {CsgTree::Leaf(cyl), CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {1, 0, 0})),
                                        CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {0, 1, 0}))};
  const Solid result = CsgTree::Difference(CsgTree::Leaf(sphere), cutters).Evaluate();
  ExpectValid(result, "sphere - 3 cylinders");
  const Solid inside = CsgTree::Intersection({CsgTree::Leaf(sphere), CsgTree::Union(cutters)}).Evaluate();
  ExpectValid(inside, "sphere & cylinders");
  EXPECT_NEAR(result.Volume() + inside.Volume(), sphere.Volume(), 1e-12);
  // Analytic: the volume of {|p| <= 1, x^2+y^2 >= 1/4, y^2+z^2 >= 1/4, z^2+x^2 >= 1/4}, by
  // quadrature of the z-extent over (x, y) (1.19873, error < 1e-5). The polyhedra lie within
  // the chordal error of the true surfaces (sphere: rings and segments; cylinders: segments),
  // over an area below the sphere's plus the three cylinders' walls inside it.
  const double analytic = 1.19873;
  const double chordal = std::max(Chordal(1.0, fn) + Chordal(1.0, fn / 2), Chordal(0.5, fn));
  const double area = 4 * kPi + 3 * (2 * kPi * 0.5 * 2.0);
  EXPECT_NEAR(result.Volume(), analytic, chordal * area);
  // And against the same polyhedra integrated without any boolean engine (the sphere and the
  // cylinders are convex: exact line intervals, midpoint rule over 1000 x 1000 lines; measured:
  // 1.17095983 there, 1.17095966 at 2000 x 2000, the boolean 1.17096130): within 1e-5, where the
  // tessellation bound above allows 0.5.
  const Mesh cylMesh = OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = double(fn)});
  const std::vector<Mesh> cylinders = {cylMesh, cylMesh.Transformed(Transform::RotateDegrees(90, {1, 0, 0})),
                                       cylMesh.Transformed(Transform::RotateDegrees(90, {0, 1, 0}))};
  const double integrated = ConvexDifferenceVolume(OpenScadSphere(1.0, {.fn = double(fn)}), cylinders, 1.0, 1000);
  std::printf("sphere - 3 cylinders $fn %d: boolean %.8f, integrated %.8f, analytic (smooth) %.5f\n", fn, result.Volume(), integrated, analytic);
  EXPECT_NEAR(result.Volume(), integrated, 1e-5);
}

TEST(CsgRounding, SphereMinusRotatedCylinders) {
  // Cutters at arbitrary angles: long rational intersection points, all rounded once.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 24}));
  const Solid cyl(OpenScadCylinder(3.0, 0.4, 0.4, true, {.fn = 24}));
  for (double degrees : {17.0, 45.0, 89.999}) {
    SCOPED_TRACE(degrees);
    const Solid c = cyl.Transformed(Transform::RotateDegrees(degrees, Vec3(1, 1, 0.3)));
    ExpectConsistentBooleans(sphere, c, "rotated cylinder");
  }
}

TEST(CsgRounding, CylinderGrazingASphere) {
  // A cylinder whose axis is 1e-6 and 1e-9 short of touching the sphere's ring vertex at (1,0,0)
  // ($fn = 32 puts a ring vertex on the x axis only for rings at odd polar indices; the
  // sphere's outermost points are within the chordal error of 1): grazing intersections.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 32}));
  const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = 32}));
  const double extent = sphere.Bounds().max.x();
  for (double depth : {1e-6, 1e-9}) {
    SCOPED_TRACE(depth);
    const Solid c = cyl.Transformed(Transform::Translate({extent + 0.5 - depth, 0, 0}));
    ExpectConsistentBooleans(sphere, c, "grazing cylinder");
    EXPECT_GT((sphere & c).Volume(), 0.0);
    const Solid tilted = cyl.Transformed(Transform::Translate({extent + 0.5 - depth, 0, 0}) *
                                         Transform::RotateDegrees(0.001, {1, 0, 0}));
    ExpectConsistentBooleans(sphere, tilted, "grazing tilted cylinder");
  }
}

TEST(CsgRounding, SpheresOfSlightlyDifferentTessellation) {
  // Two unit spheres, $fn 32 and 33, and a sphere against itself scaled by 1 + 1e-9: nearly
  // coincident surfaces crossing each other everywhere at grazing angles.
  const Solid a(OpenScadSphere(1.0, {.fn = 32}));
  const Solid b(OpenScadSphere(1.0, {.fn = 33}));
  ExpectConsistentBooleans(a, b, "fn 32 vs 33");
  const Solid s(OpenScadSphere(1.0, {.fn = 16}));
  const Solid c = s.Transformed(Transform::Scale(1.0 + 1e-9) * Transform::RotateDegrees(1.0, {0, 0, 1}));
  ExpectConsistentBooleans(s, c, "scaled by 1 + 1e-9 and turned");
}

// OpenSCAD's example024 at level 2, built as its .csg says (6-digit numbers): the Menger
// sponge of side 100 minus the bars of sizes 33.3333 and 11.1111 at offsets i * 33.3333 +
// k * 11.1111, rotated by the .csg's matrix for rotate([45, atan(1 / sqrt 2), 0]) and cut in
// half by z = 0. Faces that coincide in decimal (33.3333 / 2 = 33.3333 - 11.1111 - 11.1111 / 2)
// differ by an ulp in binary, so the exact result has corners within ~1e-15 of 20-unit edges:
// caps, which rounding lays onto or across those edges.
struct Bar {
  Vec3 size, at;  // a box centred at `at` (local coordinates, before the rotation)
};

// The bars of levels 1 and 2 along x, y and z (rotate([0, 0, 90]) and rotate([0, 90, 0])).
std::vector<Bar> SpongeBars() {
  const double l1 = 33.3333, l2 = 11.1111;  // as the .csg writes side / 3 and side / 9
  std::vector<Bar> bars;
  for (int axis = 0; axis < 3; ++axis) {
    auto add = [&](double l, double y, double z) {  // a bar along x through (0, y, z), turned
      if (axis == 0) bars.push_back({Vec3(110, l, l), Vec3(0, y, z)});
      if (axis == 1) bars.push_back({Vec3(l, 110, l), Vec3(-y, 0, z)});
      if (axis == 2) bars.push_back({Vec3(l, l, 110), Vec3(z, y, 0)});
    };
    add(l1, 0, 0);
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        if (i != 0 || j != 0) add(l2, i * l1, j * l1);
  }
  return bars;
}

// The volume of the cube [-50, 50]^3 minus the bars, exactly up to the rounding of the cells'
// products (relative 1e-15): the cells between consecutive bar faces are each inside a bar or
// not, tested at their centres.
double SpongeVolume(const std::vector<Bar>& bars) {
  std::array<std::vector<double>, 3> cuts;
  for (int a = 0; a < 3; ++a) {
    cuts[a] = {-50.0, 50.0};
    for (const Bar& b : bars)
      for (double s : {-0.5, 0.5}) {
        const double x = b.at[a] + s * b.size[a];
        if (x > -50.0 && x < 50.0) cuts[a].push_back(x);
      }
    std::sort(cuts[a].begin(), cuts[a].end());
    cuts[a].erase(std::unique(cuts[a].begin(), cuts[a].end()), cuts[a].end());
  }
  double volume = 0;
  for (std::size_t i = 0; i + 1 < cuts[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < cuts[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < cuts[2].size(); ++k) {
        const Vec3 lo(cuts[0][i], cuts[1][j], cuts[2][k]), hi(cuts[0][i + 1], cuts[1][j + 1], cuts[2][k + 1]);
        const Vec3 c = 0.5 * (lo + hi);
        const bool inBar = std::any_of(bars.begin(), bars.end(), [&](const Bar& b) {
          return ((c - b.at).cwiseAbs() - 0.5 * b.size).maxCoeff() < 0.0;
        });
        if (!inBar) volume += (hi - lo).prod();
      }
  return volume;
}

TEST(CsgRounding, RotatedMengerSpongeCutInHalfHasCaps) {
  // Given example024 at level 2 (as above), when evaluated and rounded, then the Mesh is a
  // valid solid (before the cap flips: 150 self-intersections, no repair) and its volume is the
  // exact one within the repair's bound: the rotated sponge is symmetric about its centre, so
  // the half above z = 0 has half the volume, det(M) times the unrotated sponge's.
  const std::vector<Bar> bars = SpongeBars();
  std::vector<CsgTree> cutters;
  for (const Bar& b : bars) cutters.push_back(CsgTree::Leaf(Solid(Box(b.size, true)), Transform::Translate(b.at)));
  const CsgTree sponge = CsgTree::Difference(CsgTree::Leaf(Solid(Box(Vec3(100, 100, 100), true))), cutters);
  Mat4 m = Mat4::Identity();
  m.block<3, 3>(0, 0) << 0.816497, 0.408248, 0.408248, 0, 0.707107, -0.707107, -0.57735, 0.57735, 0.57735;
  const CsgTree below = CsgTree::Leaf(Solid(Box(Vec3(200, 200, 200), true)), Transform::Translate({0, 0, -100}));
  const Solid half = CsgTree::Difference(sponge.Transformed(Transform::FromMatrix(m)), {below}).Evaluate();
  const Mesh mesh = half.ToMesh();
  const ValidationReport r = Validate(mesh);
  ASSERT_TRUE(r.ValidSolid()) << r.Count(DefectKind::kSelfIntersection) << " self-intersections, "
                              << r.Count(DefectKind::kDegenerateTriangle) << " degenerate";
  const long double det = (long double)m.block<3, 3>(0, 0).determinant();
  const double exact = double(det * SpongeVolume(bars) / 2);
  // The repair moves the surface by at most 64 rounds of eps::kRelative times the diagonal,
  // rounding by half an ulp (< 1e-14 here): the volume by at most that times the area.
  const double bound = 64 * eps::kRelative * mesh.Bounds().Diagonal() + 1e-14;
  EXPECT_NEAR(SignedVolume(mesh), exact, bound * Area(mesh));
  std::printf("  rotated Menger level 2 halved: %zu triangles, volume %.15g, exact %.15g, relative difference %.2e\n",
              mesh.TriangleCount(), SignedVolume(mesh), exact, std::fabs(SignedVolume(mesh) / exact - 1));
}

}  // namespace
}  // namespace gestalt
