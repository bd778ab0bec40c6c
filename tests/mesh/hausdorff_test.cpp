#include "kernel/mesh/primitives.h"
#include "kernel/mesh/hausdorff.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/hausdorff_cells.h"
#include "kernel/mesh/internal/triangle_bvh.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

// An n x n grid of quads (two triangles each) over [x0, x0 + size] x [y0, y0 + size] at z,
// vertex (i, j) at index j * (n + 1) + i.
Mesh Grid(int n, double size = 1.0, double x0 = 0.0, double y0 = 0.0, double z = 0.0) {
  Mesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) m.positions.emplace_back(x0 + size * i / n, y0 + size * j / n, z);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const auto v = static_cast<std::uint32_t>(j * (n + 1) + i);
      const auto w = static_cast<std::uint32_t>(n + 1);
      m.triangles.push_back({v, v + 1, v + w + 1});
      m.triangles.push_back({v, v + w + 1, v + w});
    }
  }
  return m;
}

// The requested error the result must meet for these options and meshes.
double Requested(const Mesh& a, const Mesh& b, const HausdorffOptions& o) {
  BBox box = a.Bounds();
  box.Add(b.Bounds());
  return std::max(o.absoluteError, o.relativeError * box.Diagonal());
}

// The invariants every converged result satisfies against an exact reference.
void ExpectBrackets(const HausdorffResult& r, double exact, double requested) {
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.lower, exact);
  EXPECT_GE(r.upper, exact);
  EXPECT_LE(r.upper - r.lower, requested);
  EXPECT_LE(std::abs(r.value() - exact), r.bound());
}

TEST(Hausdorff, IdenticalMeshesGiveZero) {
  // Given a mesh and itself, when the distance is computed, then the bracket is [0, <= err].
  const Mesh sphere = UvSphere(1.0, 32, 16);
  const HausdorffResult r = SymmetricHausdorff(sphere, sphere);
  EXPECT_EQ(r.lower, 0.0);
  ExpectBrackets(r, 0.0, Requested(sphere, sphere, {}));
}

TEST(Hausdorff, ParallelSquaresAtDistance) {
  // Given two unit squares 0.3 apart, differently tessellated, the distance is exactly 0.3.
  const Mesh a = Grid(3);
  const Mesh b = Grid(5, 1.0, 0.0, 0.0, 0.3);
  const HausdorffOptions o{.relativeError = 1e-6};
  const HausdorffResult r = SymmetricHausdorff(a, b, o);
  EXPECT_NEAR(r.lower, 0.3, 1e-12);
  ExpectBrackets(r, 0.3, Requested(a, b, o));
  ExpectBrackets(OneSidedHausdorff(b, a, o), 0.3, Requested(a, b, o));
}

TEST(Hausdorff, SquareShiftedInItsPlane) {
  // Given a unit square and a copy shifted by (0.25, 0.25) in its plane, the farthest point
  // is a corner, at 0.25 * sqrt(2) from the other square's corner; sideways by 0.25 alone,
  // a whole edge is at 0.25.
  const Mesh a = Grid(4);
  const Mesh diagonal = Grid(3, 1.0, 0.25, 0.25);
  const HausdorffOptions o{.relativeError = 1e-7};
  ExpectBrackets(SymmetricHausdorff(a, diagonal, o), 0.25 * std::sqrt(2.0), Requested(a, diagonal, o));
  ExpectBrackets(OneSidedHausdorff(diagonal, a, o), 0.25 * std::sqrt(2.0), Requested(a, diagonal, o));
  const Mesh sideways = Grid(7, 1.0, 0.25, 0.0);
  ExpectBrackets(SymmetricHausdorff(a, sideways, o), 0.25, Requested(a, sideways, o));
}

TEST(Hausdorff, BentSquareGivesTheLift) {
  // Given a two-triangle unit square and a subdivided one whose centre vertex is lifted by h,
  // the lifted vertex is the farthest point: h(bent, flat) = h, and h(flat, bent) < h.
  const double h = 0.1;
  const Mesh flat = Grid(1);
  Mesh bent = Grid(4);
  bent.positions[2 * 5 + 2].z() = h;
  const HausdorffOptions o{.relativeError = 1e-6};
  ExpectBrackets(SymmetricHausdorff(flat, bent, o), h, Requested(flat, bent, o));
  ExpectBrackets(OneSidedHausdorff(bent, flat, o), h, Requested(flat, bent, o));
  EXPECT_LT(OneSidedHausdorff(flat, bent, o).upper, h);
}

