// The exact engine's entry (kernel/csg/boolean.cpp), for the dispatch (boolean_dispatch.cpp).
#pragma once

#include "kernel/csg/internal/boolean_op.h"
#include "kernel/csg/solid.h"

namespace gestalt::internal {

// `op` of two non-empty solids whose boxes overlap, by CGAL's corefinement (Epeck).
Solid ExactBoolean(BooleanOp op, const Solid& a, const Solid& b);

}  // namespace gestalt::internal
