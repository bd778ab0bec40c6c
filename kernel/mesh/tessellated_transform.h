// A tessellated primitive moved, turned, scaled or mirrored, with its error bounds carried over.
#pragma once

#include "kernel/core/transform.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {

// The mesh mapped by the affine transform t (Mesh::Transformed), with the bounds of the mapped
// exact shape: the chordal error times the largest singular value of t's linear part (a
// distance grows by at most that factor), the angle error kept for a similarity (rotation,
// mirror, uniform scale: angles are unchanged) and measured again on the mapped mesh otherwise
// (as the primitives measure it). Throws InvalidInput for a projective t.
Tessellated Transformed(const Tessellated& tessellated, const Transform& t);

}  // namespace gestalt
