// Area and volume computed on the mesh scaled to unit size (about its bounding-box centre, by a
// power of two, so exactly), then scaled back: the sums neither underflow nor overflow, so a
// cube of side 1e-150 or 1e300 gets the sign (and, where representable, the value) of a unit
// cube's. SignedVolume and Area (measures.h) and the orientation verdict of Validate use these.
#pragma once

#include "kernel/mesh/mesh.h"

namespace gestalt::internal {

// The signed volume and area of `mesh` divided by 2^(3e) and 2^(2e), with 2^e the power of two
// nearest above the largest distance of a vertex from the bounding-box centre (e = 0 for a
// mesh of one point). The true values are ldexp(volume, 3 e) and ldexp(area, 2 e).
struct ScaledMeasures {
  double volume = 0.0;
  double area = 0.0;
  int exponent = 0;
};
ScaledMeasures MeasureScaled(const Mesh& mesh);

}  // namespace gestalt::internal
