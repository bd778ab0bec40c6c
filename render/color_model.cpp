#include "render/color_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

void CheckUnit(double v, const char* name, const char* where) {
  if (!(v >= 0.0 && v <= 1.0)) throw InvalidInput(std::string(where) + ": " + name + " must lie in [0, 1], got " + std::to_string(v));
}

double Hue(double h, const char* where) {
  if (!std::isfinite(h)) throw InvalidInput(std::string(where) + ": the hue must be finite");
  h = std::fmod(h, 360.0);
  return h < 0 ? h + 360.0 : h;
}

// The hue in degrees of an RGB colour with max m and chroma c > 0.
double HueOf(double r, double g, double b, double m, double c) {
  double h;
  if (m == r) h = (g - b) / c;
  else if (m == g) h = 2.0 + (b - r) / c;
  else h = 4.0 + (r - g) / c;
  h *= 60.0;
  return h < 0 ? h + 360.0 : h;
}

// HLS's helper (Foley 13.3.5): one channel from the two levels and the hue offset.
double HlsValue(double n1, double n2, double hue) {
  hue = std::fmod(hue + 360.0, 360.0);
  if (hue < 60) return n1 + (n2 - n1) * hue / 60.0;
  if (hue < 180) return n2;
  if (hue < 240) return n1 + (n2 - n1) * (240.0 - hue) / 60.0;
  return n1;
}

}  // namespace

Color FromHsv(const Hsv& hsv, float alpha) {
  CheckUnit(hsv.s, "saturation", "FromHsv");
  CheckUnit(hsv.v, "value", "FromHsv");
  const double h = Hue(hsv.h, "FromHsv") / 60.0, s = hsv.s, v = hsv.v;
  const int i = std::min(5, static_cast<int>(std::floor(h)));
  const double f = h - i, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r, g, b;
  switch (i) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q; break;
  }
  return {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b), alpha};
}

Color FromHls(const Hls& hls, float alpha) {
  CheckUnit(hls.l, "lightness", "FromHls");
  CheckUnit(hls.s, "saturation", "FromHls");
  const double h = Hue(hls.h, "FromHls"), l = hls.l, s = hls.s;
  const double n2 = l <= 0.5 ? l * (1 + s) : l + s - l * s, n1 = 2 * l - n2;
  if (s == 0) return {static_cast<float>(l), static_cast<float>(l), static_cast<float>(l), alpha};
  return {static_cast<float>(HlsValue(n1, n2, h + 120)), static_cast<float>(HlsValue(n1, n2, h)),
          static_cast<float>(HlsValue(n1, n2, h - 120)), alpha};
}

Hsv ToHsv(const Color& rgb) {
  const double r = rgb.r, g = rgb.g, b = rgb.b;
  const double m = std::max({r, g, b}), n = std::min({r, g, b}), c = m - n;
  return {c > 0 ? HueOf(r, g, b, m, c) : 0.0, m > 0 ? c / m : 0.0, m};
}

Hls ToHls(const Color& rgb) {
  const double r = rgb.r, g = rgb.g, b = rgb.b;
  const double m = std::max({r, g, b}), n = std::min({r, g, b}), c = m - n, l = (m + n) / 2;
  if (c == 0) return {0.0, l, 0.0};
  return {HueOf(r, g, b, m, c), l, l <= 0.5 ? c / (m + n) : c / (2 - m - n)};
}

Color ParseColor(const std::string& text) {
  const std::string bad = "colour '" + text + "' is not #rrggbb, hsv(h, s, v) or hls(h, l, s)";
  if (text.size() == 7 && text[0] == '#' &&
      std::all_of(text.begin() + 1, text.end(), [](unsigned char c) { return std::isxdigit(c); })) {
    const unsigned v = static_cast<unsigned>(std::stoul(text.substr(1), nullptr, 16));
    return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1.0f};
  }
  double a, b, c;
  char close = 0;
  int used = 0;
  if (std::sscanf(text.c_str(), "hsv(%lf ,%lf ,%lf %c%n", &a, &b, &c, &close, &used) == 4 && close == ')' &&
      used == static_cast<int>(text.size()))
    return FromHsv({a, b, c});
  if (std::sscanf(text.c_str(), "hls(%lf ,%lf ,%lf %c%n", &a, &b, &c, &close, &used) == 4 && close == ')' &&
      used == static_cast<int>(text.size()))
    return FromHls({a, b, c});
  throw InvalidInput(bad);
}

std::string ToHex(const Color& c) {
  auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return text;
}

Color ObjectColor(std::uint32_t i) { return FromHsv({std::fmod(137.507764 * i, 360.0), 0.55, 0.9}); }

}  // namespace gestalt
