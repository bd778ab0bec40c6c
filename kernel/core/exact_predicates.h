// Exact orientation signs of points given in doubles: a static filter, then doubles with a
// running error bound (bounded_double.h: decides the exact zeros of axis-aligned and dyadic
// coplanar points, the common degenerate case of CAD meshes, without big numbers), then exact
// arithmetic on CGAL's Mpzf. The answers are those of the exact real numbers the doubles denote.
#pragma once

#include "kernel/core/vec.h"

namespace gestalt {

// Sign of det[b - a, c - a, d - a]: positive when d lies on the side of the plane abc that
// (b - a) x (c - a) points to, zero when the four points are coplanar.
int Orient3dSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Sign of the orientation of a, b, c projected along `axis` (0, 1, 2) onto the plane of the other
// two coordinates (in cyclic order: axis 2 gives the xy orientation, counter-clockwise positive).
int Orient2dSign(const Vec3& a, const Vec3& b, const Vec3& c, int axis);

// Whether a, b and c lie on one line (every projection's orientation is zero).
bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c);

// For four coplanar points, with a, b, c not collinear: +1 when c and d lie strictly on the same
// side of the line ab (in their plane), -1 on opposite sides, 0 when d lies on the line.
int CoplanarSide(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace gestalt
