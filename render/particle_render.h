// Drawing a particle frame (kernel/procedural/particles.h) the lecture's way (8.3.3): not
// through the visibility algorithms but by each particle's own contribution to the image.
// Every particle is followed along its streak (its path over the frame's shutter) and the
// intensity of every pixel the path crosses is increased (additive), with a colour that goes
// with the particle's age through a ramp (e.g. white-hot, red, black for sparks). Particles do
// not hide each other nor take part in the hidden-surface analysis of other objects: drawn
// over a rendered mesh they are seen through it (8.3.3, "Auswirkungen").
#pragma once

#include <vector>

#include "kernel/procedural/particles.h"
#include "render/camera.h"
#include "render/drawing.h"
#include "render/image.h"

namespace gestalt {

struct ParticleLook {
  // Colours at age fractions 0, 1/(n-1), ..., 1 of a particle's life, linearly interpolated.
  std::vector<Color> ramp = {{1.0f, 1.0f, 0.9f, 1}, {1.0f, 0.55f, 0.1f, 1}, {0.7f, 0.08f, 0.02f, 1}, {0.05f, 0.0f, 0.0f, 1}};
  double intensity = 0.6;  // added per pixel of streak length (or per point)
  double pointSize = 1.0;  // a particle without a streak adds intensity · pointSize
};

// The ramp's colour at age fraction a (clamped to [0, 1]). Throws InvalidInput for an empty ramp.
Color RampColor(const std::vector<Color>& ramp, double a);

// Adds the frame's particles to `image` (pixels of `camera`, whose viewport must match the
// image's size): each streak segment is sampled every half pixel or finer and each sample
// splatted bilinearly with weight intensity · (its share of the segment's pixel length), so a
// streak's total added intensity is intensity · its length in pixels whatever its slope. Parts
// behind the eye plane (perspective) are left out. Alpha is left unchanged. Returns the number
// of samples splatted.
std::size_t AccumulateParticles(Image& image, const ParticleFrame& frame, const Camera& camera,
                                const ParticleLook& look = {});

// The frame as vector lines: each streak a polyline (EdgeClass::kCurve, visible), each particle
// without a streak a cross of two segments of pointSize pixels; object i is emitter i. Parts
// behind the eye plane are left out.
Drawing ParticleDrawing(const ParticleFrame& frame, const Camera& camera, const ParticleLook& look = {});

}  // namespace gestalt
