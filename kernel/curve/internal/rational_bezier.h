// A rational Bézier piece in homogeneous form with its first two hodographs precomputed, so
// point, first and second derivative cost three de Casteljau runs (used by arc length and
// closest point on NURBS, which would otherwise rebuild derivative B-splines per call).
#pragma once

#include "kernel/curve/bezier.h"
#include "kernel/curve/point.h"

namespace gestalt::internal {

template <int D>
class RationalBezierJet {
 public:
  explicit RationalBezierJet(const Bezier<D + 1>& h) : h0_(h), h1_(h.Hodograph()), h2_(h1_.Hodograph()) {}

  // The k-th derivative (k = 0, 1, 2) of C = A / w at t, by the quotient rule:
  // C' = (A' − w' C) / w, C'' = (A'' − 2 w' C' − w'' C) / w.
  Point<D> Evaluate(double t, int k) const {
    const Point<D + 1> a0 = h0_.Evaluate(t);
    const double w = a0[D];
    const Point<D> c = a0.template head<D>() / w;
    if (k == 0) return c;
    const Point<D + 1> a1 = h1_.Evaluate(t);
    const Point<D> c1 = (a1.template head<D>() - a1[D] * c) / w;
    if (k == 1) return c1;
    const Point<D + 1> a2 = h2_.Evaluate(t);
    return (a2.template head<D>() - 2.0 * a1[D] * c1 - a2[D] * c) / w;
  }

 private:
  Bezier<D + 1> h0_, h1_, h2_;
};

}  // namespace gestalt::internal
