#include "render/render_options.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "kernel/core/error.h"
#include "render/color_model.h"

namespace gestalt {
namespace {

// Comma-separated finite numbers, exactly `count` of them; `what` names the field in errors.
std::vector<double> Numbers(const std::string& text, std::size_t count, const std::string& what) {
  std::vector<double> out;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw InvalidInput(what + ": '" + item + "' is not a finite number");
    out.push_back(v);
    at = comma + 1;
  }
  if (out.size() != count) throw InvalidInput(what + " needs " + std::to_string(count) + " numbers, got '" + text + "'");
  return out;
}

std::vector<std::string> Split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!text.empty() && text.back() == sep) out.push_back("");
  return out;
}

Vec3 Vector(const std::string& text, const std::string& what) {
  const std::vector<double> v = Numbers(text, 3, what);
  return {v[0], v[1], v[2]};
}

}  // namespace

RenderStyle ParseRenderStyle(const std::string& text) {
  if (text == "hidden-line") return RenderStyle::kHiddenLine;
  if (text == "hidden-dashed") return RenderStyle::kHiddenDashed;
  if (text == "painter") return RenderStyle::kPainter;
  if (text == "shaded") return RenderStyle::kShaded;
  if (text == "silhouette") return RenderStyle::kSilhouette;
  if (text == "raycast-depth") return RenderStyle::kRaycastDepth;
  if (text == "raycast-normal") return RenderStyle::kRaycastNormal;
  if (text == "raycast-id") return RenderStyle::kRaycastId;
  throw InvalidInput("unknown render style '" + text +
                     "' (hidden-line, hidden-dashed, painter, shaded, silhouette, raycast-depth, raycast-normal, raycast-id)");
}

const char* Name(RenderStyle style) {
  switch (style) {
    case RenderStyle::kHiddenLine: return "hidden-line";
    case RenderStyle::kHiddenDashed: return "hidden-dashed";
    case RenderStyle::kPainter: return "painter";
    case RenderStyle::kShaded: return "shaded";
    case RenderStyle::kSilhouette: return "silhouette";
    case RenderStyle::kRaycastDepth: return "raycast-depth";
    case RenderStyle::kRaycastNormal: return "raycast-normal";
    case RenderStyle::kRaycastId: return "raycast-id";
  }
  return "hidden-dashed";
}

Shading ParseShading(const std::string& text) {
  if (text == "flat") return Shading::kFlat;
  if (text == "gouraud") return Shading::kGouraud;
  if (text == "phong") return Shading::kPhong;
  throw InvalidInput("unknown shading '" + text + "' (flat, gouraud, phong)");
}

ShadowMode ParseShadows(const std::string& text) {
  if (text == "none") return ShadowMode::kNone;
  if (text == "hard") return ShadowMode::kHard;
  if (text == "soft") return ShadowMode::kSoft;
  throw InvalidInput("unknown shadows '" + text + "' (none, hard, soft)");
}

Light ParseLight(const std::string& text) {
  const std::string what = "light '" + text + "'";
  const std::size_t at = text.find('@');
  const std::vector<std::string> parts = Split(text.substr(0, at), ':');
  Light light;
  if (at != std::string::npos) {
    const Color c = ParseColor(text.substr(at + 1));
    light.intensity = Vec3(c.r, c.g, c.b);
  }
  const std::string kind = parts.empty() ? "" : parts[0];
  if (kind == "directional" && parts.size() == 2) {
    light.kind = Light::Kind::kDirectional;
    light.direction = Vector(parts[1], what);
    if (light.direction.squaredNorm() == 0) throw InvalidInput(what + ": the direction is zero");
  } else if (kind == "point" && parts.size() == 2) {
    light.kind = Light::Kind::kPoint;
    light.position = Vector(parts[1], what);
  } else if (kind == "spot" && (parts.size() == 4 || parts.size() == 5)) {
    light.kind = Light::Kind::kPoint;
    light.position = Vector(parts[1], what);
    light.spotDirection = Vector(parts[2], what);
    if (light.spotDirection.squaredNorm() == 0) throw InvalidInput(what + ": the spot direction is zero");
    const double cone = Numbers(parts[3], 1, what + " cone")[0];
    if (!(cone > 0 && cone <= 180)) throw InvalidInput(what + ": the cone half angle must be in (0, 180] degrees");
    light.spotCone = cone * std::numbers::pi / 180;
    if (parts.size() == 5) {
      light.spotExponent = Numbers(parts[4], 1, what + " exponent")[0];
      if (light.spotExponent < 0) throw InvalidInput(what + ": the exponent must be >= 0");
    }
  } else {
    throw InvalidInput(what + " is not directional:X,Y,Z, point:X,Y,Z or spot:X,Y,Z:DX,DY,DZ:CONE[:EXPONENT] (then @COLOUR)");
  }
  return light;
}

Material ParseMaterial(const std::string& text) {
  const std::vector<double> v = Numbers(text, 4, "material '" + text + "' (KA,KD,KS,EXPONENT)");
  for (int i = 0; i < 3; ++i)
    if (v[i] < 0) throw InvalidInput("material '" + text + "': reflection coefficients must be >= 0");
  if (v[3] < 0) throw InvalidInput("material '" + text + "': the exponent must be >= 0");
  return {Vec3::Constant(v[0]), Vec3::Constant(v[1]), Vec3::Constant(v[2]), v[3]};
}

std::function<Vec3(const Vec3&)> ParseTexture(const std::string& text) {
  const std::vector<std::string> parts = Split(text, ':');
  if (parts.size() != 2 || parts[0] != "checker") throw InvalidInput("texture '" + text + "' is not checker:SIZE");
  const double size = Numbers(parts[1], 1, "texture '" + text + "'")[0];
  if (!(size > 0)) throw InvalidInput("texture '" + text + "': the cell size must be positive");
  return [size](const Vec3& p) {
    const long long cell = static_cast<long long>(std::floor(p.x() / size) + std::floor(p.y() / size) + std::floor(p.z() / size));
    return (cell & 1) ? Vec3(Vec3::Constant(0.45)) : Vec3(Vec3::Ones());
  };
}

void ParseBump(const std::string& text, Material& material) {
  const std::vector<std::string> parts = Split(text, ':');
  if (parts.size() != 3 || parts[0] != "ripple") throw InvalidInput("bump '" + text + "' is not ripple:AMPLITUDE:WAVELENGTH");
  const double a = Numbers(parts[1], 1, "bump '" + text + "'")[0], l = Numbers(parts[2], 1, "bump '" + text + "'")[0];
  if (!(l > 0)) throw InvalidInput("bump '" + text + "': the wavelength must be positive");
  const double k = 2 * std::numbers::pi / l;
  material.bump = [a, k](const Vec3& p) { return a * std::sin(k * p.x()) * std::sin(k * p.y()); };
  material.bumpStep = l / 1000;
}

}  // namespace gestalt
