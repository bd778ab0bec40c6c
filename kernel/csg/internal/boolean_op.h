// The three regularized set operations, as both boolean engines name them.
#pragma once

namespace gestalt::internal {

enum class BooleanOp { kUnion, kIntersection, kDifference };

}  // namespace gestalt::internal
