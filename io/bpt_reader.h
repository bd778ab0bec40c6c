// The "bpt" Bézier patch format (Newell's teapot data set layout): the number of patches, then
// per patch a line "m n" (the degrees in u and v) and (m+1)(n+1) control points "x y z", row by
// row (row i runs along v: point (i, j) is P_ij, i along u). Blank lines are ignored.
// Errors are ParseError with the file, the line and what was expected; a file that claims more
// patches than it holds, a degree outside 1..30, a non-finite coordinate or trailing data are
// errors, never a crash.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kernel/core/limits.h"
#include "kernel/core/tolerance.h"
#include "kernel/mesh/mesh.h"
#include "kernel/surface/bezier_surface.h"

namespace gestalt {

std::vector<BezierSurface> ReadBpt(const std::string& path);
std::vector<BezierSurface> ReadBptFromMemory(std::string_view text, const std::string& name);

// The patches of a .bpt file tessellated crack-free to `tol` (kernel/surface/patch_mesh.h), with
// per-vertex normals and one faceId per patch; more than `limits.triangles` is refused.
Mesh ReadBptAsMesh(const std::string& path, const Tolerance& tol, const Limits& limits = {});

}  // namespace gestalt
