// Repair of what rounding broke in a fast engine mesh (kernel/csg/fast/README.md, "Exit"):
// the triangles around constructed vertices (a boolean's crossing points, coordinates a
// transform rounded) that are degenerate or intersect others are removed by edge collapses
// and cap flips within kFastBooleanRelativeEpsilon of the largest coordinate
// (rounding_repair.h). Internal to kernel/csg.
#pragma once

#include "kernel/csg/fast/fast_boolean.h"

namespace gestalt::internal {

// Repairs `fast` in place (face ids and plane classes kept aligned, unused vertices dropped,
// every vertex then unmarked). False when something is left that the repair cannot remove;
// `why` then says what.
bool RepairFast(FastMesh& fast, std::string* why = nullptr);

}  // namespace gestalt::internal
