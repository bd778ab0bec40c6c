// Image: a raster of linear RGBA float pixels, row 0 at the top (the viewport's y down).
//
// Colours are linear intensities in [0, 1] per channel (7.1.4, the RGB model); alpha is
// coverage / opacity. ToRgba8 rounds to 8 bits for a file writer; nothing here knows a format.
#pragma once

#include <cstdint>
#include <vector>

namespace gestalt {

// A linear RGBA colour.
struct Color {
  float r = 0, g = 0, b = 0, a = 1;

  static Color Gray(float v, float a = 1) { return {v, v, v, a}; }
  friend bool operator==(const Color&, const Color&) = default;
};

class Image {
 public:
  Image() = default;
  // width x height pixels of `fill`; throws InvalidInput on a non-positive size or one whose
  // pixel count exceeds 2^31.
  Image(int width, int height, Color fill = {0, 0, 0, 0});

  int Width() const { return width_; }
  int Height() const { return height_; }
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  // Pixel access without bounds checks (callers check Contains).
  const Color& At(int x, int y) const { return pixels_[Index(x, y)]; }
  Color& At(int x, int y) { return pixels_[Index(x, y)]; }
  // Source-over blend of `c` with its alpha scaled by `coverage` in [0, 1]; outside is ignored.
  void Blend(int x, int y, const Color& c, float coverage = 1.0f);
  void Fill(const Color& c);

  // 8-bit RGBA, row-major from the top, each channel clamped to [0, 1] and rounded.
  std::vector<std::uint8_t> ToRgba8() const;
  // The image from 8-bit RGBA bytes (width * height * 4 of them); throws InvalidInput otherwise.
  static Image FromRgba8(int width, int height, const std::vector<std::uint8_t>& rgba);

 private:
  std::size_t Index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  int width_ = 0;
  int height_ = 0;
  std::vector<Color> pixels_;
};

// Channel value in [0, 1] to a byte, clamped and rounded to nearest.
std::uint8_t ToByte(float v);

}  // namespace gestalt
