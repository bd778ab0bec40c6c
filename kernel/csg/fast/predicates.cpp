// The exact stages of the perturbed predicates (predicates.h). The sequence of coefficients of
// the perturbation polynomial is evaluated first in doubles that carry a bound on their error
// (bounded_double.h: exact zeros of axis-aligned and dyadic inputs are proven there, and
// clearly non-zero coefficients of rounded inputs decided), and only where a coefficient stays
// undecided in CGAL's Mpzf (exact sums and products of doubles: a big integer with a binary
// exponent, no gcd, no allocation for small values).
//
// Orient3d of a' = a + e A + h D_a, ... (D_x = (1, h, h^2) if x is moved, else 0; pure e
// terms come first because h << e^3):
//   x = b - a, y = c - a, z = e - a;  B = P_b - P_a, C = P_c - P_a, E = P_e - P_a
//   c0 = det(x, y, z)
//   c1 = det(B, y, z) + det(x, C, z) + det(x, y, E)
//   c2 = det(B, C, z) + det(B, y, E) + det(x, C, E)
//   c3 = det(B, C, E)
//   then the translation: with s, t, r = (moved b, c, e) - (moved a) in {-1, 0, 1}, the
//   coefficient of h^k (k = x, y, z) is g_k + e m1_k + e^2 m2_k with
//   g  = s (y x z) + t (z x x) + r (x x y)
//   m1 = s (C x z + y x E) + t (z x B + E x x) + r (B x y + x x C)
//   m2 = s (C x E) + t (E x B) + r (B x C)
//   decided in the order g_x, m1_x, m2_x, g_y, ... (h e^2 >> h^2 because h << e^3).
// So the sign is that of one real configuration for all small enough e and h.
#include "kernel/csg/fast/predicates.h"

#include "kernel/core/bounded_double.h"

#include <CGAL/Mpzf.h>

#include <array>
#include <cmath>