TEST(Hausdorff, MaximumInsideATriangleIsFound) {
  // Given one large triangle A lying on a grid B with one square cell (side 0.125) cut out
  // under A's interior (away from A's centroid), A's corners are on B (distance 0) but the
  // cell centre is 0.0625 from B's remaining triangles: a vertex-only sampling would answer 0.
  Mesh b = Grid(16, 2.0, -0.5, -0.5);
  const std::size_t cell = 2 * (7 * 16 + 5);  // cell (5, 7): [0.125, 0.25] x [0.375, 0.5]
  b.triangles.erase(b.triangles.begin() + static_cast<std::ptrdiff_t>(cell), b.triangles.begin() + static_cast<std::ptrdiff_t>(cell) + 2);
  Mesh a;
  a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  a.triangles = {{0, 1, 2}};
  const HausdorffOptions o{.relativeError = 1e-6};
  const HausdorffResult r = OneSidedHausdorff(a, b, o);
  ExpectBrackets(r, 0.0625, Requested(a, b, o));
  EXPECT_NEAR(r.from.x(), 0.1875, 1e-3);
  EXPECT_NEAR(r.from.y(), 0.4375, 1e-3);
  EXPECT_GT(r.refinements, 0u);
}

// max over triangles of (r - distance from the centre to the triangle): how far inside the
// exact sphere of radius r the mesh gets (its vertices are on the sphere).
double Sagitta(const Mesh& m, double r) {
  double worst = 0.0;
  for (const Triangle& t : m.triangles) {
    const Vec3 &p = m.positions[t[0]], &q = m.positions[t[1]], &s = m.positions[t[2]];
    const Vec3 n = (q - p).cross(s - p);
    if (n.squaredNorm() == 0.0) continue;
    worst = std::max(worst, r - std::abs(p.dot(n.normalized())));  // the plane; a lower bound of the
  }                                                                // distance (the foot is inside for
  return worst;                                                    // these near-equilateral faces)
}

TEST(Hausdorff, ConcentricSpheres) {
  // Given spheres of radius 1 and 1.1 tessellated differently, with all vertices on the
  // exact spheres: every point of one is within [r - s, r] of the centre, s its sagitta, so
  // the distance lies in [0.1 - s_outer, 0.1 + s_inner].
  const Mesh inner = UvSphere(1.0, 64, 32);
  const Mesh outer = UvSphere(1.1, 48, 24);
  const double sInner = Sagitta(inner, 1.0), sOuter = Sagitta(outer, 1.1);
  const HausdorffOptions o{.relativeError = 1e-5};
  const HausdorffResult r = SymmetricHausdorff(inner, outer, o);
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.lower, 0.1 - std::max(sInner, sOuter));
  EXPECT_LE(r.upper, 0.1 + std::max(sInner, sOuter) + Requested(inner, outer, o));
  EXPECT_LE(r.upper - r.lower, Requested(inner, outer, o));
  EXPECT_NEAR(r.value(), 0.1, 0.01);
}

TEST(Hausdorff, OneSidedIsAsymmetric) {
  // Given a small square inside a large one (same plane): h(small, large) = 0 and
  // h(large, small) = the large corner to the small corner = 0.4 * sqrt(2).
  const Mesh large = Grid(2);
  const Mesh small = Grid(3, 0.2, 0.4, 0.4);
  const HausdorffOptions o{.relativeError = 1e-7};
  const double err = Requested(large, small, o);
  ExpectBrackets(OneSidedHausdorff(small, large, o), 0.0, err);
  ExpectBrackets(OneSidedHausdorff(large, small, o), 0.4 * std::sqrt(2.0), err);
  ExpectBrackets(SymmetricHausdorff(small, large, o), 0.4 * std::sqrt(2.0), err);
}

