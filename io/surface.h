// OpenSCAD's surface(): a height map from a .dat text file or a PNG image, as the solid
// OpenSCAD 2021.01 builds from it.
//
// Heights: .dat is rows of numbers separated by spaces or tabs (lines starting with '#' and
// empty lines skipped; a row shorter than the longest is padded with 0, as OpenSCAD's map
// gives 0 for a missing entry); reading stops, with a warning, at the first value that is not
// a number. PNG: each pixel's luminance 0.2126 R + 0.7152 G + 0.0722 B of its 8-bit RGB
// (16-bit channels keep their high byte, palettes and grey are expanded, alpha is ignored, no
// gamma is applied: what lodepng gives OpenSCAD), height 100 / 255 times it, or times
// (1 - it) with `invert` (OpenSCAD 2021.01's formula, which makes inverted heights
// negative); the image's top row is the largest y.
//
// The solid: row i, column j at (j, i) (moved by -(columns - 1) / 2, -(rows - 1) / 2 with
// `center`); each cell is four triangles meeting at its centre at the mean of its corners;
// walls go down to the floor min(0, min height - 1). A cell's volume is thus its corners'
// mean height above the floor.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kernel/mesh/mesh.h"

namespace gestalt {

struct HeightMap {
  int rows = 0, columns = 0;
  std::vector<double> heights;  // rows * columns, row-major
  double At(int row, int column) const { return heights[std::size_t(row) * std::size_t(columns) + std::size_t(column)]; }
};

// Reads a .png (by its signature) or else a .dat file. Throws Error when the file cannot be
// opened, ParseError for a PNG libpng refuses; `warn` receives a .dat's stray value.
HeightMap ReadHeightMap(const std::string& path, bool invert, const std::function<void(const std::string&)>& warn);

// The closed, outward triangle mesh of surface(); empty for fewer than 2 rows or columns.
Mesh SurfaceMesh(const HeightMap& map, bool center);

}  // namespace gestalt
