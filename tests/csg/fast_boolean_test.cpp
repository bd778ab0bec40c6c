// The fast boolean engine (kernel/csg/fast/): its perturbed predicates against direct exact
// evaluation at concrete tiny perturbations, and its booleans against analytic volumes and
// against the exact engine (the oracle).
#include "kernel/csg/fast/fast_boolean.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kernel/csg/fast/predicates.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

using internal::PerturbedPoint;

// Orient3d of the perturbed points evaluated directly in rationals at e = 2^-40 and
// h = 2^-400 (small enough that the leading non-zero coefficient decides, for coordinates
// and directions that are small integers).
int DirectOrient3d(const std::array<Vec3, 4>& p, const std::array<Vec3, 4>& dir, const std::array<bool, 4>& moved) {
  const mpq_class e = mpq_class(1) / (mpq_class(1) << 40);
  mpq_class h = mpq_class(1) / (mpq_class(1) << 200);
  h = h * h;  // 2^-400
  std::array<std::array<mpq_class, 3>, 4> q;
  for (int i = 0; i < 4; ++i) {
    const mpq_class t[3] = {h, h * h, h * h * h};
    for (int k = 0; k < 3; ++k) {
      q[i][k] = p[i][k];
      if (moved[i]) q[i][k] += e * mpq_class(dir[i][k]) + t[k];
    }
  }
  std::array<std::array<mpq_class, 3>, 3> m;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) m[r][k] = q[r + 1][k] - q[0][k];
  const mpq_class det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return sgn(det);
}

TEST(FastPredicates, PerturbedOrientationMatchesDirectEvaluationOnDegenerateGrids) {
  // Given random points on a 3x3x3 grid (most quadruples coplanar or coincident) with random
  // small integer directions, one or two of them moved, the perturbed sign equals the exact
  // sign at a concrete tiny perturbation whenever the perturbation separates the points.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> c(0, 2), d(-2, 2), coin(0, 1);
  int degenerate = 0, checked = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    std::array<Vec3, 4> p, dir;
    std::array<bool, 4> moved;
    for (int i = 0; i < 4; ++i) {
      p[i] = Vec3(c(rng), c(rng), c(rng));
      dir[i] = Vec3(d(rng), d(rng), d(rng));
    }
    // The predicates compare one operand's points with the other's: a face of one and a
    // vertex of the other, or an edge of each.
    const int kind = coin(rng);
    moved = kind == 0 ? std::array<bool, 4>{false, false, false, true} : std::array<bool, 4>{true, true, false, false};
    if (coin(rng)) for (bool& m : moved) m = !m;
    PerturbedPoint pp[4];
    for (int i = 0; i < 4; ++i) pp[i] = {&p[i], &dir[i], moved[i]};
    const int s = internal::Orient3d(pp[0], pp[1], pp[2], pp[3]);
    const Vec3 n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.dot(p[3] - p[0]) == 0.0) ++degenerate;
    if (s == 0) continue;  // no perturbation separates them (e.g. parallel edges)
    const int direct = DirectOrient3d(p, dir, moved);
    ++checked;
    EXPECT_EQ(s, direct) << "iteration " << iter;
  }
  EXPECT_GT(degenerate, 5000);
  EXPECT_GT(checked, 15000);
}

Solid Cube(const Vec3& lo, const Vec3& hi) { return Solid(Box(hi - lo).Transformed(Transform::Translate(lo))); }

constexpr BooleanOptions kExact{BooleanEngine::kExact};
constexpr BooleanOptions kFast{BooleanEngine::kFast};
Solid Add(const Solid& a, const Solid& b) { return Union(a, b, kFast); }
Solid Sub(const Solid& a, const Solid& b) { return Difference(a, b, kFast); }
Solid And(const Solid& a, const Solid& b) { return Intersection(a, b, kFast); }

void ExpectValid(const Solid& s) {
  const ValidationReport r = Validate(s.ToMesh(), {.selfIntersections = true});
  EXPECT_TRUE(r.ValidSolid()) << (r.defects.empty() ? "" : r.defects.front().Describe(s.ToMesh()));
}

TEST(FastBoolean, OverlappingCubesGiveExactVolumes) {
  const std::size_t before = FastEngineFallbacks();
  const Solid a = Cube({0, 0, 0}, {2, 2, 2}), b = Cube({1, 1, 1}, {3, 3, 3});
  EXPECT_DOUBLE_EQ(Add(a, b).Volume(), 15.0);
  EXPECT_DOUBLE_EQ(And(a, b).Volume(), 1.0);
  EXPECT_DOUBLE_EQ(Sub(a, b).Volume(), 7.0);
  for (const Solid& s : {Add(a, b), And(a, b), Sub(a, b)}) ExpectValid(s);
  EXPECT_EQ(FastEngineFallbacks(), before);  // the fast engine did these itself
}