TEST(Hausdorff, RandomHeightFieldsBracketTheReference) {
  // Given a grid with random vertex heights over the flat square of the same extent, the
  // farthest point is the highest vertex (distance to the plane, piecewise linear), and the
  // flat square is nearer to the bumpy one than that: the symmetric distance is max |z|.
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> height(-0.05, 0.05);
    Mesh bumpy = Grid(8);
    double highest = 0.0;
    for (Vec3& p : bumpy.positions) {
      p.z() = height(rng);
      highest = std::max(highest, std::abs(p.z()));
    }
    const Mesh flat = Grid(3);
    for (double rel : {1e-3, 1e-5, 1e-7}) {
      const HausdorffOptions o{.relativeError = rel};
      ExpectBrackets(SymmetricHausdorff(flat, bumpy, o), highest, Requested(flat, bumpy, o));
    }
  }
}

// A UV sphere with every vertex moved radially by a random amount in [-amp, amp].
Mesh BumpySphere(int segments, int rings, double amp, unsigned seed) {
  Mesh m = UvSphere(1.0, segments, rings);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amp, amp);
  for (Vec3& p : m.positions) p *= 1.0 + u(rng);
  return m;
}

// Random points on the triangles of m (uniform barycentric, fixed seed).
std::vector<Vec3> PointsOn(const Mesh& m, std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, m.triangles.size() - 1);
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < count; ++i) {
    const Triangle& t = m.triangles[pick(rng)];
    double a = u(rng), b = u(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    out.push_back(m.positions[t[0]] + a * (m.positions[t[1]] - m.positions[t[0]]) + b * (m.positions[t[2]] - m.positions[t[0]]));
  }
  return out;
}

TEST(Hausdorff, UpperBoundHoldsAgainstDenseSampling) {
  // Given two differently tessellated bumpy spheres (no analytic answer), every sampled point
  // of A is at most `upper` from B, and the attained `lower` is within the bracket width of
  // the best sample (a bound that cut corners would fail the first, a loose one the second).
  for (unsigned seed : {11u, 12u}) {
    const Mesh a = BumpySphere(40, 20, 0.02, seed);
    const Mesh b = BumpySphere(31, 17, 0.02, seed + 100);
    for (double rel : {1e-3, 1e-5}) {
      const HausdorffOptions o{.relativeError = rel};
      const HausdorffResult r = OneSidedHausdorff(a, b, o);
      ASSERT_TRUE(r.converged);
      const std::vector<double> d = PointDistances(PointsOn(a, 100'000, seed), b);
      const double sampled = *std::max_element(d.begin(), d.end());
      EXPECT_LE(sampled, r.upper) << seed << " " << rel;
      EXPECT_GE(r.lower, sampled - Requested(a, b, o)) << seed << " " << rel;
      EXPECT_LE(r.upper - r.lower, Requested(a, b, o));
    }
  }
}

TEST(HausdorffCells, EveryCellBoundHoldsAgainstDenseSampling) {
  // Given a bumpy sphere B and random triangles T of every size near it (from much smaller
  // to larger than B's triangles, straddling its edges and vertices), the cell bound is at
  // least the largest distance to B over a dense grid of points of T. This checks each bound
  // (single triangle, split, Lipschitz) directly, where the whole algorithm would hide a
  // wrong one behind the attained lower bound.
  const Mesh b = BumpySphere(24, 12, 0.05, 5);
  const internal::TriangleBvh tree(b);
  const internal::CellBounds bounds(tree);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(-4.0, -0.5), offset(-1.5, -4.0);
  int tight = 0;
  for (int trial = 0; trial < 600; ++trial) {
    // Near the surface, at 10^-1.5 .. 10^-4 inside or outside.
    const Vec3 centre = Vec3(u(rng), u(rng), u(rng)).normalized() * (1.0 + (trial % 2 ? 1 : -1) * std::pow(10.0, offset(rng)));
    const double size = std::pow(10.0, scale(rng));
    std::vector<internal::DistanceSample> samples(3);
    for (auto& smp : samples) {
      smp.p = centre + size * Vec3(u(rng), u(rng), u(rng));
      const internal::ClosestHit hit = tree.Closest(smp.p);
      smp.d2 = hit.d2;
      smp.tri = hit.tri;
    }
    const internal::HausdorffCell cell = bounds.Make(samples, 0, 1, 2, samples[0].tri, -1.0);
    double sampled = 0.0;
    constexpr int kGrid = 60;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; i + j <= kGrid; ++j) {
        const Vec3 p = samples[0].p + (double(i) / kGrid) * (samples[1].p - samples[0].p) +
                       (double(j) / kGrid) * (samples[2].p - samples[0].p);
        sampled = std::max(sampled, std::sqrt(tree.Closest(p).d2));
      }
    }
    ASSERT_GE(cell.upper, sampled * (1 - 1e-12)) << "trial " << trial << " size " << size;
    if (cell.upper <= sampled + 0.05 * size) ++tight;
  }
  // And the bounds are not vacuous: most cells are within 5% of their size.
  EXPECT_GT(tight, 300);
}

