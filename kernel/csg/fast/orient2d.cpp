// Exact orientation sign (orient2d.h). The determinant
//   (ax - cx)(by - cy) - (ay - cy)(bx - cx)
// is expanded without rounding: each difference is an error-free two-term sum (Knuth's
// TwoSum), each product of terms an error-free pair from a fused multiply-add, and the sixteen
// resulting doubles are summed into a nonoverlapping expansion (Shewchuk 1997, Grow-Expansion
// with zero elimination), whose largest component carries the sign. The products are exact
// when no term underflows: with every nonzero coordinate of magnitude >= 2^-400, all terms are
// multiples of 2^-452 and their nonzero products >= 2^-904, far above the 2^-969 below which a
// product's rounding error stops being representable; magnitudes <= 2^500 keep every sum
// finite. Other inputs are evaluated in GMP rationals.
#include "kernel/csg/fast/orient2d.h"

#include <gmpxx.h>

namespace gestalt::internal {
namespace {

void TwoSum(double a, double b, double& sum, double& err) {
  sum = a + b;
  const double bVirtual = sum - a;
  const double aVirtual = sum - bVirtual;
  err = (a - aVirtual) + (b - bVirtual);
}

bool InExpansionRange(double v) {
  constexpr double kLow = 0x1p-400;
  constexpr double kHigh = 0x1p500;
  const double m = std::abs(v);
  return m == 0.0 || (m >= kLow && m <= kHigh);
}

int SignRational(const Vec2& a, const Vec2& b, const Vec2& c) {
  const mpq_class acx = mpq_class(a.x()) - mpq_class(c.x());
  const mpq_class acy = mpq_class(a.y()) - mpq_class(c.y());
  const mpq_class bcx = mpq_class(b.x()) - mpq_class(c.x());
  const mpq_class bcy = mpq_class(b.y()) - mpq_class(c.y());
  return sgn(mpq_class(acx * bcy - acy * bcx));
}

}  // namespace

int Orient2dSignExact(const Vec2& a, const Vec2& b, const Vec2& c) {
  for (const double v : {a.x(), a.y(), b.x(), b.y(), c.x(), c.y()}) {
    if (!std::isfinite(v)) return 0;  // no sign exists; callers refuse non-finite input first
    if (!InExpansionRange(v)) return SignRational(a, b, c);
  }
  double acx[2], acy[2], bcx[2], bcy[2];  // {head, tail}: head + tail is the exact difference
  TwoSum(a.x(), -c.x(), acx[0], acx[1]);
  TwoSum(a.y(), -c.y(), acy[0], acy[1]);
  TwoSum(b.x(), -c.x(), bcx[0], bcx[1]);
  TwoSum(b.y(), -c.y(), bcy[0], bcy[1]);
  // Exact differences (nearby points: Sterbenz) need the heads' four product terms only.
  const bool exactDifferences = acx[1] == 0.0 && acy[1] == 0.0 && bcx[1] == 0.0 && bcy[1] == 0.0;
  const int tails = exactDifferences ? 1 : 2;
  double terms[16];
  int count = 0;
  for (int i = 0; i < tails; ++i) {
    for (int j = 0; j < tails; ++j) {
      const double plus = acx[i] * bcy[j];
      terms[count++] = plus;
      terms[count++] = std::fma(acx[i], bcy[j], -plus);
      const double minus = acy[i] * bcx[j];
      terms[count++] = -minus;
      terms[count++] = -std::fma(acy[i], bcx[j], -minus);
    }
  }
  double expansion[17];  // nonoverlapping, increasing magnitude, no zeros
  int length = 0;
  for (int t = 0; t < count; ++t) {
    double q = terms[t];
    int kept = 0;
    for (int k = 0; k < length; ++k) {
      double sum, err;
      TwoSum(q, expansion[k], sum, err);
      if (err != 0.0) expansion[kept++] = err;
      q = sum;
    }
    if (q != 0.0) expansion[kept++] = q;
    length = kept;
  }
  if (length == 0) return 0;
  return expansion[length - 1] > 0.0 ? 1 : -1;
}

}  // namespace gestalt::internal
