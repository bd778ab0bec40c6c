// The Bézier surface through an m x n grid of points (lecture example 9.8: 7 x 7 points, 36
// patches): the C¹ curve construction of 9.1.2 (kernel/curve/interpolate.h) applied to every row
// and then to every column of the result. The construction is linear in the points, so this is
// the tensor product of the curve operator: the patches are bicubic, patch (a, b) has the data
// points Q_ab, Q_a+1,b, Q_a,b+1, Q_a+1,b+1 as corners, neighbouring patches share their edge
// control points exactly (crack-free meshes) and meet C¹ in the parameter of the construction.
#pragma once

#include <vector>

#include "kernel/core/vec.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt {

// points row-major: points[i * cols + j], rows >= 2, cols >= 2; patch (a, b) (a along rows = u)
// at index a * (cols − 1) + b over [a, a+1] x [b, b+1] of the grid parameter.
// Throws InvalidInput on a wrong count, a grid smaller than 2 x 2 or a non-finite point.
std::vector<BezierSurface> InterpolateGrid(const std::vector<Vec3>& points, int rows, int cols);

}  // namespace gestalt
