#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

Image::Image(int width, int height, Color fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || static_cast<double>(width) * height > 2147483648.0) {
    throw InvalidInput("Image: size " + std::to_string(width) + " x " + std::to_string(height) +
                       " must be positive with at most 2^31 pixels");
  }
  pixels_.assign(static_cast<std::size_t>(width) * height, fill);
}

void Image::Blend(int x, int y, const Color& c, float coverage) {
  if (!Contains(x, y)) return;
  const float a = std::clamp(c.a * coverage, 0.0f, 1.0f);
  if (a <= 0) return;
  Color& d = At(x, y);
  const float outA = a + d.a * (1 - a);
  if (outA <= 0) return;
  // Non-premultiplied source-over.
  d.r = (c.r * a + d.r * d.a * (1 - a)) / outA;
  d.g = (c.g * a + d.g * d.a * (1 - a)) / outA;
  d.b = (c.b * a + d.b * d.a * (1 - a)) / outA;
  d.a = outA;
}

void Image::Fill(const Color& c) { std::fill(pixels_.begin(), pixels_.end(), c); }

std::uint8_t ToByte(float v) {
  if (!(v > 0)) return 0;  // also NaN
  if (v >= 1) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0f));
}

std::vector<std::uint8_t> Image::ToRgba8() const {
  std::vector<std::uint8_t> out(pixels_.size() * 4);
  for (std::size_t i = 0; i < pixels_.size(); ++i) {
    out[4 * i + 0] = ToByte(pixels_[i].r);
    out[4 * i + 1] = ToByte(pixels_[i].g);
    out[4 * i + 2] = ToByte(pixels_[i].b);
    out[4 * i + 3] = ToByte(pixels_[i].a);
  }
  return out;
}

Image Image::FromRgba8(int width, int height, const std::vector<std::uint8_t>& rgba) {
  Image image(width, height);
  if (rgba.size() != image.pixels_.size() * 4) {
    throw InvalidInput("Image::FromRgba8: expected " + std::to_string(image.pixels_.size() * 4) + " bytes, got " +
                       std::to_string(rgba.size()));
  }
  for (std::size_t i = 0; i < image.pixels_.size(); ++i) {
    image.pixels_[i] = {rgba[4 * i] / 255.0f, rgba[4 * i + 1] / 255.0f, rgba[4 * i + 2] / 255.0f, rgba[4 * i + 3] / 255.0f};
  }
  return image;
}

}  // namespace gestalt
