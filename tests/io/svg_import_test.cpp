// import() of SVG: page units, viewBox and alignment against the bounds OpenSCAD 2021.01 gives
// for the same files (its DXF export), shapes against their exact polygon areas, strokes
// against the areas of their outlines, transforms against the determinant.
#include "io/svg_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

struct Read {
  Shape2d shape;
  std::vector<std::string> warnings;
};

Read Svg(const std::string& root, const std::string& body, SvgImportOptions o = {}) {
  const fs::path p = fs::temp_directory_path() / "gestalt_svg_import_test.svg";
  std::ofstream(p) << "<svg xmlns=\"http://www.w3.org/2000/svg\" " << root << ">" << body << "</svg>";
  Read r;
  r.shape = ReadSvg(p.string(), o, [&r](const std::string& w) { r.warnings.push_back(w); });
  return r;
}

const char* kRect = "<rect x=\"10\" y=\"10\" width=\"40\" height=\"20\"/>";

void ExpectBounds(const Shape2d& s, double x0, double x1, double y0, double y1, double tol = 2e-5) {
  const BBox b = s.Bounds();
  EXPECT_NEAR(b.min.x(), x0, tol);
  EXPECT_NEAR(b.max.x(), x1, tol);
  EXPECT_NEAR(b.min.y(), y0, tol);
  EXPECT_NEAR(b.max.y(), y1, tol);
}

TEST(SvgImportTest, PageUnitsAndViewBoxAsOpenScad) {
  // Given a 40 x 20 rectangle at (10, 10) on pages OpenSCAD 2021.01 imported (bounds from its
  // DXF export of each)
  // then millimetres with a viewBox twice as wide: xMidYMid meet scales by 0.5 and centres in y
  ExpectBounds(Svg("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 200 100\"", kRect).shape, 5, 25, 60, 70);
  // preserveAspectRatio none scales x and y separately
  ExpectBounds(Svg("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 200 100\" preserveAspectRatio=\"none\"", kRect).shape, 5, 25, 70, 90);
  // slice takes the larger factor, xMinYMax aligns
  ExpectBounds(Svg("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 200 100\" preserveAspectRatio=\"xMinYMax slice\"", kRect).shape,
               10, 50, 70, 90);
  // unitless sizes are 1/dpi inch (default 72), without a viewBox one user unit is 1 mm
  const double h = 25.4 * 100 / 72;
  ExpectBounds(Svg("width=\"100\" height=\"100\"", kRect).shape, 10, 50, h - 30, h - 10);
  // no size: the viewBox at dpi; its y offset is added (OpenSCAD 2021.01), not subtracted
  const double s = 25.4 / 72;
  ExpectBounds(Svg("viewBox=\"5 7 200 100\"", kRect).shape, s * 5, s * 45, s * (-7 - 30) + s * 100, s * (-7 - 10) + s * 100);
  // pt and px: 1/72 and 1/96 inch; center puts the box's centre at the origin
  ExpectBounds(Svg("width=\"40pt\" height=\"30px\"", kRect).shape, 10, 50, 7.9375 - 30, 7.9375 - 10);
  ExpectBounds(Svg("width=\"4in\" height=\"3cm\" viewBox=\"5 7 200 100\"", kRect, {.center = true}).shape, -7.5, 4.5, -5.1, 0.9);
  // percentages use the viewBox size as millimetres
  ExpectBounds(Svg("width=\"50%\" height=\"2em\" viewBox=\"0 0 200 100\"", kRect).shape, 10, 50, 70, 90);
}

TEST(SvgImportTest, CirclesAndEllipsesHave40Corners) {
  // Given a circle r = 10 and an ellipse 12 x 6 (one user unit = 1 mm)
  const Read r = Svg("width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"",
                     "<circle cx=\"30\" cy=\"30\" r=\"10\"/><ellipse cx=\"70\" cy=\"70\" rx=\"12\" ry=\"6\"/>");
  // then each is a 40-gon: area 20 r^2 sin(2 pi / 40), scaled by ry / rx for the ellipse
  ASSERT_EQ(r.shape.Contours().size(), 2u);
  const double unit = 20 * std::sin(2 * kPi / 40);
  EXPECT_NEAR(r.shape.Area(), unit * 100 + unit * 72, 2e-3);
  for (const Contour2d& c : r.shape.Contours()) EXPECT_EQ(c.size(), 40u);
}

