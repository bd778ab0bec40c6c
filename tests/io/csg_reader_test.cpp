// The .csg reader: every node type, every kind of error with its line and column.
#include "io/csg_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/mesh_io.h"
#include "io/read_input.h"
#include "kernel/core/error.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

Solid Read(const std::string& text, const CsgReadOptions& options = {}) {
  const CsgDesign d = ReadCsgDesignFromMemory(text, "t.csg", ".", options);
  return EvaluateCsgDesign(d, "t.csg", options);
}

double Volume(const std::string& text, const CsgReadOptions& options = {}) {
  const Solid s = Read(text, options);
  EXPECT_TRUE(s.Empty() || Validate(s.ToMesh()).ValidSolid());
  return s.Volume();
}

// The ParseError's line and column, and that its message contains `what`.
void ExpectParseError(const std::string& text, std::uint64_t line, std::uint64_t column, const std::string& what) {
  try {
    Read(text);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.where().file, "t.csg");
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().column, column) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

double NGonArea(int n, double r) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }

TEST(CsgReaderTest, Primitives) {
  EXPECT_NEAR(Volume("cube(size = [1, 2, 3], center = false);"), 6.0, 1e-12);
  EXPECT_NEAR(Volume("cube(size = 2, center = true);"), 8.0, 1e-12);
  // sphere and cylinder have OpenSCAD's vertices
  const Solid s = Read("sphere($fn = 12, $fa = 12, $fs = 2, r = 3);");
  EXPECT_EQ(s.ToMesh().VertexCount(), OpenScadSphere(3, {.fn = 12}).VertexCount());
  EXPECT_NEAR(Volume("cylinder($fn = 16, $fa = 12, $fs = 2, h = 2, r1 = 1, r2 = 1, center = true);"), 2 * NGonArea(16, 1), 1e-12);
  EXPECT_GT(Volume("cylinder($fn = 16, $fa = 12, $fs = 2, h = 2, r1 = 1, r2 = 0, center = false);"), 0.0);
  // polyhedron with OpenSCAD's clockwise faces, a quad base
  EXPECT_NEAR(Volume("polyhedron(points = [[10, 0, 0], [0, 10, 0], [-10, 0, 0], [0, -10, 0], [0, 0, 10]], "
                     "faces = [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3]], convexity = 1);"),
              200.0 * 10 / 3, 1e-9);
}

TEST(CsgReaderTest, BooleansTransformsAndGroups) {
  const std::string two = "cube(size = [2, 2, 2], center = true);\n"
                          "multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(size = [2, 2, 2], center = true); }\n";
  EXPECT_NEAR(Volume("group() {\n" + two + "}"), 12.0, 1e-12);
  EXPECT_NEAR(Volume("union() {\n" + two + "}"), 12.0, 1e-12);
  EXPECT_NEAR(Volume("difference() {\n" + two + "}"), 4.0, 1e-12);
  EXPECT_NEAR(Volume("intersection() {\n" + two + "}"), 4.0, 1e-12);
  EXPECT_NEAR(Volume("color([1, 0, 0, 1]) { render(convexity = 2) { " + two + " } }"), 12.0, 1e-12);
  // background and disabled subtrees are left out; '#' is kept
  EXPECT_NEAR(Volume("%cube(size = 5);\n*cube(size = 7);\n#cube(size = 1);"), 1.0, 1e-12);
  EXPECT_TRUE(Read("group();\ngroup() { }").Empty());
}

