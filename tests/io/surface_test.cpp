// surface(): .dat and PNG height maps against the volume OpenSCAD's construction gives (each
// cell: the mean of its corners above the floor min(0, min - 1)).
#include "io/surface.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/csg_reader.h"
#include "io/png_writer.h"
#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "render/image.h"

namespace gestalt {
namespace {

namespace fs = std::filesystem;

double CellVolume(const HeightMap& m) {
  double floor = 0.0, v = 0.0;
  for (double h : m.heights) floor = std::min(floor, h - 1);
  for (int i = 1; i < m.rows; ++i)
    for (int j = 1; j < m.columns; ++j) v += (m.At(i - 1, j - 1) + m.At(i - 1, j) + m.At(i, j - 1) + m.At(i, j)) / 4 - floor;
  return v;
}

fs::path Temp(const std::string& name) { return fs::temp_directory_path() / ("gestalt_surface_" + name); }

TEST(SurfaceTest, DatWithNegativeHeightsAndShortRows) {
  // Given rows with negative values, a comment and a short row (padded with 0)
  const fs::path p = Temp("neg.dat");
  std::ofstream(p) << "# heights\n1 2 3 -1\n\n0 -2 4 1\n3 3\n";
  std::vector<std::string> warnings;
  const HeightMap m = ReadHeightMap(p.string(), false, [&](const std::string& w) { warnings.push_back(w); });
  ASSERT_EQ(m.rows, 3);
  ASSERT_EQ(m.columns, 4);
  EXPECT_EQ(m.At(2, 3), 0.0);
  EXPECT_TRUE(warnings.empty());
  const Mesh mesh = SurfaceMesh(m, false);
  EXPECT_TRUE(Validate(mesh).ValidSolid());
  // floor -3; cells 0.25, 1.75, 1.75 and (0-2+3+3)/4, (-2+4+3+0)/4, (4+1+0+0)/4, each + 3
  EXPECT_NEAR(SignedVolume(mesh), 0.25 + 1.75 + 1.75 + 1.0 + 1.25 + 1.25 + 18, 1e-12);
  EXPECT_NEAR(SignedVolume(mesh), CellVolume(m), 1e-12);
  // centred: moved by -(columns - 1) / 2, -(rows - 1) / 2
  const Mesh centred = SurfaceMesh(m, true);
  EXPECT_NEAR(SignedVolume(centred), CellVolume(m), 1e-12);
  Vec3 lo = centred.positions[0];
  for (const Vec3& q : centred.positions) lo = lo.cwiseMin(q);
  EXPECT_EQ(lo, Vec3(-1.5, -1.0, -3.0));
  // a value that is not a number ends the data with a warning
  std::ofstream(p) << "1 2\n3 x 4\n5 6\n";
  const HeightMap cut = ReadHeightMap(p.string(), false, [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_EQ(cut.rows, 2);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(":2: illegal value 'x'"), std::string::npos) << warnings[0];
  fs::remove(p);
}

TEST(SurfaceTest, PngLuminanceAndInvert) {
  // Given a 3 x 2 image of known bytes
  const std::vector<std::uint8_t> rgba = {0, 0, 0, 255, 255, 255, 255, 255, 10, 20, 30, 255,
                                          200, 100, 50, 255, 7, 7, 7, 0, 90, 90, 90, 255};
  const fs::path p = Temp("img.png");
  WritePng(p.string(), Image::FromRgba8(3, 2, rgba));
  const HeightMap m = ReadHeightMap(p.string(), false, [](const std::string&) {});
  ASSERT_EQ(m.rows, 2);
  ASSERT_EQ(m.columns, 3);
  // the image's top row is the largest y; alpha is ignored
  EXPECT_NEAR(m.At(1, 2), 100.0 / 255 * (0.2126 * 10 + 0.7152 * 20 + 0.0722 * 30), 1e-12);
  EXPECT_NEAR(m.At(0, 1), 100.0 / 255 * 7, 1e-12);
  const HeightMap inv = ReadHeightMap(p.string(), true, [](const std::string&) {});
  EXPECT_NEAR(inv.At(1, 1), 100.0 / 255 * (1 - 255), 1e-9);
  EXPECT_TRUE(Validate(SurfaceMesh(inv, true)).ValidSolid());
  EXPECT_NEAR(SignedVolume(SurfaceMesh(inv, true)), CellVolume(inv), 1e-9);
  fs::remove(p);
}

TEST(SurfaceTest, ThroughTheReader) {
  // Given OpenSCAD's export of surface() with its timestamp, the .dat beside the .csg
  const fs::path dat = Temp("r.dat"), csg = Temp("r.csg"), missing = Temp("m.csg");
  std::ofstream(dat) << "1 2\n3 4\n";
  std::ofstream(csg) << "surface(file = \"" << dat.filename().string() << "\", center = true, invert = false, timestamp = 1);\n";
  EXPECT_NEAR(ReadCsgSolid(csg.string()).Volume(), 2.5, 1e-12);  // one cell: mean 2.5 above the floor 0
  std::ofstream(missing) << "surface(file = \"gestalt_no_such.dat\");\n";
  EXPECT_THROW(ReadCsgSolid(missing.string()), Error);
  fs::remove(dat);
  fs::remove(csg);
  fs::remove(missing);
}

}  // namespace
}  // namespace gestalt