TEST(HausdorffCells, CoverRadiusIsTheFarthestPointFromTheCorners) {
  // Given random acute and obtuse triangles, no point of the triangle is farther than the
  // cover radius from its nearest corner, and the farthest sampled point nearly reaches it.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 p[3] = {{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
    const double r = internal::CoverRadius(p[0], p[1], p[2]);
    double farthest = 0.0;
    constexpr int kGrid = 200;
    for (int i = 0; i <= kGrid; ++i) {
      for (int j = 0; i + j <= kGrid; ++j) {
        const Vec3 x = p[0] + (double(i) / kGrid) * (p[1] - p[0]) + (double(j) / kGrid) * (p[2] - p[0]);
        farthest = std::max(farthest, std::min({(x - p[0]).norm(), (x - p[1]).norm(), (x - p[2]).norm()}));
      }
    }
    ASSERT_GE(r, farthest) << trial;
    EXPECT_LE(r, 2.0 * farthest) << trial;  // half the longest edge of an obtuse one is loose, not vacuous
  }
}

TEST(Hausdorff, ResultDoesNotDependOnTheThreadCount) {
  // Given the same input, one thread and all threads give bit-identical results (the batches
  // follow the heap order and each writes only its own slots).
  const Mesh a = BumpySphere(40, 20, 0.02, 31);
  const Mesh b = BumpySphere(31, 17, 0.02, 32);
  const HausdorffResult all = SymmetricHausdorff(a, b, {.relativeError = 1e-6});
  HausdorffResult one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = SymmetricHausdorff(a, b, {.relativeError = 1e-6});
  }
  EXPECT_EQ(all.lower, one.lower);
  EXPECT_EQ(all.upper, one.upper);
  EXPECT_EQ(all.from, one.from);
  EXPECT_EQ(all.refinements, one.refinements);
}

TEST(Hausdorff, WorkLimitStopsWithAValidBracket) {
  // Given the cut-out grid case and a work limit far too small, the result says so and still
  // brackets the exact 0.0625.
  Mesh b = Grid(16, 2.0, -0.5, -0.5);
  const std::size_t cell = 2 * (7 * 16 + 5);
  b.triangles.erase(b.triangles.begin() + static_cast<std::ptrdiff_t>(cell), b.triangles.begin() + static_cast<std::ptrdiff_t>(cell) + 2);
  Mesh a;
  a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  a.triangles = {{0, 1, 2}};
  for (std::size_t limit : {0u, 8u, 40u}) {
    const HausdorffResult r = OneSidedHausdorff(a, b, {.relativeError = 1e-9, .maxRefinements = limit});
    EXPECT_FALSE(r.converged) << limit;
    EXPECT_LE(r.refinements, limit);
    EXPECT_LE(r.lower, 0.0625);
    EXPECT_GE(r.upper, 0.0625);
  }
}

TEST(Hausdorff, DegenerateTargetIsItsSegment) {
  // Given a target whose only triangle is collinear (the segment [0, 2] on the x axis, its
  // longest edge listed first) and a triangle beyond its end, the farthest point of the
  // triangle is (4, 0, 0), at 2 from the segment's end.
  Mesh segment;
  segment.positions = {{0, 0, 0}, {2, 0, 0}, {1, 0, 0}};
  segment.triangles = {{0, 1, 2}};
  Mesh a;
  a.positions = {{3, 0, 0}, {3, 1, 0}, {4, 0, 0}};
  a.triangles = {{0, 1, 2}};
  const HausdorffOptions o{.relativeError = 1e-7};
  ExpectBrackets(OneSidedHausdorff(a, segment, o), 2.0, Requested(a, segment, o));
  // The segment to the triangle: its point (0, 0, 0) is 3 from the triangle.
  ExpectBrackets(OneSidedHausdorff(segment, a, o), 3.0, Requested(a, segment, o));
  // A point-like target: all corners equal.
  Mesh point;
  point.positions = {{0, 0, 5}};
  point.triangles = {{0, 0, 0}};
  ExpectBrackets(OneSidedHausdorff(a, point, o), std::sqrt(16.0 + 25.0), Requested(a, point, o));
}