TEST(CsgReaderTest, TwoDNodesAndExtrusions) {
  EXPECT_NEAR(Volume("linear_extrude(height = 2, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n"
                     "  square(size = [2, 3], center = false);\n}"),
              12.0, 1e-12);
  EXPECT_NEAR(Volume("linear_extrude(height = 1, center = true, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n"
                     "  difference() { circle($fn = 8, $fa = 12, $fs = 2, r = 2); square(size = [1, 1], center = true); }\n}"),
              NGonArea(8, 2) - 1.0,
              // 2D booleans truncate to the 2^-16 grid: each vertex moves < sqrt 2 steps, so the
              // area changes by less than the perimeter (octagon plus square) times that
              (16 * 2 * std::sin(kPi / 8) + 4) * std::sqrt(2.0) / 65536);
  EXPECT_NEAR(Volume("linear_extrude(height = 1, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n"
                     "  polygon(points = [[0, 0], [4, 0], [4, 4], [0, 4], [1, 1], [3, 1], [3, 3], [1, 3]], "
                     "paths = [[0, 1, 2, 3], [4, 5, 6, 7]], convexity = 1);\n}"),
              12.0, 1e-9);
  EXPECT_NEAR(Volume("linear_extrude(height = 1, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n"
                     "  offset(delta = 1, chamfer = false, $fn = 0, $fa = 12, $fs = 2) { square(size = [2, 2], center = true); }\n}"),
              16.0, 1e-6);
  EXPECT_NEAR(Volume("linear_extrude(height = 1, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {\n"
                     "  offset(r = 1, $fn = 16, $fa = 12, $fs = 2) { square(size = [2, 2], center = true); }\n}"),
              4 + 8 + NGonArea(16, 1), 1e-4);
  EXPECT_NEAR(Volume("rotate_extrude(angle = 360, convexity = 2, $fn = 12, $fa = 12, $fs = 2) {\n"
                     "  multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { square(size = [1, 1], center = false); }\n}"),
              NGonArea(12, 1) * 3.0, 1e-12);
  EXPECT_GT(Volume("linear_extrude(height = 10, center = false, convexity = 1, twist = 90, scale = [0.5, 0.5], $fn = 0, $fa = 12, $fs = 2) {"
                   " square(size = [2, 2], center = true); }"),
            0.0);
}

TEST(CsgReaderTest, HullAndMinkowski) {
  EXPECT_NEAR(Volume("hull() { cube(size = 1); multmatrix([[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(size = 1); } }"),
              4.0, 1e-12);
  EXPECT_NEAR(Volume("minkowski(convexity = 1) { cube(size = [1, 2, 3]); cube(size = [1, 1, 1], center = true); }"), 24.0, 1e-12);
  EXPECT_NEAR(Volume("linear_extrude(height = 1, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = 2) {"
                     " hull() { square(size = 1); multmatrix([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { square(size = 1); } } }"),
              3.0, 1e-12);
  // a non-convex operand: the 3-cube minus the unit cube at its corner, grown by 0.5 on every
  // side by the centred unit cube: [-0.5, 3.5]^3 minus the corner [-0.5, 0.5]^3
  EXPECT_NEAR(Volume("minkowski() {\n difference() { cube(size = 3); cube(size = 1); }\n cube(size = 1, center = true);\n}"), 63.0, 1e-9);
}

TEST(CsgReaderTest, ImportRelativeToTheCsgFolder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gestalt_csg_reader_test";
  std::filesystem::create_directories(dir);
  WriteMesh(Box(Vec3(1, 2, 3)), (dir / "box.stl").string());
  WriteMesh(Box(Vec3(1, 1, 1)), (dir / "box.off").string());
  std::ofstream(dir / "part.csg") << "union() {\n  import(file = \"box.stl\", layer = \"\", origin = [0, 0], scale = 1, convexity = 1, "
                                     "$fn = 0, $fa = 12, $fs = 2, timestamp = 0);\n"
                                     "  multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { import(file = \"box.off\"); }\n}\n";
  EXPECT_NEAR(ReadCsgSolid((dir / "part.csg").string()).Volume(), 7.0, 1e-12);
  EXPECT_NEAR(ReadAnyMesh((dir / "part.csg").string()).TriangleCount(), 24, 0);
  std::filesystem::remove_all(dir);
}

TEST(CsgReaderTest, ToleranceUsesOurTessellation) {
  const std::string text = "sphere($fn = 0, $fa = 12, $fs = 2, r = 10);";
  const double exact = 4.0 / 3.0 * kPi * 1000;
  const double scad = Volume(text);
  const double ours = Volume(text, {.tolerance = 1e-3});
  EXPECT_GT(std::fabs(scad - exact) / exact, 1e-2);
  // within the volume the chordal bound allows: area * tolerance
  EXPECT_LE(exact - ours, 4 * kPi * 100 * 1e-3);
  EXPECT_GE(exact - ours, 0.0);
}

