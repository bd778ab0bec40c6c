// Small helpers on homogeneous control polygons and grids shared by the surface code.
#pragma once

#include <vector>

#include "kernel/core/vec.h"

namespace gestalt::internal {

// de Casteljau on a polygon of homogeneous points (in place on a copy).
Vec4 DeCasteljau(const Vec4* points, int count, int stride, double t);
// The piece [a, b] of a polygon, reparametrised to [0, 1] (in place; count points, stride apart).
void SegmentInPlace(Vec4* points, int count, int stride, double a, double b);
// Projects a homogeneous point (w > 0).
inline Vec3 Project(const Vec4& h) { return h.head<3>() / h.w(); }
// Binomial coefficient C(n, k) as a double (0 outside 0 <= k <= n).
double Binomial(int n, int k);

}  // namespace gestalt::internal
