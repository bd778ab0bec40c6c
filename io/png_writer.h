// PNG files for Images (libpng behind this interface). 8-bit RGBA, non-interlaced.
#pragma once

#include <string>

#include "render/image.h"

namespace gestalt {

// Writes `image` as 8-bit RGBA PNG (channels clamped and rounded, see ToRgba8). Throws Error
// naming the file when it cannot be opened or written.
void WritePng(const std::string& path, const Image& image);
// The bytes WritePng writes (a notebook's image/png, Python's _repr_png_).
std::string EncodePng(const Image& image);

// Reads any PNG libpng understands (palette, grey, 16 bit are expanded to 8-bit RGBA). Throws
// FileError (io/file_error.h) when the file cannot be opened, ParseError naming it when it is
// not a valid PNG. Used by tests and image
// comparisons.
Image ReadPng(const std::string& path);

}  // namespace gestalt