TEST(CsgReaderTest, TwoDAtTopLevelIsRefusedForA3dMesh) {
  const CsgDesign d = ReadCsgDesignFromMemory("square(size = [2, 2], center = true);", "t.csg", ".");
  EXPECT_EQ(d.dimension, CsgDesign::Dimension::k2d);
  EXPECT_DOUBLE_EQ(d.shape.Area(), 4.0);
  try {
    EvaluateCsgDesign(d, "t.csg");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("2D design"), std::string::npos);
  }
}

TEST(CsgReaderTest, ErrorsHaveLineAndColumn) {
  ExpectParseError("cube(size = 1)", 1, 15, "expected ';' or '{'");
  ExpectParseError("cube(size = 1;", 1, 14, "expected ',' or ')'");
  ExpectParseError("union() {\n cube(size = 1);\n", 3, 1, "expected '}' closing union()");
  ExpectParseError("sphere(r = foo);", 1, 12, "found 'foo'");
  ExpectParseError("sphere(r = 1e999);", 1, 12, "expected a number");
  {  // a file outside the .csg's folder ("." here) is refused: untrusted references stay inside it
    std::ofstream(std::filesystem::temp_directory_path() / "gestalt_csg_reader_x.stl") << "solid x\nendsolid x\n";
    ExpectParseError("import(file = \"" + (std::filesystem::temp_directory_path() / "gestalt_csg_reader_x.stl").string() + "\");", 1, 1,
                     "outside the folder");
  }
  ExpectParseError("rotate_extrude() { square(size = [2, 2], center = true); }", 1, 1, "crosses the axis");
  ExpectParseError("cube(center = \"yes\");", 1, 15, "expected true or false, found a string");
  ExpectParseError("polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], faces = [[0, 1, 2]]);", 1, 1,
                   "polyhedron(): the mesh is not closed");
  ExpectParseError("/* never closed", 1, 1, "unterminated comment");
  ExpectParseError("cube(size = 1); 42", 1, 17, "expected a module name");
  // deep nesting is refused, not a stack overflow
  std::string deep;
  for (int i = 0; i < 20000; ++i) deep += "group() {";
  EXPECT_THROW(Read(deep), ParseError);
}

TEST(CsgReaderTest, EveryPrefixIsRefusedWithItsPlaceOrReadExactly) {
  // Given every prefix of a valid file (and every prefix with one byte flipped to garbage)
  const std::string text = "difference() {\n\tcube(size = [15, 15, 15], center = true);\n\tsphere($fn = 8, $fa = 12, $fs = 2, r = 10);\n}\n";
  // then only the empty prefix and those holding the closing brace read, the others are a
  // ParseError placed inside the prefix (never another exception, never past its end)
  const std::size_t closed = text.rfind('}') + 1;
  for (std::size_t n = 0; n <= text.size(); ++n) {
    const std::string prefix = text.substr(0, n);
    const bool complete = n == 0 || n >= closed;
    try {
      const Solid s = Read(prefix);
      EXPECT_TRUE(complete) << "read: '" << prefix << "'";
    } catch (const ParseError& e) {
      EXPECT_FALSE(complete) << e.what();
      const std::size_t lines = std::count(prefix.begin(), prefix.end(), '\n') + 1;
      EXPECT_GE(e.where().line, 1u) << e.what();
      EXPECT_LE(e.where().line, lines) << e.what();
    }
    for (std::size_t k = 0; k < n; k += 7) {  // a control byte inside: refused, never a crash
      std::string bad = prefix;
      bad[k] = '\x01';
      EXPECT_THROW(Read(bad), ParseError) << k;
    }
  }
  // The complete file against the same difference built without the reader: exactly equal volumes
  const Solid expected = CsgTree::Difference(CsgTree::Leaf(Solid(Box(Vec3(15, 15, 15), true))),
                                             {CsgTree::Leaf(Solid(OpenScadSphere(10, {.fn = 8})))}).Evaluate();
  EXPECT_EQ(Read(text).Volume(), expected.Volume());
  EXPECT_GT(expected.Volume(), 0.0);
}

}  // namespace
}  // namespace gestalt
