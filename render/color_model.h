// Colour models (lecture 7.1.4-7.1.5): RGB in [0, 1] per channel, and the HSV cone and HLS
// double cone for choosing colours (hue in degrees [0, 360), saturation, value / lightness in
// [0, 1]); computations stay in RGB, as the lecture recommends. Conversions after Foley, van
// Dam et al. (13.3.4-13.3.5). Where the hue is undefined (greys) it is returned as 0.
#pragma once

#include <cstdint>
#include <string>

#include "render/image.h"

namespace gestalt {

struct Hsv {
  double h = 0, s = 0, v = 0;
};
struct Hls {
  double h = 0, l = 0, s = 0;
};

// Throws InvalidInput for a saturation, value or lightness outside [0, 1] or a non-finite
// hue; the hue is taken modulo 360.
Color FromHsv(const Hsv& hsv, float alpha = 1.0f);
Color FromHls(const Hls& hls, float alpha = 1.0f);
Hsv ToHsv(const Color& rgb);
Hls ToHls(const Color& rgb);

// "#rrggbb", "hsv(h, s, v)" or "hls(h, l, s)" (h in degrees, the others in [0, 1]) as a
// colour; throws InvalidInput naming the text otherwise.
Color ParseColor(const std::string& text);

// "#rrggbb" of a colour (channels clamped to [0, 1], rounded to bytes).
std::string ToHex(const Color& c);

// A distinct colour for object i: hues the golden angle (137.5 degrees) apart, S 0.55, V 0.9.
Color ObjectColor(std::uint32_t i);

}  // namespace gestalt
