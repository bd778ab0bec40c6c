// Exact conics as rational quadratic NURBS: circles, arcs, ellipses and elliptical arcs in 2D
// or in a plane of 3D.
#pragma once

#include "kernel/curve/nurbs.h"

namespace gestalt {

// C(θ) = center + cos θ · u + sin θ · v for θ from `start` to `end` (radians, start < end,
// end − start <= 2π), exactly: pieces of at most 90°, each the affine image of a circular arc
// with weights (1, cos(Δθ/2), 1). u and v are conjugate semi-diameters (perpendicular and of
// equal length for a circle). The parameter runs over [0, 1], uniformly in the pieces.
// Throws InvalidInput on a bad angle range or non-finite input.
template <int D>
Nurbs<D> EllipticalArc(const Point<D>& center, const Point<D>& u, const Point<D>& v, double start,
                       double end);
// The full ellipse, starting at center + u.
template <int D>
Nurbs<D> Ellipse(const Point<D>& center, const Point<D>& u, const Point<D>& v);
// A full circle in the xy-plane, starting at center + (r, 0). Throws InvalidInput unless r > 0.
Nurbs<2> Circle(const Vec2& center, double radius);
// A circular arc in the xy-plane from angle `start` to `end` (radians).
Nurbs<2> CircularArc(const Vec2& center, double radius, double start, double end);

}  // namespace gestalt
