#include "kernel/curve/draw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/power_basis.h"

namespace gestalt {
namespace {

// Stirling numbers of the second kind S(j, k): Δ^k x^j at 0 with step 1 is k! S(j, k).
std::vector<std::vector<double>> Stirling(int n) {
  std::vector<std::vector<double>> s(n + 1, std::vector<double>(n + 1, 0.0));
  s[0][0] = 1.0;
  for (int j = 1; j <= n; ++j) {
    for (int k = 1; k <= j; ++k) s[j][k] = k * s[j - 1][k] + s[j - 1][k - 1];
  }
  return s;
}

template <int D>
double Angle(const Point<D>& a, const Point<D>& b) {
  const double na = a.norm(), nb = b.norm();
  if (na == 0.0 || nb == 0.0) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

// Adaptive flattening of (possibly homogeneous, E = D+1) Bézier pieces into one polyline.
template <int D, int E>
class Flattener {
 public:
  Flattener(const Tolerance& tol, CurvePolyline<D>& out) : tol_(tol), out_(out) {}

  static Point<D> Project(const Point<E>& h) {
    if constexpr (E == D) {
      return h;
    } else {
      return h.template head<D>() / h[D];
    }
  }

  // Begins a piece: its start point is added unless it is where the previous piece ended (at a
  // discontinuity, a knot of multiplicity p+1, the polyline bridges the gap with an edge whose
  // two ends have the same parameter).
  void Start(const Bezier<E>& b, double u0) {
    const Point<D> p = Project(b.ControlPoints().front());
    if (out_.points.empty() || out_.points.back() != p) {
      out_.points.push_back(p);
      out_.parameters.push_back(u0);
    }
  }

  // The exact bound for a (rational) quadratic piece, the conics: with the normalized middle
  // weight w = w_1 / √(w_0 w_2) (1 for a polynomial), the distance from the chord's line is
  // λ(t)·d with λ = 2wt(1−t)/W(t) <= w/(1+w) (λ grows with t(1−t), so t = 1/2 is the maximum)
  // and d the distance of P_1 from that line. When P_1 projects into the chord, every piece
  // point does too (a convex combination of the three projections), so this bounds the
  // distance to the chord segment and is attained at t = 1/2: about half the hull bound.
  // Returns −1 when it does not apply.
  static double ConicBound(const std::vector<Point<E>>& h, const std::vector<Point<D>>& p) {
    double w = 1.0;
    if constexpr (E != D) w = h[1][D] / std::sqrt(h[0][D] * h[2][D]);
    const Point<D> chord = p[2] - p[0];
    const double len2 = chord.squaredNorm();
    if (!(len2 > 0.0) || !std::isfinite(w)) return -1.0;
    const Point<D> e = p[1] - p[0];
    const double a = e.dot(chord) / len2;
    if (!(a >= 0.0 && a <= 1.0)) return -1.0;
    const double d = (e - a * chord).norm();
    return w / (1.0 + w) * d;
  }

  // Lecture 9.1.5, "Möglichkeit 2": subdivide (de Casteljau, lecture 9.1.4) until the piece is
  // flat. ε = max_i dist(P_i, chord) is a bound on the piece's distance from its chord:
  // the distance to a segment is a convex function, so its maximum over the convex hull of the
  // control points — which contains the piece — is attained at a control point. Conversely
  // every chord point is within ε of the piece: the piece runs continuously from P_0 to P_n,
  // so its orthogonal projection onto the chord's line covers the chord, and a piece point
  // that projects into the chord is at its distance from the chord, <= ε. Rational pieces are
  // split in homogeneous form (positive weights stay positive) and measured projected.
  void Run(const Bezier<E>& b, double u0, double u1, int depth) {
    const auto& h = b.ControlPoints();
    std::vector<Point<D>> p(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) p[i] = Project(h[i]);
    double eps = (h.size() == 3) ? ConicBound(h, p) : -1.0;
    if (eps < 0.0) {
      eps = 0.0;
      for (std::size_t i = 1; i + 1 < p.size(); ++i) eps = std::max(eps, DistanceToSegment<D>(p[i], p.front(), p.back()));
    }
    // Rounding allowance: the piece's control points come from `depth` levels of de Casteljau
    // (each within ~2(n+1) ulps of the coordinates' size), so the bound on the computed polygon
    // is widened by that much to hold for the exact curve.
    double scale = 0.0;
    for (const auto& q : p) scale = std::max(scale, q.template lpNorm<Eigen::Infinity>());
    eps += 4.0 * std::numeric_limits<double>::epsilon() * (depth + 2) * static_cast<double>(p.size()) * scale;
    bool ok = eps <= tol_.chordal;
    if (ok && tol_.angle > 0.0 && p.size() > 2) {
      const Point<D> chord = p.back() - p.front();
      const Point<D>* first = nullptr;
      const Point<D>* last = nullptr;
      for (std::size_t i = 1; i < p.size() && !first; ++i) if (p[i] != p[0]) first = &p[i];
      for (std::size_t i = p.size() - 1; i-- > 0 && !last;) if (p[i] != p.back()) last = &p[i];
      if (first && last) {
        if (chord.norm() == 0.0) {
          ok = false;  // a closed loop: the chord says nothing about the direction
        } else {
          ok = Angle<D>(*first - p.front(), chord) <= 0.5 * tol_.angle &&
               Angle<D>(p.back() - *last, chord) <= 0.5 * tol_.angle;
        }
      }
    }
    if (ok || depth >= kMaxDepth) {
      out_.points.push_back(p.back());
      out_.parameters.push_back(u1);
      out_.chordalBound = std::max(out_.chordalBound, eps);
      if (out_.points.size() > static_cast<std::size_t>(eps::kMaxSegments)) {
        throw GeometryError("Tessellate: the tolerance needs more than " + std::to_string(eps::kMaxSegments) +
                            " edges");
      }
      return;
    }
    // ε shrinks like 1/k² when a smooth piece is cut into k equal parameter intervals, so cut
    // into k = ⌈1.1 √(ε/tol)⌉ parts at once (1.1 for uneven parameter speed; k in 2..1024, and 2
    // when only the angle failed): close to the fewest edges instead of the next power of two.
    // Each part is tested again, so the bound stays proven whatever the estimate.
    int k = 2;
    if (eps > tol_.chordal) {
      k = static_cast<int>(std::clamp(std::ceil(1.1 * std::sqrt(eps / tol_.chordal)), 2.0, 1024.0));
    }
    // Each part straight from this piece (two de Casteljau splits), not by peeling the rest
    // again and again, which would add k splits' rounding to the last part.
    for (int j = 0; j < k; ++j) {
      const double ta = static_cast<double>(j) / k, tb = (j + 1 == k) ? 1.0 : static_cast<double>(j + 1) / k;
      Run(b.Segment(ta, tb), u0 + (u1 - u0) * ta, j + 1 == k ? u1 : u0 + (u1 - u0) * tb, depth + 1);
    }
  }

 private:
  // 60 levels of at least halving shrink ε by ~4⁶⁰ for smooth pieces; only a degenerate input
  // gets here, and then chordalBound reports honestly what was met.
  static constexpr int kMaxDepth = 60;
  const Tolerance& tol_;
  CurvePolyline<D>& out_;
};

template <int D>
void CheckCurveTolerance(const Tolerance& tol, const Bounds<D>& box) {
  CheckTolerance(tol, "Tessellate");
  if (tol.chordal < eps::kMinRelativeChordal * box.Diagonal()) {
    throw InvalidInput("Tessellate: chordal tolerance " + std::to_string(tol.chordal) + " is below " +
                       std::to_string(eps::kMinRelativeChordal) + " of the curve's size " +
                       std::to_string(box.Diagonal()));
  }
}

template <int D>
void MeasureAngles(CurvePolyline<D>& out) {
  out.angleBound = 0.0;
  for (std::size_t i = 1; i + 1 < out.points.size(); ++i) {
    out.angleBound = std::max(out.angleBound, Angle<D>(out.points[i] - out.points[i - 1], out.points[i + 1] - out.points[i]));
  }
}

}  // namespace

template <int D>
double DistanceToSegment(const Point<D>& p, const Point<D>& a, const Point<D>& b) {
  const Point<D> ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double s = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

template <int D>
std::vector<Point<D>> SampleUniform(const Bezier<D>& curve, int segments, UniformMethod method) {
  if (segments < 1) throw InvalidInput("SampleUniform: segments must be >= 1, got " + std::to_string(segments));
  std::vector<Point<D>> out;
  out.reserve(static_cast<std::size_t>(segments) + 1);
  const double h = 1.0 / segments;
  switch (method) {
    case UniformMethod::kDeCasteljau:
      for (int i = 0; i <= segments; ++i) out.push_back(curve.Evaluate(i == segments ? 1.0 : i * h));
      break;
    case UniformMethod::kHorner: {
      const PowerCurve<D> pc = ToPowerBasis(curve);
      for (int i = 0; i <= segments; ++i) out.push_back(pc.Evaluate(i == segments ? 1.0 : i * h));
      break;
    }
    case UniformMethod::kForwardDifferences: {
      // Lecture 9.1.5 (third order for a cubic; order n in general): Δᵏf_0 = Σ_j a_j hʲ k! S(j,k)
      // from the power coefficients a_j — exact scaling, no cancellation of nearby values —
      // then f_{i+1} = f_i + Δf_i, Δᵏf_{i+1} = Δᵏf_i + Δᵏ⁺¹f_i. The rounding error grows about
      // linearly with the number of steps times the size of the differences (measured in
      // tests/curve/draw_test.cpp for cubics).
      const PowerCurve<D> pc = ToPowerBasis(curve);
      const int n = pc.Degree();
      const auto s = Stirling(n);
      std::vector<Point<D>> d(static_cast<std::size_t>(n) + 1, Point<D>::Zero());
      double fact = 1.0;
      for (int k = 0; k <= n; ++k) {
        if (k > 0) fact *= k;
        double hj = std::pow(h, k);
        for (int j = k; j <= n; ++j, hj *= h) d[k] += (hj * fact * s[j][k]) * pc.coefficients[j];
      }
      d[0] = curve.ControlPoints().front();
      for (int i = 0; i <= segments; ++i) {
        out.push_back(i == segments ? curve.ControlPoints().back() : d[0]);
        for (int k = 0; k < n; ++k) d[k] += d[k + 1];
      }
      break;
    }
  }
  return out;
}

template <int D>
CurvePolyline<D> Tessellate(const Bezier<D>& curve, const Tolerance& tol) {
  CheckCurveTolerance<D>(tol, curve.ControlBounds());
  CurvePolyline<D> out;
  Flattener<D, D> f(tol, out);
  f.Start(curve, 0.0);
  f.Run(curve, 0.0, 1.0, 0);
  MeasureAngles(out);
  return out;
}

template <int D>
CurvePolyline<D> Tessellate(const PiecewiseBezier<D>& curve, const Tolerance& tol) {
  Bounds<D> box;
  for (const auto& s : curve.Segments()) for (const auto& p : s.ControlPoints()) box.Add(p);
  CheckCurveTolerance<D>(tol, box);
  CurvePolyline<D> out;
  Flattener<D, D> f(tol, out);
  for (std::size_t i = 0; i < curve.SegmentCount(); ++i) {
    f.Start(curve.Segments()[i], curve.Breaks()[i]);
    f.Run(curve.Segments()[i], curve.Breaks()[i], curve.Breaks()[i + 1], 0);
  }
  MeasureAngles(out);
  return out;
}

template <int D>
CurvePolyline<D> Tessellate(const BSpline<D>& curve, const Tolerance& tol) {
  CheckCurveTolerance<D>(tol, curve.ControlBounds());
  CurvePolyline<D> out;
  Flattener<D, D> f(tol, out);
  for (const auto& piece : curve.BezierPieces()) {
    f.Start(piece.bezier, piece.u0);
    f.Run(piece.bezier, piece.u0, piece.u1, 0);
  }
  MeasureAngles(out);
  return out;
}

template <int D>
CurvePolyline<D> Tessellate(const Nurbs<D>& curve, const Tolerance& tol) {
  CheckCurveTolerance<D>(tol, curve.ControlBounds());
  CurvePolyline<D> out;
  Flattener<D, D + 1> f(tol, out);
  for (const auto& piece : curve.BezierPieces()) {
    f.Start(piece.homogeneous, piece.u0);
    f.Run(piece.homogeneous, piece.u0, piece.u1, 0);
  }
  MeasureAngles(out);
  return out;
}

#define GESTALT_CURVE_DRAW(D)                                                                   \
  template double DistanceToSegment(const Point<D>&, const Point<D>&, const Point<D>&);        \
  template std::vector<Point<D>> SampleUniform(const Bezier<D>&, int, UniformMethod);          \
  template CurvePolyline<D> Tessellate(const Bezier<D>&, const Tolerance&);                    \
  template CurvePolyline<D> Tessellate(const PiecewiseBezier<D>&, const Tolerance&);           \
  template CurvePolyline<D> Tessellate(const BSpline<D>&, const Tolerance&);                   \
  template CurvePolyline<D> Tessellate(const Nurbs<D>&, const Tolerance&);
GESTALT_CURVE_DRAW(2)
GESTALT_CURVE_DRAW(3)
#undef GESTALT_CURVE_DRAW

}  // namespace gestalt
