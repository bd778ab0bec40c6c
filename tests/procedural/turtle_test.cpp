// The 3D turtle: command conventions by hand, Koch curves' end points, a 3D plant's counts,
// bracket errors, tubes as valid prisms with the analytic volume and roundness bound.
#include "kernel/procedural/turtle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/procedural/lsystem.h"

namespace gestalt {
namespace {

Vec3 EndOf(const std::string& word, double angle = 90.0) {
  TurtleOptions o;
  o.angleDeg = angle;
  const TurtlePath p = InterpretTurtle(word, o);
  return p.segments.back().end;
}

TEST(Turtle, CommandsRotateAboutTheNamedAxesByTheRightHandRule) {
  // Start: H = +x, L = +y, U = +z; 90 degree turns are exact.
  EXPECT_EQ(EndOf("F"), Vec3(1, 0, 0));
  EXPECT_EQ(EndOf("+F"), Vec3(0, 1, 0));    // turn left: toward L
  EXPECT_EQ(EndOf("-F"), Vec3(0, -1, 0));
  EXPECT_EQ(EndOf("&F"), Vec3(0, 0, -1));   // pitch down: toward -U
  EXPECT_EQ(EndOf("^F"), Vec3(0, 0, 1));
  EXPECT_EQ(EndOf("|F"), Vec3(-1, 0, 0));
  EXPECT_EQ(EndOf("\\+F"), Vec3(0, 0, 1));  // roll left: L becomes U, then turn toward it
  EXPECT_EQ(EndOf("/+F"), Vec3(0, 0, -1));
  EXPECT_EQ(EndOf("fF"), Vec3(2, 0, 0));
  const Vec3 e = EndOf("+F", 30.0);
  EXPECT_NEAR(e.x(), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(e.y(), 0.5, 1e-15);
}

TEST(Turtle, ExplicitArgumentsSetTheStepAndTheAngle) {
  EXPECT_EQ(EndOf("F(2.5)"), Vec3(2.5, 0, 0));
  EXPECT_EQ(EndOf("+(90)F(3)", 25.0), Vec3(0, 3, 0));
  EXPECT_EQ(EndOf("f(4)&(-90)F"), Vec3(4, 0, 1));
  EXPECT_EQ(EndOf("F+(180)F(0.5)"), Vec3(0.5, 0, 0));
  EXPECT_EQ(EndOf("z(K)F"), Vec3(1, 0, 0));  // after a non-command, '(' is just a symbol
  const auto message = [](const char* word) {
    try {
      InterpretTurtle(word);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("FF(2").find("'(' at position 2 is never closed"), std::string::npos);
  EXPECT_NE(message("F+(x)F").find("argument 'x' at position 3 is not a finite number"), std::string::npos);
  EXPECT_NE(message("F(-1)").find("step at position 2 must be positive"), std::string::npos);
  EXPECT_NE(message("F()").find("argument ''"), std::string::npos);
}

TEST(Turtle, BranchesRestoreTheStateAndSplitPolylines) {
  TurtleOptions o;
  o.stepScale = 0.5;
  o.widthScale = 0.25;
  const TurtlePath p = InterpretTurtle("F[+F[-F]]F", o);
  ASSERT_EQ(p.segments.size(), 4u);
  EXPECT_EQ(p.segments[1].end, Vec3(1, 0.5, 0));
  EXPECT_EQ(p.segments[2].end, Vec3(1.25, 0.5, 0));
  EXPECT_EQ(p.segments[2].depth, 2);
  EXPECT_EQ(p.segments[2].width, 0.1 * 0.0625);
  EXPECT_EQ(p.segments[3].start, Vec3(1, 0, 0));
  EXPECT_EQ(p.segments[3].end, Vec3(2, 0, 0));
  ASSERT_EQ(p.polylines.size(), 4u);
  EXPECT_EQ(p.polylines[0], (std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}));
  EXPECT_EQ(p.polylines[3], (std::vector<Vec3>{{1, 0, 0}, {2, 0, 0}}));
  EXPECT_EQ(InterpretTurtle("FFfF").polylines.size(), 2u);
}

TEST(Turtle, KochCurveHas4PowNSegmentsAndEndsAt3PowN) {
  const LSystem koch("F", {{'F', "F+F--F+F"}});
  TurtleOptions o;
  o.angleDeg = 60.0;
  for (int n = 0; n <= 6; ++n) {
    const TurtlePath p = InterpretTurtle(koch.Derive(n), o);
    const double span = std::pow(3.0, n);
    EXPECT_EQ(p.segments.size(), std::size_t(std::lround(std::pow(4.0, n))));
    EXPECT_EQ(p.polylines.size(), 1u);
    // sin 60 is rounded: the end is exact up to rounding, a few ulps per segment.
    EXPECT_NEAR((p.segments.back().end - Vec3(span, 0, 0)).norm(), 0.0, 1e-14 * std::pow(4.0, n));
  }
  // The quadratic Koch curve turns by 90 degrees: its points are exact integers.
  const LSystem quad("F", {{'F', "F+F-F-F+F"}});
  const TurtlePath q = InterpretTurtle(quad.Derive(5));
  EXPECT_EQ(q.segments.size(), 3125u);
  EXPECT_EQ(q.segments.back().end, Vec3(243, 0, 0));
}

TEST(Turtle, ThreeDimensionalPlantCounts) {
  // Each F becomes five, two of them in branches pitched down and rolled: 5^n segments; the
  // main stem has 2^n depth-0 segments along the heading.
  const LSystem bush("F", {{'F', "F[&F][/&F][\\&F]F"}});
  TurtleOptions o;
  o.angleDeg = 30.0;
  o.heading = Vec3::UnitZ();
  o.up = Vec3::UnitX();
  o.stepScale = 0.5;
  for (int n = 1; n <= 4; ++n) {
    const TurtlePath p = InterpretTurtle(bush.Derive(n), o);
    EXPECT_EQ(p.segments.size(), std::size_t(std::lround(std::pow(5.0, n))));
    std::size_t stem = 0;
    BBox box;
    for (const TurtleSegment& s : p.segments) {
      stem += s.depth == 0;
      EXPECT_NEAR((s.end - s.start).norm(), std::ldexp(1.0, -s.depth), 1e-15);
      box.Add(s.end);
    }
    EXPECT_EQ(stem, std::size_t(1) << n);
    EXPECT_EQ(box.max.z(), double(1 << n));  // the stem's tip, exactly
    EXPECT_GT(box.Size().x(), 0.1);          // branches spread in x and y: a 3D plant
    EXPECT_GT(box.Size().y(), 0.1);
  }
}

TEST(Turtle, UnbalancedBracketsAndBadOptionsAreRefused) {
  try {
    InterpretTurtle("F[F]]F");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("']' at position 4 closes no '['"), std::string::npos) << e.what();
  }
  try {
    InterpretTurtle("F[[F]");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'[' at position 1 is never closed"), std::string::npos) << e.what();
  }
  TurtleOptions o;
  o.step = 0.0;
  EXPECT_THROW(InterpretTurtle("F", o), InvalidInput);
  o = {};
  o.up = o.heading;
  EXPECT_THROW(InterpretTurtle("F", o), InvalidInput);
}

TEST(Turtle, TubesAreClosedPrismsWithTheRoundnessBound) {
  TurtleOptions o;
  o.width = 0.2;
  o.step = 2.0;
  const TurtlePath one = InterpretTurtle("&F", o);
  const Tessellated t = TurtleTubes(one, Tolerance::Chordal(1e-3));
  // n: the smallest with 0.1 (1 - cos(pi / n)) <= 1e-3 is 23 (n = 22 sags 1.0179e-3).
  const int n = 23;
  EXPECT_EQ(t.mesh.TriangleCount(), std::size_t(4 * n - 4));
  EXPECT_DOUBLE_EQ(t.chordalError, 0.1 * (1 - std::cos(std::numbers::pi / n)));
  EXPECT_GT(0.1 * (1 - std::cos(std::numbers::pi / (n - 1))), 1e-3);
  EXPECT_DOUBLE_EQ(t.angleError, 2 * std::numbers::pi / n);
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
  EXPECT_NEAR(SignedVolume(t.mesh), 0.5 * n * 0.01 * std::sin(2 * std::numbers::pi / n) * 2.0, 1e-14);
  EXPECT_NEAR(t.mesh.Bounds().min.z(), -2.0, 1e-15);
  // A branching word: one prism per segment, each closed (the prisms overlap at the joints).
  const TurtlePath tree = InterpretTurtle("F[+F][-F]F", o);
  const Tessellated tubes = TurtleTubes(tree, Tolerance{1e-2, 0.3});
  const int m = 21;  // 2 pi / m <= 0.3 decides (the sag needs only 7)
  EXPECT_EQ(tubes.mesh.TriangleCount(), std::size_t(4 * (4 * m - 4)));
  EXPECT_LE(tubes.angleError, 0.3);
  EXPECT_TRUE(Validate(tubes.mesh, {.selfIntersections = false}).closed);
}

}  // namespace
}  // namespace gestalt
