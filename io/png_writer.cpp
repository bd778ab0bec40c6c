#include "io/png_writer.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/file_error.h"
#include "io/internal/byte_stream.h"
#include "kernel/core/error.h"

namespace gestalt {

// libpng's simplified API (1.6): no setjmp, errors come back in png_image::message.
std::string EncodePng(const Image& image) {
  if (image.Width() <= 0 || image.Height() <= 0) throw InvalidInput("PNG: the image is empty");
  const std::vector<std::uint8_t> rgba = image.ToRgba8();
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.Width());
  png.height = static_cast<png_uint_32>(image.Height());
  png.format = PNG_FORMAT_RGBA;
  png_alloc_size_t bytes = 0;  // the size is asked first
  std::string encoded;
  bool ok = png_image_write_to_memory(&png, nullptr, &bytes, 0, rgba.data(), 0, nullptr);
  if (ok) {
    encoded.resize(bytes);
    ok = png_image_write_to_memory(&png, encoded.data(), &bytes, 0, rgba.data(), 0, nullptr);
    encoded.resize(bytes);
  }
  if (!ok) {
    const std::string why = png.message;
    png_image_free(&png);
    throw Error("PNG encoder: " + why);
  }
  return encoded;
}

// Encoded in memory, then written whole: the file is replaced only by a complete PNG
// (internal::ByteSink).
void WritePng(const std::string& path, const Image& image) {
  if (image.Width() <= 0 || image.Height() <= 0) throw InvalidInput("WritePng " + path + ": the image is empty");
  std::string encoded;
  try {
    encoded = EncodePng(image);
  } catch (const Error& e) {
    throw Error("cannot write PNG file '" + path + "': " + e.what());
  }
  internal::ByteSink::WriteFile(path, encoded);
}

Image ReadPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError("read", path, EISDIR);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw FileError("open", path, errno);
  if (!png_image_begin_read_from_stdio(&png, file.get())) {
    const std::string why = png.message;
    png_image_free(&png);
    throw ParseError({path}, "not a readable PNG file: " + why);
  }
  png.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw ParseError({path}, "corrupt PNG data: " + why);
  }
  return Image::FromRgba8(static_cast<int>(png.width), static_cast<int>(png.height), rgba);
}

}  // namespace gestalt
