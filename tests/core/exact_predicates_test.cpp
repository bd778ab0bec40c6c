// Exact orientation signs against direct rational evaluation (GMP mpq), on the configurations
// that need the exact stages: grid points (exact zeros), points rounded onto a plane (tiny
// non-zero determinants), and the same at scales 2^-500 and 2^+900 (underflow and overflow of
// the double stages).
#include "kernel/core/exact_predicates.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gestalt {
namespace {

int RationalOrient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  auto q = [](double v) { return mpq_class(v); };
  const mpq_class x0 = q(b.x()) - q(a.x()), x1 = q(b.y()) - q(a.y()), x2 = q(b.z()) - q(a.z());
  const mpq_class y0 = q(c.x()) - q(a.x()), y1 = q(c.y()) - q(a.y()), y2 = q(c.z()) - q(a.z());
  const mpq_class z0 = q(d.x()) - q(a.x()), z1 = q(d.y()) - q(a.y()), z2 = q(d.z()) - q(a.z());
  const mpq_class det = x0 * (y1 * z2 - y2 * z1) - x1 * (y0 * z2 - y2 * z0) + x2 * (y0 * z1 - y1 * z0);
  return sgn(det);
}

int RationalOrient2d(const Vec3& a, const Vec3& b, const Vec3& c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  auto q = [](double v) { return mpq_class(v); };
  const mpq_class det = (q(b[i]) - q(a[i])) * (q(c[j]) - q(a[j])) - (q(b[j]) - q(a[j])) * (q(c[i]) - q(a[i]));
  return sgn(det);
}

struct Config {
  Vec3 p[4];
};

// Kind 0: small integer grid; kind 1: d on the plane abc rounded; kind 2: d on the line ab
// rounded (for the 2D signs).
Config Random(std::mt19937_64& rng, int kind, double scale) {
  std::uniform_int_distribution<int> grid(-1, 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Config c;
  if (kind == 0) {
    for (Vec3& p : c.p) p = Vec3(grid(rng), grid(rng), grid(rng));
  } else {
    for (int i = 0; i < 3; ++i) c.p[i] = Vec3(unit(rng), unit(rng), unit(rng));
    const double u = unit(rng), v = kind == 1 ? unit(rng) : 0.0;
    c.p[3] = c.p[0] + u * (c.p[1] - c.p[0]) + v * (c.p[2] - c.p[0]);
  }
  for (Vec3& p : c.p) p *= scale;
  return c;
}

TEST(ExactPredicates, AgreeWithRationalsOnDegenerateConfigurations) {
  std::mt19937_64 rng(20261222);
  int zeros3 = 0, zeros2 = 0, checked = 0;
  for (double scale : {1.0, std::ldexp(1.0, -500), std::ldexp(1.0, 900), 0.1}) {
    for (int kind = 0; kind < 3; ++kind)
      for (int n = 0; n < 3000; ++n) {
        const Config c = Random(rng, kind, scale);
        const int expected = RationalOrient3d(c.p[0], c.p[1], c.p[2], c.p[3]);
        ASSERT_EQ(Orient3dSign(c.p[0], c.p[1], c.p[2], c.p[3]), expected) << "kind " << kind << " scale " << scale;
        zeros3 += expected == 0;
        for (int axis = 0; axis < 3; ++axis) {
          const int e2 = RationalOrient2d(c.p[0], c.p[1], c.p[3], axis);
          ASSERT_EQ(Orient2dSign(c.p[0], c.p[1], c.p[3], axis), e2) << "kind " << kind << " axis " << axis;
          zeros2 += e2 == 0;
        }
        ++checked;
      }
  }
  EXPECT_EQ(checked, 36000);
  // The sample must exercise the exact zeros, or the test proves little.
  EXPECT_GT(zeros3, 1500);
  EXPECT_GT(zeros2, 2000);
}

TEST(ExactPredicates, CollinearAndCoplanarSide) {
  const Vec3 a(0, 0, 5), b(4, 0, 5), c(0, 3, 5);
  EXPECT_TRUE(Collinear(a, b, Vec3(2, 0, 5)));
  EXPECT_FALSE(Collinear(a, b, Vec3(2, 1e-300, 5)));
  EXPECT_TRUE(Collinear(Vec3(0.1, 0.2, 0.3), Vec3(0.1, 0.2, 0.3), Vec3(7, 8, 9)));  // two equal points
  EXPECT_EQ(CoplanarSide(a, b, c, Vec3(1, 1, 5)), 1);
  EXPECT_EQ(CoplanarSide(a, b, c, Vec3(1, -1, 5)), -1);
  EXPECT_EQ(CoplanarSide(a, b, c, Vec3(9, 0, 5)), 0);
  // A plane perpendicular to x: the xy projection of abc is degenerate, the side is still known.
  const Vec3 p(2, 0, 0), q(2, 1, 0), r(2, 0, 1);
  EXPECT_EQ(CoplanarSide(p, q, r, Vec3(2, 0.5, 3)), 1);
  EXPECT_EQ(CoplanarSide(p, q, r, Vec3(2, 0.5, -3)), -1);
}

}  // namespace
}  // namespace gestalt
