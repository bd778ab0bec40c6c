#include "kernel/curve/conic.h"

#include <cmath>
#include <numbers>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

template <int D>
Nurbs<D> EllipticalArc(const Point<D>& center, const Point<D>& u, const Point<D>& v, double start,
                       double end) {
  const double twoPi = 2.0 * std::numbers::pi;
  const double sweep = end - start;
  if (!(std::isfinite(start) && std::isfinite(end) && sweep > 0.0 && sweep <= twoPi)) {
    throw InvalidInput("EllipticalArc: need start < end <= start + 2pi, got start " + std::to_string(start) +
                       ", end " + std::to_string(end));
  }
  if (!(center.allFinite() && u.allFinite() && v.allFinite())) {
    throw InvalidInput("EllipticalArc: center and axes must be finite");
  }
  // Piegl & Tiller A7.1 on the unit circle, then the affine map (x, y) -> center + x u + y v
  // (NURBS are affinely invariant). The middle point of each piece is where the end tangents
  // meet: on the bisecting direction at distance 1 / cos(Δθ/2).
  const int pieces = std::max(1, static_cast<int>(std::ceil(sweep / (std::numbers::pi / 2.0) - 1e-12)));
  const double dt = sweep / pieces;
  const double wMid = std::cos(dt / 2.0);
  const bool closed = sweep == twoPi;
  auto at = [&](double theta, double scale) {
    return Point<D>(center + (std::cos(theta) * scale) * u + (std::sin(theta) * scale) * v);
  };
  std::vector<Point<D>> pts;
  std::vector<double> w;
  for (int i = 0; i < pieces; ++i) {
    const double a = start + i * dt;
    pts.push_back(i == 0 ? at(start, 1.0) : at(a, 1.0));
    w.push_back(1.0);
    pts.push_back(at(a + dt / 2.0, 1.0 / wMid));
    w.push_back(wMid);
  }
  pts.push_back(closed ? pts.front() : at(end, 1.0));
  w.push_back(1.0);
  std::vector<double> knots = {0.0, 0.0, 0.0};
  for (int i = 1; i < pieces; ++i) {
    const double k = static_cast<double>(i) / pieces;
    knots.push_back(k);
    knots.push_back(k);
  }
  knots.insert(knots.end(), {1.0, 1.0, 1.0});
  return Nurbs<D>(2, pts, w, std::move(knots));
}

template <int D>
Nurbs<D> Ellipse(const Point<D>& center, const Point<D>& u, const Point<D>& v) {
  return EllipticalArc<D>(center, u, v, 0.0, 2.0 * std::numbers::pi);
}

Nurbs<2> Circle(const Vec2& center, double radius) {
  return CircularArc(center, radius, 0.0, 2.0 * std::numbers::pi);
}

Nurbs<2> CircularArc(const Vec2& center, double radius, double start, double end) {
  if (!(std::isfinite(radius) && radius > 0.0)) {
    throw InvalidInput("Circle: radius must be positive and finite, got " + std::to_string(radius));
  }
  return EllipticalArc<2>(center, Vec2(radius, 0.0), Vec2(0.0, radius), start, end);
}

template Nurbs<2> EllipticalArc(const Point<2>&, const Point<2>&, const Point<2>&, double, double);
template Nurbs<3> EllipticalArc(const Point<3>&, const Point<3>&, const Point<3>&, double, double);
template Nurbs<2> Ellipse(const Point<2>&, const Point<2>&, const Point<2>&);
template Nurbs<3> Ellipse(const Point<3>&, const Point<3>&, const Point<3>&);

}  // namespace gestalt
