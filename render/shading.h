// Shading: lights, materials and the local illumination model of lecture 7.2-7.3.
//
//   I(P) = Ia Rka + sum_l f_l(P) I_l ((n . r_l) Rkd + (v . s_l)^nu Rkw)          (7.3.3, Phong)
//
// with the distance attenuation f_l = min(1 / (c0 + c1 d + c2 d^2), 1) (7.2.4), Warn's
// directed lights I_l = Î_l (-r_l . r'_l)^mu, cut off at a cone (7.2.6), and depth cueing
// I = sigma I + (1 - sigma) I_far (7.2.5). All per channel R, G, B (remark 7.6), in world space.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "kernel/core/vec.h"

namespace gestalt {

class ShadowMap;

// A point light (at `position`) or a directional light (from the infinitely far direction
// `direction` points toward, i.e. light travels along -direction).
struct Light {
  enum class Kind { kPoint, kDirectional };
  Kind kind = Kind::kDirectional;
  Vec3 position = Vec3(0, 0, 0);    // kPoint
  Vec3 direction = Vec3(0, 0, 1);   // kDirectional: toward the light (need not be unit)
  Vec3 intensity = Vec3(1, 1, 1);   // I_l per channel
  // Attenuation f = min(1 / (c0 + c1 d + c2 d^2), 1) for point lights (7.2.4); (1, 0, 0) = none.
  double c0 = 1, c1 = 0, c2 = 0;
  // Warn spot (7.2.6) for point lights: preferred direction r' (zero = radiate evenly),
  // concentration exponent mu and cone half angle (radians; >= pi/2 means no cone).
  Vec3 spotDirection = Vec3::Zero();
  double spotExponent = 0;
  double spotCone = 3.141592653589793;
  // Warn's flaps (7.2.6): the light reaches only points inside this world box (infinite = no flap).
  Vec3 flapLow = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 flapHigh = Vec3::Constant(std::numeric_limits<double>::infinity());
  // Shadows (7.5.1): the light's shadow map, or none (render/shadow_map.h, WithShadows).
  std::shared_ptr<const ShadowMap> shadow;
};

// Reflection coefficients R_{k,a}, R_{k,d}, R_{k,w} per channel and the exponent nu (7.2.1-7.2.3).
struct Material {
  Vec3 ambient = Vec3(0.15, 0.15, 0.15);
  Vec3 diffuse = Vec3(0.7, 0.7, 0.7);
  Vec3 specular = Vec3(0.25, 0.25, 0.25);
  double shininess = 20;
  // Solid texture (7.5.2, volume mapping): a factor per channel on the ambient and diffuse
  // coefficients at a world point; empty = none.
  std::function<Vec3(const Vec3&)> texture;
  // Bump map (7.5.2) over space: the point is displaced by bump(P) along the normal, so the
  // normal tilts against the gradient of bump in the tangent plane, n' ~ n - (g - (g . n) n)
  // (the lecture's n + beta_t (P_s x n) + beta_s (n x P_t) for a solid map); the gradient by
  // central differences of step bumpStep. Empty = none.
  std::function<double(const Vec3&)> bump;
  double bumpStep = 1e-4;
};

// Depth cueing (7.2.5): sigma linear in camera depth between (nearDepth, sigmaNear) and
// (farDepth, sigmaFar), constant outside; or exponential exp(-alpha depth).
struct DepthCue {
  enum class Kind { kNone, kLinear, kExponential };
  Kind kind = Kind::kNone;
  Vec3 farColor = Vec3(0, 0, 0);  // I_w, the "far away" colour
  double nearDepth = 0, farDepth = 1;
  double sigmaNear = 1, sigmaFar = 0;
  double alpha = 0;  // kExponential
};

// Everything the illumination model needs besides the surface: ambient intensity, lights,
// depth cue.
struct Lighting {
  Vec3 ambient = Vec3(1, 1, 1);  // I_a
  std::vector<Light> lights;
  DepthCue depthCue;

  // A head light (directional, from the viewer) plus a weaker key light from the upper left of
  // the view: a neutral default for technical pictures. `toViewer` is the unit direction from
  // the model toward the eye, `up` the camera's up.
  static Lighting Headlight(const Vec3& toViewer, const Vec3& up);
};

// Attenuation factor f_l(P) of a light at distance d (7.2.4); 1 for directional lights.
double Attenuation(const Light& light, double distance);
// Warn factor (-r . r')^mu with the cone cut-off (7.2.6); 1 for lights without a spot direction.
double SpotFactor(const Light& light, const Vec3& toLight);
// Warn's flaps (7.2.6): whether `point` lies in the light's flap box.
bool InsideFlaps(const Light& light, const Vec3& point);

// The Phong model (7.3.3) at `point` with unit normal `normal` and unit `toViewer`. A normal
// facing away from the viewer is flipped when `twoSided` (so open meshes shade on both sides).
// A light's term is scaled by its flaps and, with a shadow map, by the fraction of it reaching
// the point. Channels are not clamped.
Vec3 Illuminate(const Lighting& lighting, const Material& material, const Vec3& point, Vec3 normal,
                const Vec3& toViewer, bool twoSided = true);

// Depth cueing of `color` at camera depth `depth` (7.2.5).
Vec3 ApplyDepthCue(const DepthCue& cue, const Vec3& color, double depth);

}  // namespace gestalt
