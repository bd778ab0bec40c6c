// SVG writer: structure (groups and classes), coordinates inside the viewport, numbers,
// errors naming the file.
#include <gtest/gtest.h>

#include <regex>

#include "io/svg_writer.h"
#include "kernel/core/error.h"
#include "render/hidden_line.h"
#include "support/test_meshes.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

Drawing CubeDrawing() {
  const Mesh cube = testing::UnitCube();
  return HiddenLineDrawing(cube, testing::ParallelCamera({0.5, 0.5, 0.5}, {1, -1, 1}, 300, 100.0));
}

TEST(VectorSvg, GroupsAndClassesAndCoordinatesInsideTheViewport) {
  // Given the iso cube with hidden lines, when written, then there is one object group with a
  // hidden and a visible group, classed paths, dashes on the hidden group, and every
  // coordinate lies in the 300 x 300 viewport.
  const std::string svg = SvgString(CubeDrawing());
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"300\" height=\"300\" viewBox=\"0 0 300 300\">"),
            std::string::npos);
  EXPECT_NE(svg.find("<g class=\"object\" id=\"object-0\""), std::string::npos);
  EXPECT_NE(svg.find("<g class=\"hidden\""), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"4 3\""), std::string::npos);
  EXPECT_NE(svg.find("<g class=\"visible\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"visible silhouette\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"visible crease\""), std::string::npos);
  EXPECT_LT(svg.find("<g class=\"hidden\""), svg.find("<g class=\"visible\""));  // visible on top
  // Balanced groups.
  std::size_t open = 0, close = 0;
  for (std::size_t at = 0; (at = svg.find("<g ", at)) != std::string::npos; ++at) ++open;
  for (std::size_t at = 0; (at = svg.find("</g>", at)) != std::string::npos; ++at) ++close;
  EXPECT_EQ(open, 3u);
  EXPECT_EQ(open, close);
  // Coordinates of all path data.
  const std::regex pathData(" d=\"([^\"]*)\"");
  const std::regex number("-?[0-9]+(\\.[0-9]+)?");
  int count = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), pathData); it != std::sregex_iterator(); ++it) {
    const std::string d = (*it)[1];
    for (auto n = std::sregex_iterator(d.begin(), d.end(), number); n != std::sregex_iterator(); ++n) {
      const double v = std::stod(n->str());
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 300.0);
      ++count;
    }
  }
  EXPECT_GE(count, 2 * 12);
}

TEST(VectorSvg, HiddenLinesCanBeLeftOutAndStyled) {
  SvgOptions opt;
  opt.drawHidden = false;
  const std::string plain = SvgString(CubeDrawing(), opt);
  EXPECT_EQ(plain.find("hidden"), std::string::npos);
  opt.drawHidden = true;
  opt.hiddenDash = "";
  opt.hiddenWidth = 0.25;
  const std::string solid = SvgString(CubeDrawing(), opt);
  EXPECT_EQ(solid.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(solid.find("stroke-width=\"0.25\""), std::string::npos);
}

TEST(VectorSvg, CompactNumbersAndPolygonsInOrder) {
  Drawing d;
  d.width = 10;
  d.height = 10;
  d.objects = {"a&b"};
  d.polygons.push_back({{{1, 1}, {2.5, 1}, {2, 3}}, {1, 0, 0}, 0, 0});
  d.polygons.push_back({{{1.126, 1}, {-0.0001, 1}, {2, 3.10}}, {0, 0, 1}, 0, 1});
  d.lines.push_back({{{0, 0}, {1.005, 2}}, LineKind::kVisible, EdgeClass::kCurve, 0});
  const std::string svg = SvgString(d);
  EXPECT_NE(svg.find("points=\"1,1 2.5,1 2,3\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("points=\"1.13,1 0,1 2,3.1\""), std::string::npos) << svg;
  EXPECT_LT(svg.find("#ff0000"), svg.find("#0000ff"));
  EXPECT_NE(svg.find("id=\"a&amp;b\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"visible curve\""), std::string::npos);
}

TEST(VectorSvg, ErrorsNameTheFile) {
  try {
    WriteSvg("/nonexistent-dir/x.svg", CubeDrawing());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.svg"), std::string::npos);
  }
  EXPECT_THROW(SvgString(Drawing{}), InvalidInput);
}

}  // namespace
}  // namespace gestalt