TEST(SvgImportTest, StrokesOfLinesAndOpenPaths) {
  const std::string page = "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"";
  // Given a horizontal line 40 long, 4 wide, with square (default), butt and round caps
  const Read sq = Svg(page, "<line x1=\"10\" y1=\"50\" x2=\"50\" y2=\"50\" stroke-width=\"4\"/>");
  const Read butt = Svg(page, "<line x1=\"10\" y1=\"50\" x2=\"50\" y2=\"50\" style=\"stroke-width:4;stroke-linecap:butt\"/>");
  const Read round = Svg(page, "<line x1=\"10\" y1=\"50\" x2=\"50\" y2=\"50\" stroke-width=\"4\" stroke-linecap=\"round\"/>");
  // then the outlines are (40 + 4) x 4, 40 x 4, and 40 x 4 plus a disc of radius 2
  EXPECT_NEAR(sq.shape.Area(), 44 * 4, 1e-3);
  ExpectBounds(sq.shape, 8, 52, 48, 52);
  EXPECT_NEAR(butt.shape.Area(), 40 * 4, 1e-3);
  EXPECT_NEAR(round.shape.Area(), 160 + kPi * 4, 1e-2);
  // and a stroke width below 0.01 is 1; an open path is stroked, a closed one filled
  EXPECT_NEAR(Svg(page, "<polyline points=\"10,50 50,50\" stroke-width=\"0\"/>").shape.Area(), 41, 1e-3);
  EXPECT_NEAR(Svg(page, "<path d=\"M 10 50 H 50\" stroke-width=\"2\" stroke-linecap=\"butt\"/>").shape.Area(), 80, 1e-3);
  EXPECT_NEAR(Svg(page, "<path d=\"M 10 10 H 50 V 30 H 10 Z\"/>").shape.Area(), 800, 1e-9);
}

TEST(SvgImportTest, PathCommandsAndEvenOddHoles) {
  const std::string page = "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"";
  // Given a square with a hole and an island in one path, relative commands and implicit
  // line-to after a moveto
  const Read r = Svg(page, "<path d=\"m 10 10 h 80 v 80 h -80 z M 20 20 H 80 V 80 H 20 Z M 30 30 l 40 0 0 40 -40 0 z\"/>");
  // then the even-odd fill is 80^2 - 60^2 + 40^2
  EXPECT_NEAR(r.shape.Area(), 6400 - 3600 + 1600, 1e-9);
  // a quadratic and a cubic Bezier are 20 chords each: the area of the 21-point polygons
  // (here the parabola y = x^2 from its control polygon: exact area of the chords)
  const Read q = Svg(page, "<path d=\"M 0 100 Q 50 0 100 100 Z\"/>");
  double chords = 0.0;  // area between the chord polygon and the base line y = 100
  for (int i = 0; i < 20; ++i) {
    auto y = [](double t) { return 100 - 2 * (1 - t) * t * 100; };
    chords += (100.0 / 20) * ((100 - y(i / 20.0)) + (100 - y((i + 1) / 20.0))) / 2;
  }
  EXPECT_NEAR(q.shape.Area(), chords, 1e-3);
  // numbers without separators and with exponents
  EXPECT_NEAR(Svg(page, "<path d=\"M10,10h4e1v2.0e1H10z\"/>").shape.Area(), 800, 1e-9);
}

TEST(SvgImportTest, TransformsComposeFromTheShapeUp) {
  const std::string page = "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"";
  // Given a 10 x 10 square scaled by 2 inside a group rotated 30 degrees about (50, 50) and moved
  const Read r = Svg(page, "<g transform=\"translate(5, 0) rotate(30 50 50)\"><rect x=\"45\" y=\"45\" width=\"10\" height=\"10\" "
                           "transform=\"matrix(2 0 0 2 -50 -50)\"/></g>");
  // then the area is 400 (within perimeter x 2^-16: the rotated corners land on the grid) and
  // the centre (50, 50) is mapped to (55, 50): (55, 100 - 50) on the page
  EXPECT_NEAR(r.shape.Area(), 400, 80 * std::ldexp(1.0, -16));
  const BBox b = r.shape.Bounds();
  EXPECT_NEAR((b.min.x() + b.max.x()) / 2, 55, 1e-4);
  EXPECT_NEAR((b.min.y() + b.max.y()) / 2, 50, 1e-4);
  // skewX keeps the area
  EXPECT_NEAR(Svg(page, "<rect x=\"10\" y=\"10\" width=\"20\" height=\"10\" transform=\"skewX(30)\"/>").shape.Area(), 200, 60 * std::ldexp(1.0, -16));
}

TEST(SvgImportTest, DefsUseTextAndBadFiles) {
  const std::string page = "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"";
  // Given shapes inside <defs>, a <use> and <text>
  const Read r = Svg(page, "<defs><rect id=\"a\" x=\"0\" y=\"0\" width=\"100\" height=\"100\"/></defs><use href=\"#a\"/>"
                           "<text x=\"5\" y=\"5\">hi</text>" + std::string(kRect));
  // then only the rectangle is read, with one warning per skipped kind
  EXPECT_NEAR(r.shape.Area(), 800, 1e-9);
  EXPECT_EQ(r.warnings.size(), 2u);
  // an SVG without shapes is empty; malformed XML is a ParseError with its line
  EXPECT_TRUE(Svg(page, "").shape.Empty());
  EXPECT_THROW(Svg(page, "<rect x=\"1\""), ParseError);
  EXPECT_THROW(ReadSvg("/nonexistent/x.svg", {}, [](const std::string&) {}), Error);
}

}  // namespace
}  // namespace gestalt
