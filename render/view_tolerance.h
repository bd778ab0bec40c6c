// Model only what a scene needs (DESIGN.md): the tessellation tolerance a view asks of a shape,
// and whether the shape can be seen at all.
//
// A chord error of e world units at camera depth z covers e / PixelSizeAtDepth(z) pixels: in a
// parallel projection the pixel size is constant, in a perspective one it grows in proportion
// to the depth (4.2.2: u = z_p x / z). The tolerance is taken at the nearest depth the shape
// reaches (clamped to the near plane), so no part of it shows more error than asked.
#pragma once

#include "kernel/core/bbox.h"
#include "kernel/core/tolerance.h"
#include "kernel/core/vec.h"
#include "render/camera.h"

namespace gestalt {

// Chordal tolerance (world units) giving at most `pixels` of error for a shape within `bounds`.
double ViewChordalTolerance(const Camera& camera, const BBox& bounds, double pixels = 0.5);
// The same for a shape within the sphere (centre, radius).
double ViewChordalTolerance(const Camera& camera, const Vec3& centre, double radius, double pixels = 0.5);
// A Tolerance with that chordal bound and the default angle bound.
Tolerance ViewTolerance(const Camera& camera, const BBox& bounds, double pixels = 0.5);

// False only when the box lies wholly outside the view volume (all corners outside one of the
// six clip planes, 5.3): conservative, a true answer may still be invisible near the corners.
bool BoxInView(const Camera& camera, const BBox& bounds);

}  // namespace gestalt
