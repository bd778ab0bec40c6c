// A particle frame (kernel/procedural/particles.h) as instanced geometry: a sphere per particle
// or a tube along each streak, for files and for renderers that draw meshes only.
#pragma once

#include "kernel/core/tolerance.h"
#include "kernel/mesh/primitives.h"
#include "kernel/procedural/particles.h"

namespace gestalt {

// One sphere of `radius` (> 0) per particle, tessellated once at `tol` and placed at each
// particle's position; faceIds are the particles' emitter indices. chordalError is the
// sphere's. Throws InvalidInput for a bad radius or tolerance, or beyond kMaxPrimitiveTriangles.
Tessellated ParticleSpheres(const ParticleFrame& frame, double radius, const Tolerance& tol);

// A tube of diameter `width` (> 0) along every streak segment (prisms as the turtle's tubes,
// kernel/procedural/turtle.h); particles without a streak are left out. faceIds as TurtleTubes.
Tessellated ParticleTubes(const ParticleFrame& frame, double width, const Tolerance& tol);

}  // namespace gestalt