TEST(FastBoolean, CoincidentAndTouchingFacesAreRegularized) {
  const std::size_t before = FastEngineFallbacks();
  const Solid a = Cube({0, 0, 0}, {1, 1, 1});
  const Solid twin = Cube({0, 0, 0}, {1, 1, 1});  // equal, built apart
  EXPECT_TRUE(Sub(a, twin).Empty());
  EXPECT_DOUBLE_EQ(Add(a, twin).Volume(), 1.0);
  EXPECT_DOUBLE_EQ(And(a, twin).Volume(), 1.0);
  const Solid right = Cube({1, 0, 0}, {2, 1, 1});  // shares the face x = 1
  EXPECT_DOUBLE_EQ(Add(a, right).Volume(), 2.0);
  EXPECT_TRUE(And(a, right).Empty());
  EXPECT_DOUBLE_EQ(Sub(a, right).Volume(), 1.0);
  const Solid inner = Cube({0, 0, 0}, {0.5, 1, 1});  // shares five faces' parts with a
  EXPECT_DOUBLE_EQ(Sub(a, inner).Volume(), 0.5);
  EXPECT_DOUBLE_EQ(Add(a, inner).Volume(), 1.0);
  EXPECT_DOUBLE_EQ(And(a, inner).Volume(), 0.5);
  for (const Solid& s : {Add(a, twin), And(a, twin), Add(a, right), Sub(a, right), Sub(a, inner), Add(a, inner), And(a, inner)}) ExpectValid(s);
  EXPECT_EQ(FastEngineFallbacks(), before);
}

TEST(FastBoolean, SphereMinusThreeCylindersAgreesWithTheExactEngine) {
  const OpenScadFragments f{.fn = 32};
  const Solid sphere(OpenScadSphere(10, f));
  Solid cut = sphere;
  Solid exact = sphere;
  for (int axis = 0; axis < 3; ++axis) {
    Transform t = Transform::Translate({0, 0, -15});
    if (axis == 1) t = Transform::RotateDegrees(90, {1, 0, 0}) * t;
    if (axis == 2) t = Transform::RotateDegrees(90, {0, 1, 0}) * t;
    const Solid cyl = Solid(OpenScadCylinder(30, 5, 5, false, f)).Transformed(t);
    cut = Sub(cut, cyl);
    exact = Difference(exact, cyl, kExact);
  }
  ExpectValid(cut);
  EXPECT_NEAR(cut.Volume(), exact.Volume(), 1e-9 * exact.Volume());
}

TEST(FastBoolean, RandomChainsAgreeWithTheExactEngine) {
  // Given chains of 40 random steps (union, difference, intersection) on rotated boxes and
  // spheres (fixed seeds), each step through both engines from the same operands: every fast
  // result is a valid solid whose volume is the exact engine's within 1e-9 relative.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 16}));
  const Solid box(Box(Vec3::Constant(1.0), true));
  std::size_t steps = 0;
  const std::size_t fallbacksBefore = FastEngineFallbacks();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Solid part(Box(Vec3::Constant(3.0), true));
    for (int i = 0; i < 40; ++i) {
      const Transform t = Transform::Translate({3 * u(rng) - 1.5, 3 * u(rng) - 1.5, 3 * u(rng) - 1.5}) *
                          Transform::RotateDegrees(360 * u(rng), Vec3(u(rng), u(rng), u(rng) + 0.1)) *
                          Transform::Scale(0.4 + 0.8 * u(rng));
      const Solid op = (u(rng) < 0.5 ? sphere : box).Transformed(t);
      const double k = u(rng);
      const internal::BooleanOp kind = k < 0.45 ? internal::BooleanOp::kUnion : k < 0.9 ? internal::BooleanOp::kDifference
                                                                                       : internal::BooleanOp::kIntersection;
      auto apply = [&](const BooleanOptions& o) {
        return kind == internal::BooleanOp::kUnion ? Union(part, op, o) : kind == internal::BooleanOp::kDifference ? Difference(part, op, o)
                                                                                                        : Intersection(part, op, o);
      };
      const Solid fast = apply(kFast);
      const Solid exact = apply(kExact);
      SCOPED_TRACE("seed " + std::to_string(seed) + " step " + std::to_string(i));
      if (!fast.Empty()) ExpectValid(fast);
      EXPECT_NEAR(fast.Volume(), exact.Volume(), 1e-9 * std::max(1.0, exact.Volume()));
      ++steps;
      if (!fast.Empty()) part = fast;
    }
  }
  std::printf("  %zu steps, %zu handed to the exact engine\n", steps, FastEngineFallbacks() - fallbacksBefore);
}

TEST(FastBoolean, LongChainOfRotatedPartsStaysValid) {
  // The chain of bench_csg ("chain of 300 random steps", its first 200): unions and differences
  // of rotated boxes and spheres on one part, through the fast engine alone. Regression: the
  // coplanar simplification once folded a triangle into a near neighbour (self-intersection
  // at step ~150) where rounding left a plane region a few ulps from planar.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 24}));
  const Solid box(Box(Vec3::Constant(1.0), true));
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 53);
  };
  Solid part(Box(Vec3::Constant(4.0), true));
  for (int i = 0; i < 200; ++i) {
    const Vec3 at(4 * next() - 2, 4 * next() - 2, 4 * next() - 2);
    const double size = 0.3 + 0.7 * next();
    const Transform t = Transform::Translate(at) * Transform::RotateDegrees(360 * next(), Vec3(next(), next(), next() + 0.1)) *
                        Transform::Scale(Vec3::Constant(size));
    const Solid op = (next() < 0.5 ? sphere : box).Transformed(t);
    const double k = next();
    part = k >= 0.5 && k < 0.9 ? Difference(part, op, kFast) : Union(part, op, kFast);
    if (i % 50 == 49) {
      SCOPED_TRACE("step " + std::to_string(i));
      ExpectValid(part);
    }
  }
}

}  // namespace
}  // namespace gestalt
