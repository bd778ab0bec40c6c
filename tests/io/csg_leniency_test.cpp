// OpenSCAD's leniency in the .csg reader (issue 12): each case renders what OpenSCAD 2021.01
// renders (volumes checked against `openscad` by tests/conformance/) and warns with the line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/csg_reader.h"
#include "kernel/core/error.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

struct Result {
  Solid solid;
  std::vector<std::string> warnings;
  bool Warned(const std::string& what) const {
    for (const std::string& w : warnings)
      if (w.find(what) != std::string::npos) return true;
    return false;
  }
};

Result Read(const std::string& text, bool nonFiniteAsUndef = true) {
  Result r;
  CsgReadOptions o;
  o.nonFiniteAsUndef = nonFiniteAsUndef;
  o.warn = [&r](const std::string& m) { r.warnings.push_back(m); };
  r.solid = EvaluateCsgDesign(ReadCsgDesignFromMemory(text, "t.csg", ".", o), "t.csg", o);
  EXPECT_TRUE(r.solid.Empty() || Validate(r.solid.ToMesh()).ValidSolid());
  return r;
}

const char* kCubePoints = "points = [[0,0,0],[2,0,0],[2,2,0],[0,2,0],[0,0,2],[2,0,2],[2,2,2],[0,2,2]]";

TEST(CsgLeniencyTest, UnknownArgumentsAreIgnoredWithAWarning) {
  // Given OpenSCAD's surface-style timestamp on a node that does not take it
  const Result r = Read("cube(size = 2, timestamp = 12345);\n");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  ASSERT_TRUE(r.Warned("t.csg:1:16: warning: unknown argument 'timestamp' for cube()"));
}

