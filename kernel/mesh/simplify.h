// Mesh level of detail: simplification under a hard bound on the Hausdorff distance.
//
// Edge collapses ordered by the quadric error (Garland and Heckbert 1997) through OpenMesh's
// decimater, each collapse refused by OpenMesh's Hausdorff module when the removed vertices
// would lie farther than the working tolerance from the new faces, and by its normal-flipping
// module when a face would turn over. That module only measures vertices against faces, so the
// result is then measured with our own bounded symmetric Hausdorff distance (hausdorff.h: a
// proven upper bound over all points of both surfaces); when that bound exceeds the tolerance,
// or a valid closed input would come out invalid (open, non-manifold, wrongly oriented or
// self-intersecting: validate.h), the working tolerance is lowered (by the overshoot, at least
// 10%; halved after an invalid result) and the decimation redone from the input, at most
// kMaxSimplifyRounds times; failing that, the input is returned. So
// the returned mesh is always within `tolerance` of the input (proven), and a valid closed
// input gives a valid closed output.
#pragma once

#include <cstddef>

#include "kernel/mesh/mesh.h"

namespace gestalt {

inline constexpr int kMaxSimplifyRounds = 6;

struct SimplifyOptions {
  double tolerance = 0.0;           // largest Hausdorff distance to the input (> 0)
  std::size_t targetTriangles = 0;  // stop collapsing at this many triangles (0: as few as the bound allows)
  double maxNormalDeviationDeg = 60.0;  // no collapse may turn a face normal by more than this
  double featureAngleDeg = 45.0;        // vertices of edges sharper than this are kept
};

struct SimplifyResult {
  Mesh mesh;
  double hausdorffUpper = 0.0;  // proven upper bound of the symmetric Hausdorff distance to the input
  double hausdorffLower = 0.0;  // and the distance attained (a lower bound)
  double workingTolerance = 0.0;  // the tolerance OpenMesh's module was given in the accepted round
  int rounds = 0;                 // decimations run
  bool valid = false;             // the result is a valid closed solid (validate.h)
};

// A triangle at a non-manifold edge or vertex (which OpenMesh cannot hold) is kept with its own
// copies of its corners. Throws InvalidInput for a non-positive or non-finite tolerance, an empty
// mesh or bad indices.
SimplifyResult Simplify(const Mesh& mesh, const SimplifyOptions& options);

}  // namespace gestalt