namespace gestalt::internal::predicates_detail {

inline int Sign(const BoundedDouble& a) { return (a.v > 0) - (a.v < 0); }
inline bool Exact(const BoundedDouble& a) { return SignKnown(a); }

inline int Sign(const CGAL::Mpzf& a) { return static_cast<int>(a.sign()); }
inline bool Exact(const CGAL::Mpzf&) { return true; }

template <class T>
using V3 = std::array<T, 3>;

template <class T>
V3<T> Load(const Vec3& p) {
  return {T(p.x()), T(p.y()), T(p.z())};
}
template <class T>
V3<T> Sub(const V3<T>& a, const V3<T>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class T>
T Det(const V3<T>& x, const V3<T>& y, const V3<T>& z) {
  return x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0]) + x[2] * (y[0] * z[1] - y[1] * z[0]);
}
template <class T>
V3<T> Sum(const V3<T>& a, const V3<T>& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <class T>
V3<T> Cross(const V3<T>& a, const V3<T>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// acc += k * v for k in {-1, 0, 1}.
template <class T>
void Accumulate(T& acc, int k, const T& v) {
  if (k > 0) acc = acc + v;
  if (k < 0) acc = acc - v;
}

// The perturbation direction of a point (zero when it stays).
template <class T>
V3<T> Direction(const PerturbedPoint& p) {
  if (!p.moved) return {T(0.0), T(0.0), T(0.0)};
  return Load<T>(*p.dir);
}

// Evaluates the sequence of coefficients; returns the first non-zero sign, 0 when all vanish,
// and sets `exact` false when a BoundedDouble coefficient's sign is not known (the caller then
// retries exactly).
template <class T>
int Orient3dSequence(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, const PerturbedPoint& e,
                     bool& exact) {
  exact = true;
  auto decide = [&exact](const T& v) -> int {
    if (!Exact(v)) exact = false;
    return Sign(v);
  };
  const V3<T> pa = Load<T>(*a.p);
  const V3<T> x = Sub(Load<T>(*b.p), pa), y = Sub(Load<T>(*c.p), pa), z = Sub(Load<T>(*e.p), pa);
  if (int s = decide(Det(x, y, z)); s != 0 || !exact) return s;
  const V3<T> da = Direction<T>(a);
  const V3<T> B = Sub(Direction<T>(b), da), C = Sub(Direction<T>(c), da), E = Sub(Direction<T>(e), da);
  if (int s = decide(Det(B, y, z) + Det(x, C, z) + Det(x, y, E)); s != 0 || !exact) return s;
  if (int s = decide(Det(B, C, z) + Det(B, y, E) + Det(x, C, E)); s != 0 || !exact) return s;
  if (int s = decide(Det(B, C, E)); s != 0 || !exact) return s;
  const int s = int(b.moved) - int(a.moved), t = int(c.moved) - int(a.moved), r = int(e.moved) - int(a.moved);
  if (s == 0 && t == 0 && r == 0) return 0;
  // The translation's coefficients: h^k (k = x, y, z) times g_k + e m1_k + e^2 m2_k.
  // Per term (g, m1, m2): the vectors multiplied by s, t and r.
  const std::array<V3<T>, 3> terms[3] = {
      {Cross(y, z), Cross(z, x), Cross(x, y)},
      {Sum(Cross(C, z), Cross(y, E)), Sum(Cross(z, B), Cross(E, x)), Sum(Cross(B, y), Cross(x, C))},
      {Cross(C, E), Cross(E, B), Cross(B, C)}};
  for (int k = 0; k < 3; ++k)
    for (const auto& term : terms) {
      T coefficient = T(0.0);
      Accumulate(coefficient, s, term[0][k]);
      Accumulate(coefficient, t, term[1][k]);
      Accumulate(coefficient, r, term[2][k]);
      if (int sg = decide(coefficient); sg != 0 || !exact) return sg;
    }
  return 0;
}

// Orient2d in xy: x = b - a, y = c - a (2D), B, C the perturbation differences:
//   c0 = det2(x, y), c1 = det2(B, y) + det2(x, C), c2 = det2(B, C),
//   translation (h, h^2): h^k times g_k + e m_k with
//   g = s (y1, -y0) + t (-x1, x0),  m = s (C1, -C0) + t (-B1, B0).
template <class T>
int Orient2dSequence(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, bool& exact) {
  exact = true;
  auto decide = [&exact](const T& v) -> int {
    if (!Exact(v)) exact = false;
    return Sign(v);
  };
  auto det2 = [](const V3<T>& u, const V3<T>& v) -> T { return u[0] * v[1] - u[1] * v[0]; };
  const V3<T> pa = Load<T>(*a.p);
  const V3<T> x = Sub(Load<T>(*b.p), pa), y = Sub(Load<T>(*c.p), pa);
  if (int s = decide(det2(x, y)); s != 0 || !exact) return s;
  const V3<T> da = Direction<T>(a);
  const V3<T> B = Sub(Direction<T>(b), da), C = Sub(Direction<T>(c), da);
  if (int s = decide(det2(B, y) + det2(x, C)); s != 0 || !exact) return s;
  if (int s = decide(det2(B, C)); s != 0 || !exact) return s;
  const int s = int(b.moved) - int(a.moved), t = int(c.moved) - int(a.moved);
  if (s == 0 && t == 0) return 0;
  // g_k then m_k for k = 0, 1: (vector times s, vector times -t) per coefficient.
  const T* parts[4][2] = {{&y[1], &x[1]}, {&C[1], &B[1]}, {&y[0], &x[0]}, {&C[0], &B[0]}};
  for (int i = 0; i < 4; ++i) {
    const int sign = i < 2 ? 1 : -1;  // the h^2 coefficients are negated: -s y0 + t x0
    T coefficient = T(0.0);
    Accumulate(coefficient, sign * s, *parts[i][0]);
    Accumulate(coefficient, -sign * t, *parts[i][1]);
    if (int sg = decide(coefficient); sg != 0 || !exact) return sg;
  }
  return 0;
}

int Orient3dExact(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, const PerturbedPoint& e) {
  bool exact = true;
  const int s = Orient3dSequence<BoundedDouble>(a, b, c, e, exact);
  if (exact) return s;
  return Orient3dSequence<CGAL::Mpzf>(a, b, c, e, exact);
}

int Orient2dExact(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c) {
  bool exact = true;
  const int s = Orient2dSequence<BoundedDouble>(a, b, c, exact);
  if (exact) return s;
  return Orient2dSequence<CGAL::Mpzf>(a, b, c, exact);
}

}  // namespace gestalt::internal::predicates_detail

namespace gestalt::internal {

double Orient3dFirstOrder(const PerturbedPoint& a, const PerturbedPoint& b, const PerturbedPoint& c, const PerturbedPoint& e) {
  using namespace predicates_detail;
  const V3<double> pa = Load<double>(*a.p);
  const V3<double> x = Sub(Load<double>(*b.p), pa), y = Sub(Load<double>(*c.p), pa), z = Sub(Load<double>(*e.p), pa);
  const V3<double> da = Direction<double>(a);
  const V3<double> B = Sub(Direction<double>(b), da), C = Sub(Direction<double>(c), da), E = Sub(Direction<double>(e), da);
  return Det(B, y, z) + Det(x, C, z) + Det(x, y, E);
}

}  // namespace gestalt::internal
