#include "io/surface.h"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "kernel/core/error.h"
#include "kernel/shape2d/internal/triangulate.h"

namespace gestalt {
namespace {

HeightMap ReadDat(const std::string& path, const std::function<void(const std::string&)>& warn) {
  std::ifstream in(path);
  if (!in) throw Error("surface(): cannot open '" + path + "'");
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t lineNumber = 0;
  bool stop = false;
  while (!stop && std::getline(in, line)) {
    ++lineNumber;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<double> row;
    std::istringstream tokens(line);
    std::string token;
    while (tokens >> token) {
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != token.size()) {
        warn(path + ":" + std::to_string(lineNumber) + ": illegal value '" + token + "': the rest of the file is ignored");
        stop = true;
        break;
      }
      row.push_back(v);
    }
    if (!stop || !row.empty()) rows.push_back(std::move(row));
  }
  HeightMap m;
  m.rows = int(rows.size());
  for (const auto& r : rows) m.columns = std::max(m.columns, int(r.size()));
  m.heights.assign(std::size_t(m.rows) * std::size_t(m.columns), 0.0);
  for (int i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < rows[std::size_t(i)].size(); ++j) m.heights[std::size_t(i) * std::size_t(m.columns) + j] = rows[std::size_t(i)][j];
  return m;
}

struct PngFile {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~PngFile() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

// 8-bit RGBA rows of a PNG, top row first. False (with `why`) when libpng refuses the file.
bool DecodePng(PngFile& f, std::vector<png_byte>& pixels, png_uint_32& width, png_uint_32& height, std::string& why) {
  static thread_local std::string message;
  f.png = png_create_read_struct(
      PNG_LIBPNG_VER_STRING, nullptr,
      [](png_structp p, png_const_charp m) {
        message = m;
        png_longjmp(p, 1);
      },
      [](png_structp, png_const_charp) {});
  if (!f.png) return why = "out of memory", false;
  f.info = png_create_info_struct(f.png);
  if (!f.info) return why = "out of memory", false;
  std::vector<png_bytep> rowPointers;
  if (setjmp(png_jmpbuf(f.png))) return why = message, false;
  png_init_io(f.png, f.file);
  png_read_info(f.png, f.info);
  width = png_get_image_width(f.png, f.info);
  height = png_get_image_height(f.png, f.info);
  const int color = png_get_color_type(f.png, f.info);
  if (png_get_bit_depth(f.png, f.info) == 16) png_set_strip_16(f.png);  // the high byte, as lodepng
  if (color == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(f.png);
  if (color == PNG_COLOR_TYPE_GRAY || color == PNG_COLOR_TYPE_GRAY_ALPHA) {
    png_set_expand_gray_1_2_4_to_8(f.png);
    png_set_gray_to_rgb(f.png);
  }
  if (png_get_valid(f.png, f.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(f.png);
  png_set_filler(f.png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(f.png);
  png_read_update_info(f.png, f.info);
  if (png_get_rowbytes(f.png, f.info) != std::size_t(width) * 4) return why = "unexpected row layout", false;
  pixels.resize(std::size_t(width) * std::size_t(height) * 4);
  rowPointers.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rowPointers[y] = pixels.data() + std::size_t(y) * width * 4;
  png_read_image(f.png, rowPointers.data());
  png_read_end(f.png, nullptr);
  return true;
}

HeightMap ReadPng(const std::string& path, bool invert) {
  PngFile f;
  f.file = std::fopen(path.c_str(), "rb");
  if (!f.file) throw Error("surface(): cannot open '" + path + "'");
  std::vector<png_byte> pixels;
  png_uint_32 width = 0, height = 0;
  std::string why;
  if (!DecodePng(f, pixels, width, height, why)) throw ParseError(FileLocation{.file = path}, "cannot read the PNG image: " + why);
  if (std::size_t(width) * height > (std::size_t(1) << 26)) throw ParseError(FileLocation{.file = path}, "the image has more than 2^26 pixels");
  HeightMap m;
  m.rows = int(height);
  m.columns = int(width);
  m.heights.resize(std::size_t(width) * height);
  for (png_uint_32 y = 0; y < height; ++y) {
    for (png_uint_32 x = 0; x < width; ++x) {
      const png_byte* p = pixels.data() + (std::size_t(y) * width + x) * 4;
      const double pixel = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      m.heights[std::size_t(height - 1 - y) * width + x] = 100.0 / 255 * (invert ? 1 - pixel : pixel);
    }
  }
  return m;
}

}  // namespace

HeightMap ReadHeightMap(const std::string& path, bool invert, const std::function<void(const std::string&)>& warn) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw Error("surface(): cannot open '" + path + "'");
  char signature[8] = {};
  probe.read(signature, 8);
  if (probe.gcount() == 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(signature), 0, 8) == 0) return ReadPng(path, invert);
  return ReadDat(path, warn);
}

Mesh SurfaceMesh(const HeightMap& map, bool center) {
  Mesh mesh;
  const int rows = map.rows, cols = map.columns;
  if (rows < 2 || cols < 2) return mesh;
  double floor = 0.0;
  for (double h : map.heights) floor = std::min(floor, h - 1);
  const double ox = center ? -(cols - 1) / 2.0 : 0.0, oy = center ? -(rows - 1) / 2.0 : 0.0;
  auto top = [&](int i, int j) { return std::uint32_t(i * cols + j); };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) mesh.positions.emplace_back(ox + j, oy + i, map.At(i, j));
  // Cell centres.
  const std::uint32_t centres = std::uint32_t(mesh.positions.size());
  for (int i = 1; i < rows; ++i)
    for (int j = 1; j < cols; ++j) {
      const double v = (map.At(i - 1, j - 1) + map.At(i - 1, j) + map.At(i, j - 1) + map.At(i, j)) / 4;
      mesh.positions.emplace_back(ox + j - 0.5, oy + i - 0.5, v);
    }
  for (int i = 1; i < rows; ++i)
    for (int j = 1; j < cols; ++j) {
      const std::uint32_t c = centres + std::uint32_t((i - 1) * (cols - 1) + (j - 1));
      const std::uint32_t v1 = top(i - 1, j - 1), v2 = top(i - 1, j), v3 = top(i, j - 1), v4 = top(i, j);
      // Counter-clockwise seen from above (+z): the outward side of the top.
      mesh.triangles.push_back({v1, v2, c});
      mesh.triangles.push_back({v2, v4, c});
      mesh.triangles.push_back({v4, v3, c});
      mesh.triangles.push_back({v3, v1, c});
    }
  // The boundary of the grid counter-clockwise seen from above, with a floor vertex under each.
  std::vector<std::uint32_t> ring;
  for (int j = 0; j < cols - 1; ++j) ring.push_back(top(0, j));
  for (int i = 0; i < rows - 1; ++i) ring.push_back(top(i, cols - 1));
  for (int j = cols - 1; j > 0; --j) ring.push_back(top(rows - 1, j));
  for (int i = rows - 1; i > 0; --i) ring.push_back(top(i, 0));
  const std::uint32_t floorStart = std::uint32_t(mesh.positions.size());
  std::vector<Vec2> outline;
  for (std::uint32_t v : ring) {
    const Vec3 p = mesh.positions[v];
    mesh.positions.emplace_back(p.x(), p.y(), floor);
    outline.emplace_back(p.x(), p.y());
  }
  const std::uint32_t n = std::uint32_t(ring.size());
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t a = ring[k], b = ring[(k + 1) % n], fa = floorStart + k, fb = floorStart + (k + 1) % n;
    mesh.triangles.push_back({a, fa, fb});  // the wall, outward
    mesh.triangles.push_back({a, fb, b});
  }
  for (const auto& t : internal::TriangulateContours({outline})) {
    mesh.triangles.push_back({floorStart + t[0], floorStart + t[2], floorStart + t[1]});  // facing down
  }
  return mesh;
}

}  // namespace gestalt
