// Surfaces of revolution (lecture 9.3): a profile curve in the (r, z) half-plane turned about an
// axis, exactly, as rational Bézier patches (the profile's rational pieces x rational quadratic
// circular arcs of at most 90°; a full turn uses the exact unit points (±1, 0), (0, ±1), (±1, ±1)
// with weights √2/2, so the seam closes exactly). Where the profile ends on the axis the patches
// have a pole (a collapsed edge, tessellated as a fan with the limit normal); where it ends off
// the axis and caps are asked for, a flat disk (the revolved segment to the axis) closes it; a
// partial turn with caps gets planar end faces. A closed profile gives a closed surface (torus).
// When the result bounds a volume it is a closed, outward-oriented 2-manifold.
#pragma once

#include <numbers>
#include <vector>

#include "kernel/core/tolerance.h"
#include "kernel/curve/nurbs.h"
#include "kernel/mesh/primitives.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt {

struct RevolveOptions {
  double angle = 2.0 * std::numbers::pi;  // radians, in (0, 2π]
  bool caps = true;                       // close open ends (disks, and end faces of a partial turn)
  Tolerance tolerance = {};
  Vec3 axisOrigin = Vec3::Zero();
  Vec3 axisDirection = Vec3::UnitZ();     // the profile's z; its r runs along a perpendicular
};

// The exact patches (in the axis frame, then mapped to the axis): u along the profile, v around.
// Throws InvalidInput for a bad angle or axis, or a profile with a point at r < 0 (it would
// cross the axis: the message says where).
std::vector<BezierSurface> RevolvePatches(const Nurbs<2>& profile, const RevolveOptions& options = {});

// The tessellated surface: chordalError is the proven bound of the patch mesh (caps are planar
// and exact up to the boundary they share). Throws GeometryError if the caps cannot be made.
Tessellated Revolve(const Nurbs<2>& profile, const RevolveOptions& options = {});

}  // namespace gestalt
