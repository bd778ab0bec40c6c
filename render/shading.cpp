#include "render/shading.h"

#include <algorithm>
#include <cmath>

#include "render/shadow_map.h"

namespace gestalt {

Lighting Lighting::Headlight(const Vec3& toViewer, const Vec3& up) {
  const Vec3 v = toViewer.normalized();
  const Vec3 side = up.cross(v).normalized();  // image left
  Lighting l;
  l.ambient = Vec3(1, 1, 1);
  Light head;
  head.direction = v;
  head.intensity = Vec3(0.75, 0.75, 0.75);
  Light key;
  key.direction = (v + 0.8 * up.normalized() + 0.6 * side).normalized();
  key.intensity = Vec3(0.35, 0.35, 0.35);
  l.lights = {head, key};
  return l;
}

// 7.2.4: min(1 / (c0 + c1 d + c2 d^2), 1).
double Attenuation(const Light& light, double distance) {
  if (light.kind == Light::Kind::kDirectional) return 1.0;
  const double q = light.c0 + light.c1 * distance + light.c2 * distance * distance;
  return q > 1.0 ? 1.0 / q : 1.0;
}

// 7.2.6 and remark 7.9: zero beyond 90 degrees (for mu > 0) or beyond the cone.
double SpotFactor(const Light& light, const Vec3& toLight) {
  if (light.kind == Light::Kind::kDirectional || light.spotDirection.squaredNorm() == 0) return 1.0;
  const double cosGamma = -toLight.dot(light.spotDirection.normalized());
  if (light.spotCone < 1.5707963267948966 && cosGamma <= std::cos(light.spotCone)) return 0.0;
  if (light.spotExponent == 0) return 1.0;
  return cosGamma > 0 ? std::pow(cosGamma, light.spotExponent) : 0.0;
}

bool InsideFlaps(const Light& light, const Vec3& point) {
  return (point.array() >= light.flapLow.array()).all() && (point.array() <= light.flapHigh.array()).all();
}

Vec3 Illuminate(const Lighting& lighting, const Material& material, const Vec3& point, Vec3 normal,
                const Vec3& toViewer, bool twoSided) {
  if (twoSided && normal.dot(toViewer) < 0) normal = -normal;
  if (material.bump) {  // 7.5.2: tilt the normal against the bump's tangential gradient
    const double h = material.bumpStep;
    Vec3 g;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = h * Vec3::Unit(k);
      g[k] = (material.bump(point + e) - material.bump(point - e)) / (2 * h);
    }
    const Vec3 tilted = normal - (g - g.dot(normal) * normal);
    if (tilted.squaredNorm() > 0) normal = tilted.normalized();
  }
  const Vec3 texel = material.texture ? material.texture(point) : Vec3::Ones();
  const Vec3 diffuse = material.diffuse.cwiseProduct(texel);
  Vec3 color = lighting.ambient.cwiseProduct(material.ambient.cwiseProduct(texel));  // 7.2.1
  for (const Light& light : lighting.lights) {
    Vec3 toLight;
    double distance = 0;
    if (light.kind == Light::Kind::kDirectional) {
      toLight = light.direction.normalized();
    } else {
      toLight = light.position - point;
      distance = toLight.norm();
      if (distance == 0) continue;
      toLight /= distance;
    }
    const double cosPhi = normal.dot(toLight);  // Lambert (7.2.2)
    if (cosPhi <= 0) continue;                  // the light is behind the surface
    if (!InsideFlaps(light, point)) continue;
    double f = Attenuation(light, distance) * SpotFactor(light, toLight);
    if (f > 0 && light.shadow) f *= light.shadow->Lit(point, normal);
    if (f <= 0) continue;
    const Vec3 s = 2 * cosPhi * normal - toLight;  // mirror direction (7.2.3)
    const double cosPsi = toViewer.dot(s);
    const double specular = cosPsi > 0 ? std::pow(cosPsi, material.shininess) : 0.0;
    color += f * light.intensity.cwiseProduct(cosPhi * diffuse + specular * material.specular);
  }
  return color;
}

Vec3 ApplyDepthCue(const DepthCue& cue, const Vec3& color, double depth) {
  double sigma = 1;
  switch (cue.kind) {
    case DepthCue::Kind::kNone: return color;
    case DepthCue::Kind::kLinear: {
      const double span = cue.farDepth - cue.nearDepth;
      const double t = span > 0 ? std::clamp((depth - cue.nearDepth) / span, 0.0, 1.0) : (depth > cue.nearDepth ? 1.0 : 0.0);
      sigma = cue.sigmaNear + t * (cue.sigmaFar - cue.sigmaNear);
      break;
    }
    case DepthCue::Kind::kExponential: sigma = std::exp(-cue.alpha * std::max(depth, 0.0)); break;
  }
  return sigma * color + (1 - sigma) * cue.farColor;
}

}  // namespace gestalt