TEST(Hausdorff, PointDistancesMatchHandValues) {
  const Mesh square = Grid(2);
  const std::vector<double> d = PointDistances({{0.5, 0.5, 1.0}, {2.0, 0.5, 0.0}, {2.0, 2.0, 0.0}, {0.3, 0.7, 0.0}}, square);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_DOUBLE_EQ(d[0], 1.0);
  EXPECT_DOUBLE_EQ(d[1], 1.0);
  EXPECT_DOUBLE_EQ(d[2], std::sqrt(2.0));
  EXPECT_EQ(d[3], 0.0);
}

TEST(Hausdorff, BadInputIsRefused) {
  const Mesh good = Grid(1);
  Mesh empty;
  EXPECT_THROW(SymmetricHausdorff(good, empty), InvalidInput);
  EXPECT_THROW(OneSidedHausdorff(empty, good), InvalidInput);
  Mesh badIndex = good;
  badIndex.triangles[0][1] = 99;
  EXPECT_THROW(SymmetricHausdorff(good, badIndex), InvalidInput);
  Mesh nan = good;
  nan.positions[0].x() = std::nan("");
  EXPECT_THROW(OneSidedHausdorff(nan, good), InvalidInput);
  Mesh huge = good;
  huge.positions[0].x() = 1e200;
  EXPECT_THROW(OneSidedHausdorff(good, huge), InvalidInput);
  EXPECT_THROW(SymmetricHausdorff(good, good, {.relativeError = -1.0}), InvalidInput);
  EXPECT_THROW(SymmetricHausdorff(good, good, {.absoluteError = std::nan("")}), InvalidInput);
  EXPECT_THROW(PointDistances({{0.0, std::numeric_limits<double>::infinity(), 0.0}}, good), InvalidInput);
  EXPECT_THROW(PointDistances({{0.0, 0.0, 0.0}}, empty), InvalidInput);
}

TEST(Hausdorff, ZeroErrorIsRaisedToTheRoundingAllowance) {
  // Given a request for an exact answer, the refinement still ends, within a few times the
  // rounding allowance.
  const Mesh a = Grid(2);
  const Mesh b = Grid(2, 1.0, 0.0, 0.0, 0.5);
  const HausdorffResult r = SymmetricHausdorff(a, b, {.relativeError = 0.0});
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.lower, 0.5);
  EXPECT_GE(r.upper, 0.5);
  EXPECT_LE(r.upper - r.lower, 4 * eps::kHausdorffRoundoff * 1.5);  // diagonal 1.5
}

// Given two tessellations of the unit sphere (their distance ~1e-3 on a diagonal of ~3.5),
// when measured at the default diagonal-relative accuracy the bound is a large part of the
// distance; when asked relative to the distance (the diagonal term made small, as `gestalt
// compare` does: the loosest of the terms decides), then it is within 1% of it.
TEST(Hausdorff, DistanceRelativeAccuracy) {
  const Mesh a = UvSphere(1.0, 64, 32), b = UvSphere(1.0, 48, 24);
  HausdorffOptions o;
  const HausdorffResult coarse = SymmetricHausdorff(a, b, o);
  EXPECT_GT(coarse.bound(), 0.01 * coarse.value());
  o.relativeError = 1e-9;
  o.distanceRelativeError = 0.01;
  const HausdorffResult r = SymmetricHausdorff(a, b, o);
  EXPECT_LE(r.bound(), 0.01 * r.value());
  EXPECT_LE(r.lower, coarse.upper);  // both bracket the same exact value
  EXPECT_GE(r.upper, coarse.lower);
  o.distanceRelativeError = 1.0;  // a bad value is refused
  EXPECT_THROW(SymmetricHausdorff(a, b, o), InvalidInput);
}

}  // namespace
}  // namespace gestalt