TEST(CsgLeniencyTest, UnknownModulesAreIgnoredWithTheirChildren) {
  // Given modules OpenSCAD 2021.01 does not know (fill() and roof() came later): as OpenSCAD,
  // each is ignored with its children and a warning at its place
  const Result r = Read("fill() { square(size = 5); }\nroof(method = \"straight\") { square(size = 3); }\n"
                        "cube(size = 2);\n  frobnicate() { cube(size = 9); }\n");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:1:1: warning: ignoring unknown module 'fill' (fill() came after OpenSCAD 2021.01"));
  EXPECT_TRUE(r.Warned("t.csg:2:1: warning: ignoring unknown module 'roof'"));
  EXPECT_TRUE(r.Warned("t.csg:4:3: warning: ignoring unknown module 'frobnicate' and its children"));
  // and an import of a format OpenSCAD 2021.01 does not read makes nothing, with its warning
  const std::filesystem::path obj = "gestalt_leniency_x.obj";  // beside the .csg ("."): imports stay in its folder
  std::ofstream(obj) << "v 0 0 0\n";
  const Result i = Read("cube(size = 2);\nimport(file = \"" + obj.string() + "\");\n");
  EXPECT_NEAR(i.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(i.Warned("t.csg:2:1: warning: import(): unsupported file format '.obj'"));
}

TEST(CsgLeniencyTest, ExtrusionsTouchingThemselvesAreLeftOutOfUnions) {
  // Given two squares side by side extruded to a top scaled to the segment x = 0 that both
  // reach (walls meeting along it: OpenSCAD 2021.01 "The given mesh is not closed!") beside a cube
  const std::string touching =
      "linear_extrude(height = 3, slices = 20, scale = [0, 1]) {\n"
      " multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { square(size = [1, 1], center = true); }\n"
      " multmatrix([[1, 0, 0, -1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { square(size = [1, 1], center = true); }\n}\n";
  const Result r = Read("multmatrix([[1, 0, 0, 50], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(size = 1); }\n" + touching);
  // then, as OpenSCAD, the extrusion is left out with a warning at its line (volume of the cube)
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:1: warning: linear_extrude() left out of the top level: the given mesh is not closed"));
  // and alone it is an error (OpenSCAD would write the non-manifold mesh)
  EXPECT_THROW(Read(touching), ParseError);
}

TEST(CsgLeniencyTest, TheFirstChildSetsTheDimension) {
  // Given a 3D object first and a 2D one after it: the 2D one is ignored with a warning
  Result r = Read("cube(size = 2);\nsquare(size = 5);\n");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:1: warning: ignoring 2D object"));
  // and inside an operation
  r = Read("difference() {\n cube(size = 2);\n circle(r = 1);\n}\n");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:3:2: warning: ignoring 2D object in difference() (its first object is 3D"));
  // a 2D object first makes a 2D design
  const CsgDesign d = ReadCsgDesignFromMemory("square(size = 5);\ncube(size = 2);\n", "t.csg", ".", {.warn = [](const std::string&) {}});
  EXPECT_EQ(d.dimension, CsgDesign::Dimension::k2d);
  EXPECT_NEAR(d.shape.Area(), 25.0, 1e-12);
  // an extrusion ignores 3D children
  r = Read("linear_extrude(height = 2) {\n square(size = 1);\n cube(size = 3);\n}\n");
  EXPECT_NEAR(r.solid.Volume(), 2.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:3:2: warning: ignoring 3D object in the 2D operation linear_extrude()"));
}

TEST(CsgLeniencyTest, SingularAndNonFiniteMatricesRemoveTheirObject) {
  Result r = Read("cube(size = 1);\nmultmatrix([[1, 0, 0, 3], [0, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(size = 2); }\n");
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:1: warning: scaling a 3D object with 0"));
  // inf and nan as numbers (the .scad's meaning): the object is removed
  const std::string nonFinite = "cube(size = 1);\nmultmatrix([[1, nan, 0, 3], [0, inf, 0, 0], [0, -nan, 1, 0], [0, 0, 0, 1]]) { cube(size = 2); }\n";
  r = Read(nonFinite, false);
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:1: warning: the transformation matrix contains NaN or infinity"));
  // read as OpenSCAD reads the .csg: undef entries keep the identity's
  r = Read(nonFinite);
  EXPECT_NEAR(r.solid.Volume(), 1.0 + 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:17: warning: a non-finite number (inf or nan) is read as undef"));
  r = Read("linear_extrude(height = 1) {\n square(size = 1);\n multmatrix([[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { square(size = 2); }\n}\n");
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:3:2: warning: scaling a 2D object with 0"));
  // a short matrix keeps the identity's entries (OpenSCAD's reading)
  r = Read("multmatrix([[2, 0, 0, 0]]) { cube(size = 1); }\n");
  EXPECT_NEAR(r.solid.Volume(), 2.0, 1e-12);
}

TEST(CsgLeniencyTest, InfiniteAndNanSizesMakeNothing) {
  const Result r = Read("cube(size = 1);\ncube(size = [inf, 1, 1]);\nsphere(r = -nan);\ncylinder(h = inf, r1 = 1, r2 = 1);\n"
                        "multmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cylinder($fn = inf, h = 1, r1 = 1, r2 = 1, center = false); }\n",
                        false);
  // $fn = inf is 3 fragments, as OpenSCAD 2021.01's integer conversion makes it
  EXPECT_NEAR(r.solid.Volume(), 1.0 + 3 * std::sqrt(3.0) / 4, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:1: warning: cube() with an infinite or NaN size makes nothing"));
  EXPECT_TRUE(r.Warned("t.csg:3:1: warning: sphere()"));
  EXPECT_TRUE(r.Warned("t.csg:4:1: warning: cylinder()"));
  // As OpenSCAD reads the .csg: undef, so the defaults (a unit cube; h = 1)
  const Result u = Read("cube(size = [inf, 1, 1]);\nmultmatrix([[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) { cube(size = [2, 2, -inf]); }\n");
  EXPECT_NEAR(u.solid.Volume(), 2.0, 1e-12);
  // as for any size OpenSCAD cannot convert
  EXPECT_NEAR(Read("cube(size = \"big\");\n").solid.Volume(), 1.0, 1e-12);
  EXPECT_NEAR(Read("cube(size = [1, 2]);\n").solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(u.Warned("t.csg:1:13: warning: cube(): size is not a number or a vector of 3 numbers"));
}

TEST(CsgLeniencyTest, PolyhedronOrientations) {
  const std::string cw = "faces = [[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2],[7,4,0,3]]";
  const std::string ccw = "faces = [[3,2,1,0],[0,1,5,4],[4,5,6,7],[1,2,6,5],[2,3,7,6],[3,0,4,7]]";
  const std::string mixed = "faces = [[0,1,2,3],[0,1,5,4],[7,6,5,4],[5,6,2,1],[2,3,7,6],[7,4,0,3]]";
  // Given OpenSCAD's clockwise faces: the cube as it is
  Result r = Read("polyhedron(" + std::string(kCubePoints) + ", " + cw + ");");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.warnings.empty());
  // listed counter-clockwise (inward): turned outward, with a warning
  r = Read("polyhedron(" + std::string(kCubePoints) + ", " + ccw + ");");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("faces oriented inward turned outward"));
  // and so it unites like the outward one (OpenSCAD: 15)
  r = Read("polyhedron(" + std::string(kCubePoints) + ", " + ccw + ");\nmultmatrix([[1,0,0,1],[0,1,0,1],[0,0,1,1],[0,0,0,1]]) { cube(size = 2); }");
  EXPECT_NEAR(r.solid.Volume(), 15.0, 1e-12);
  // two faces flipped: repaired standing alone ...
  r = Read("polyhedron(" + std::string(kCubePoints) + ", " + mixed + ");");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("faces re-oriented consistently"));
  // ... but OpenSCAD leaves it out of a union ("The given mesh is not closed!"): 8, not 15
  r = Read("polyhedron(" + std::string(kCubePoints) + ", " + mixed + ");\nmultmatrix([[1,0,0,1],[0,1,0,1],[0,0,1,1],[0,0,0,1]]) { cube(size = 2); }");
  EXPECT_NEAR(r.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:1:1: warning: polyhedron() left out of the top level"));
  // a difference whose first child is left out is empty
  r = Read("difference() {\npolyhedron(" + std::string(kCubePoints) + ", " + mixed + ");\ncube(size = 1);\n}");
  EXPECT_TRUE(r.solid.Empty());
}

TEST(CsgLeniencyTest, OpenAndBadPolyhedra) {
  const std::string open = "faces = [[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2]]";
  // An open polyhedron alone cannot be a solid: a clear error
  try {
    Read("polyhedron(" + std::string(kCubePoints) + ", " + open + ");");
    ADD_FAILURE() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("t.csg:1:1: polyhedron(): the mesh is not closed"), std::string::npos) << e.what();
  }
  // in a union it is left out, as OpenSCAD does
  Result r = Read("polyhedron(" + std::string(kCubePoints) + ", " + open + ");\ncube(size = 1);");
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  // bad indices and points make nothing, with OpenSCAD's error as a warning
  r = Read("cube(size = 1);\npolyhedron(points = [[0, 0, 0]], faces = [[0, 1, 2]]);\npolyhedron(points = [[inf, 0, 0]], faces = [[0, 0, 0]]);\n"
           "polyhedron(points = undef, faces = [[1, 2, 3]]);");
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:2:47: warning: polyhedron(): point index 1 out of bounds (1 points)"));
  EXPECT_TRUE(r.Warned("t.csg:3:22: warning: polyhedron(): point 0 is not a vector of 3 finite numbers"));
  EXPECT_TRUE(r.Warned("t.csg:4:1: warning: polyhedron(): 'points' is not a vector"));
}

TEST(CsgLeniencyTest, MissingImportsMakeNothing) {
  // OpenSCAD's issue1196: minkowski() of a cube and extrusions of a DXF that is not there
  const Result r = Read("minkowski() {\n cube(size = 1);\n linear_extrude(height = 1) { import(file = \"gestalt-missing.dxf\"); }\n}\n");
  EXPECT_NEAR(r.solid.Volume(), 1.0, 1e-12);
  EXPECT_TRUE(r.Warned("t.csg:3:31: warning: import(): cannot open './gestalt-missing.dxf'"));
}

// A DXF entity: group code / value pairs.
std::string Dxf(const std::vector<std::pair<int, std::string>>& pairs) {
  std::string out;
  for (const auto& [code, value] : pairs) out += "  " + std::to_string(code) + "\n" + value + "\n";
  return out;
}

TEST(CsgLeniencyTest, DxfImport) {
  // Given a square of LINEs on layer "a" left open on one side, a circle on "a", and a block
  // of a triangle inserted twice (moved, rotated) on layer "b"
  std::string text = Dxf({{0, "SECTION"}, {2, "BLOCKS"}, {0, "BLOCK"}, {2, "tri"}, {0, "LINE"}, {10, "0"}, {20, "0"}, {11, "2"},
                          {21, "0"}, {0, "LINE"}, {10, "2"}, {20, "0"}, {11, "0"}, {21, "2"}, {0, "LINE"}, {10, "0"}, {20, "2"},
                          {11, "0"}, {21, "0"}, {0, "ENDBLK"}, {0, "ENDSEC"}, {0, "SECTION"}, {2, "ENTITIES"}});
  const double corners[4][2] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int i = 0; i < 3; ++i) {  // the side from (0, 10) back to (0, 0) is missing
    text += Dxf({{0, "LINE"}, {8, "a"}, {10, std::to_string(corners[i][0])}, {20, std::to_string(corners[i][1])},
                 {11, std::to_string(corners[i + 1][0])}, {21, std::to_string(corners[i + 1][1])}});
  }
  text += Dxf({{0, "CIRCLE"}, {8, "a"}, {10, "5"}, {20, "5"}, {40, "2"}});
  text += Dxf({{0, "INSERT"}, {8, "b"}, {2, "tri"}, {10, "20"}, {20, "0"}, {0, "INSERT"}, {8, "b"}, {2, "tri"}, {10, "30"},
               {20, "0"}, {50, "90"}, {0, "ENDSEC"}, {0, "EOF"}});
  const std::filesystem::path p = "gestalt_leniency.dxf";  // beside the .csg ("."): imports stay in its folder
  std::ofstream(p) << text;
  const std::string import = "linear_extrude(height = 1) { import(file = \"" + p.string() + "\", layer = \"";
  // the open square is closed; the circle (7 fragments of r = 2 at $fs = 2, $fa = 12) is a hole
  Result r = Read(import + "a\", $fn = 0, $fa = 12, $fs = 2); }");
  EXPECT_NEAR(r.solid.Volume(), 100.0 - 0.5 * 7 * 4 * std::sin(2 * 3.14159265358979323846 / 7), 1e-3);
  EXPECT_TRUE(r.Warned("1 open path(s) closed"));
  // two triangles of area 2 from the block
  EXPECT_NEAR(Read(import + "b\"); }").solid.Volume(), 4.0, 1e-6);
  std::filesystem::remove(p);
}

TEST(CsgLeniencyTest, PolyhedronFacesAreTriangulated) {
  // A concave hexagonal prism (OpenSCAD's polyhedron-concave test): base area 100 - 32
  const Result r = Read(
      "polyhedron(points = [[0, 0, 0], [2, 4, 0], [8, 4, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0], [0, 0, 5], [2, 4, 5], "
      "[8, 4, 5], [10, 0, 5], [10, 10, 5], [0, 10, 5]], faces = [[0, 1, 2, 3, 4, 5], [0, 6, 7], [0, 7, 1], [1, 7, 8], "
      "[1, 8, 2], [2, 8, 9], [2, 9, 3], [3, 9, 10], [3, 10, 4], [4, 10, 11], [4, 11, 5], [5, 11, 6], [5, 6, 0], "
      "[11, 10, 9, 8, 7, 6]], convexity = 2);");
  EXPECT_NEAR(r.solid.Volume(), 68.0 * 5, 1e-9);
  // repeated corners and a face without area are dropped
  const Result d = Read("polyhedron(" + std::string(kCubePoints) +
                        ", faces = [[0,1,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],[6,7,3,2],[7,4,0,3],[0,1,0]]);");
  EXPECT_NEAR(d.solid.Volume(), 8.0, 1e-12);
  EXPECT_TRUE(d.Warned("1 face(s) without area dropped"));
}

TEST(CsgLeniencyTest, Resize) {
  // auto: every axis scales as the largest given one
  EXPECT_NEAR(Read("resize(newsize = [20, 0, 0], auto = [1, 1, 1]) { cube(size = 2); }").solid.Volume(), 8000.0, 1e-9);
  EXPECT_NEAR(Read("resize(newsize = [10, 5, 0], auto = [0, 0, 0]) { cube(size = [2, 3, 4]); }").solid.Volume(), 200.0, 1e-9);
  EXPECT_NEAR(Read("resize(newsize = [0, 0, 8], auto = [true, false, false]) { cube(size = [1, 2, 4]); }").solid.Volume(), 2 * 2 * 8, 1e-9);
  // 2D, about the origin (not the box's corner): extent 2 -> 6, auto y
  EXPECT_NEAR(Read("linear_extrude(height = 1) { resize(newsize = [6, 0, 0], auto = [1, 1, 1]) { square(size = [2, 1]); } }").solid.Volume(),
              18.0, 1e-9);
}

}  // namespace
}  // namespace gestalt
