// text(): glyph outlines against OpenSCAD 2021.01's output for the same text (its DXF export,
// 6 digits, and its binary STL of linear_extrude(height = 1), whose float32 vertices hold the
// 2^-16 grid points exactly), and the invariants of size, spacing, alignment and direction.
#include "io/text_shape.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "io/csg_reader.h"
#include "kernel/core/error.h"

namespace gestalt {
namespace {

std::vector<std::string> g_warnings;
void Collect(const std::string& w) { g_warnings.push_back(w); }

Shape2d Text(TextOptions o) {
  if (o.segments == 2) o.segments = TextSegments(o.size, {});
  return TextShape(o, Collect);
}

TEST(TextShapeTest, SegmentsFollowOpenScadsFragmentRule) {
  // Given OpenSCAD's rule max(floor(fragments(size) / 8) + 1, 2)
  // then size 10 with the defaults has 30 fragments: 4 chords; $fn = 40: 6; $fs = 0.1, $fa = 2
  // at size 3: 180 fragments, 23 chords; a tiny or negative size: 2
  EXPECT_EQ(TextSegments(10.0, {}), 4);
  EXPECT_EQ(TextSegments(10.0, {.fn = 40}), 6);
  EXPECT_EQ(TextSegments(3.0, {.fn = 0, .fa = 2, .fs = 0.1}), 23);
  EXPECT_EQ(TextSegments(-5.0, {}), 2);
}

TEST(TextShapeTest, LetterHHasOpenScadsVertices) {
  // Given "H" in the default font (Liberation Sans) at size 10
  const Shape2d h = Text({.text = "H"});
  // then it is one 12-corner contour whose corners are OpenSCAD's (its DXF export, 6 digits)
  ASSERT_EQ(h.Contours().size(), 1u);
  ASSERT_EQ(h.Contours()[0].size(), 12u);
  const std::vector<double> xs{1.1393, 2.43449, 7.60179, 8.89699}, ys{0.0, 4.42819, 5.5132, 9.55479};
  for (const Vec2& p : h.Contours()[0]) {
    auto near = [](const std::vector<double>& v, double x) {
      return std::any_of(v.begin(), v.end(), [x](double r) { return std::fabs(r - x) <= 5e-6; });
    };
    EXPECT_TRUE(near(xs, p.x())) << p.x();
    EXPECT_TRUE(near(ys, p.y())) << p.y();
  }
  EXPECT_GT(h.Area(), 0.0);
  // and a second H starts one advance later (OpenSCAD: 10.9343, the advance divided by 1.024)
  const Shape2d hh = Text({.text = "HH"});
  std::set<double> left;
  for (const Contour2d& c : hh.Contours())
    for (const Vec2& p : c) left.insert(p.x());
  EXPECT_NEAR(*std::next(left.begin(), 4), 10.9343, 5e-5);
}

struct Reference {
  TextOptions options;
  double area;  // OpenSCAD 2021.01: volume of linear_extrude(height = 1) text(...), binary STL
  Vec2 min, max;
};

TEST(TextShapeTest, AreasAndBoundsAreOpenScads) {
  // Given texts in four fonts, both horizontal directions, a vertical one, alignment and
  // spacing, each with OpenSCAD's area and bounds
  const std::vector<Reference> refs{
      {{.text = "Hello"}, 99.53598048328422, {1.1392974853515625, -0.135589599609375}, {30.5057373046875, 10.063385009765625}},
      {{.text = "Wg,qj!", .size = 7, .font = "Liberation Serif:style=Bold"}, 78.11037216137629,
       {0.1376800537109375, -2.14556884765625}, {27.459030151367188, 6.745330810546875}},
      {{.text = "OpenSCAD", .size = 12, .font = "DejaVu Sans", .halign = "right", .valign = "top", .spacing = 1.3},
       344.33363958005793, {-114.54933166503906, -15.546173095703125}, {-4.4445037841796875, 0.28997802734375}},
      {{.text = "abc", .valign = "bottom", .direction = "rtl"}, 68.99264519312419, {0.589996337890625, 0.00189208984375},
       {22.048797607421875, 10.200897216796875}},
      {{.text = "Ttb", .halign = "center", .valign = "center", .direction = "ttb", .segments = 6}, 60.15497418562882,
       {-7.6680755615234375, -17.712356567382812}, {0.1846160888671875, 17.621292114257812}},
      {{.text = "\u0645\u0631\u062d\u0628\u0627 \u0628\u0627\u0644\u0639\u0627\u0644\u0645", .font = "DejaVu Sans"},
       179.5401442811126, {0.9493865966796875, -3.390594482421875}, {70.61416625976562, 10.551589965820312}},
  };
  for (const Reference& r : refs) {
    // when each is rendered
    const Shape2d s = Text(r.options);
    // then area and bounds are OpenSCAD's (bounds exactly: both land on the 2^-16 grid)
    EXPECT_NEAR(s.Area(), r.area, 1e-9 * r.area) << r.options.text;
    const BBox b = s.Bounds();
    EXPECT_EQ(b.min.x(), r.min.x()) << r.options.text;
    EXPECT_EQ(b.min.y(), r.min.y()) << r.options.text;
    EXPECT_EQ(b.max.x(), r.max.x()) << r.options.text;
    EXPECT_EQ(b.max.y(), r.max.y()) << r.options.text;
  }
}

TEST(TextShapeTest, SizeScalesTheOutlineLinearly) {
  // Given the same text at size 10 and 20 with the same chord count
  const Shape2d a = Text({.text = "Sg8", .segments = 5});
  const Shape2d b = Text({.text = "Sg8", .size = 20, .segments = 5});
  // then areas scale by 4 and bounds by 2, within the 2^-16 grid
  EXPECT_NEAR(b.Area(), 4 * a.Area(), 1e-3);
  EXPECT_NEAR(b.Bounds().min.x(), 2 * a.Bounds().min.x(), 4e-5);
  EXPECT_NEAR(b.Bounds().max.y(), 2 * a.Bounds().max.y(), 4e-5);
}

TEST(TextShapeTest, AlignmentMovesByTheAdvanceWidth) {
  // Given "AVA" left, centre and right aligned
  const Shape2d l = Text({.text = "AVA"});
  const Shape2d c = Text({.text = "AVA", .halign = "center"});
  const Shape2d r = Text({.text = "AVA", .halign = "right"});
  // then the shape moves by -width / 2 and -width (the same area up to the 2^-16 grid the
  // moved outline is snapped to)
  const double half = l.Bounds().min.x() - c.Bounds().min.x();
  EXPECT_GT(half, 5.0);
  EXPECT_NEAR(l.Bounds().min.x() - r.Bounds().min.x(), 2 * half, 4e-5);
  EXPECT_NEAR(c.Area(), l.Area(), 1e-5 * l.Area());
  // and top alignment moves down by the highest glyph box edge divided by 1.024 (OpenSCAD's
  // metric scale), so 2.4% of the glyphs stay above y = 0
  const Shape2d t = Text({.text = "AVA", .valign = "top"});
  EXPECT_NEAR(t.Bounds().max.y(), l.Bounds().max.y() * (1 - 1 / 1.024), 1e-3);
}

TEST(TextShapeTest, SpacingMultipliesAdvances) {
  // Given "ii" at spacing 1 and 3
  const Shape2d one = Text({.text = "ii"});
  const Shape2d three = Text({.text = "ii", .spacing = 3});
  // then the second glyph moves three times as far from the first
  auto span = [](const Shape2d& s) { return s.Bounds().max.x() - s.Bounds().min.x(); };
  const double glyph = span(Text({.text = "i"}));
  EXPECT_NEAR(span(three) - glyph, 3 * (span(one) - glyph), 1e-4);
}

TEST(TextShapeTest, RightToLeftReversesLatinGlyphs) {
  // Given "ab" right to left and "ba" left to right
  const Shape2d rtl = Text({.text = "ab", .direction = "rtl"});
  const Shape2d ltr = Text({.text = "ba"});
  // then they are the same shape
  EXPECT_NEAR(rtl.Area(), ltr.Area(), 1e-9 * ltr.Area());
  EXPECT_EQ(rtl.Bounds().min.x(), ltr.Bounds().min.x());
  EXPECT_EQ(rtl.Bounds().max.x(), ltr.Bounds().max.x());
}

TEST(TextShapeTest, EmptyTextAndSpacesMakeNothing) {
  EXPECT_TRUE(Text({.text = ""}).Empty());
  EXPECT_TRUE(Text({.text = "   "}).Empty());
  EXPECT_TRUE(Text({.text = "zero", .size = 0}).Empty());
}

TEST(TextShapeTest, UnknownAlignmentWarnsAndAlignsLeftBaseline) {
  // Given halign and valign OpenSCAD does not know
  g_warnings.clear();
  const Shape2d s = Text({.text = "x", .halign = "middle", .valign = "mid"});
  // then it warns twice and aligns as left / baseline
  EXPECT_EQ(g_warnings.size(), 2u);
  EXPECT_EQ(s.Bounds().min.x(), Text({.text = "x"}).Bounds().min.x());
  EXPECT_EQ(s.Bounds().min.y(), Text({.text = "x"}).Bounds().min.y());
}

TEST(TextShapeTest, CsgTextNodeReadsOpenScadsExport) {
  // Given the line OpenSCAD 2021.01 exports for linear_extrude(height = 1) text("Hello")
  const std::string csg =
      "linear_extrude(height = 1, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n"
      "  text(text = \"Hello\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", language = \"en\", "
      "script = \"Latn\", halign = \"left\", valign = \"baseline\", $fn = 0, $fa = 12, $fs = 2);\n}\n";
  const CsgReadOptions quiet{.warn = Collect};
  const Solid s = EvaluateCsgDesign(ReadCsgDesignFromMemory(csg, "hello.csg", ".", quiet), "hello.csg", quiet);
  // then the solid has OpenSCAD's volume
  EXPECT_NEAR(s.Volume(), 99.53598048328422, 1e-9 * 99.5);
  // and a text argument that is not a string is an error at its place
  EXPECT_THROW(ReadCsgDesignFromMemory("text(text = [1, 2]);", "bad.csg", ".", quiet), ParseError);
}

}  // namespace
}  // namespace gestalt
