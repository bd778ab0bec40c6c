#include "kernel/csg/fast/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "kernel/core/error.h"
#include "support/polygon_check.h"
#include "support/polygon_inputs.h"

namespace gestalt {
namespace {

using internal::TriangulateLoops;
using testing::CombinatorialViolation;
using namespace testing::polygons;

TEST(TriangulateLoops, ATriangleAndQuadsComeOutWithTheRightDiagonal) {
  // Given a triangle, a convex quad and a dart (reflex at vertex 2), in the xy-plane.
  const std::vector<Vec3> pos{{0, 0, 0}, {4, 0, 0}, {1, 1, 0}, {0, 4, 0}, {4, 4, 0}};
  const Vec3 z(0, 0, 1);
  // Then the triangle is itself, the dart is cut through its reflex vertex 2.
  EXPECT_EQ(TriangulateLoops(pos, Loops{{0, 1, 3}}, z, 0), (std::vector<Triangle>{{0, 1, 3}}));
  const Loops dart{{0, 1, 2, 3}};
  const auto d = TriangulateLoops(pos, dart, z, 0);
  ASSERT_EQ(CombinatorialViolation(dart, d, 2), "");
  EXPECT_GT(Areas(pos, d, z).min, 0.0);
  // The same dart seen from below (loop reversed, normal flipped): still positive.
  const Loops below{{3, 2, 1, 0}};
  const auto b = TriangulateLoops(pos, below, -z, 0);
  ASSERT_EQ(CombinatorialViolation(below, b, 2), "");
  EXPECT_GT(Areas(pos, b, -z).min, 0.0);
  // A square 0, 1, 4, 3: either diagonal, positive.
  const Loops square{{0, 1, 4, 3}};
  const auto s = TriangulateLoops(pos, square, z, 0);
  ASSERT_EQ(CombinatorialViolation(square, s, 2), "");
  EXPECT_DOUBLE_EQ(Areas(pos, s, z).sum, 16.0);
  EXPECT_GT(Areas(pos, s, z).min, 0.0);
}

TEST(TriangulateLoops, AQuadWithACollinearCornerIsFannedFromIt) {
  // Given a triangle 0, 2, 3 with vertex 1 on edge 0-2 (exactly, and 1e-14 off it).
  for (const double off : {0.0, 1e-14, -1e-14}) {
    const std::vector<Vec3> pos{{0, 0, 0}, {1, off, 0}, {2, 0, 0}, {1, 2, 0}};
    const Loops q{{0, 1, 2, 3}};
    const auto t = TriangulateLoops(pos, q, {0, 0, 1}, 1e-9);
    ASSERT_EQ(CombinatorialViolation(q, t, 2), "");
    // Then the diagonal is 1-3 (the sliver 0, 1, 2 is avoided), both triangles positive.
    for (const Triangle& tri : t) EXPECT_TRUE(tri[0] == 1 || tri[1] == 1 || tri[2] == 1);
    EXPECT_GT(Areas(pos, t, {0, 0, 1}).min, 0.5);
  }
}

TEST(TriangulateLoops, RandomStarsWithHolesInRandomPlanes) {
  // Given star-shaped outers of 3..60 vertices with 0..6 star-shaped holes, in random planes.
  std::mt19937_64 rng(11);
  for (int iter = 0; iter < 400; ++iter) {
    std::uniform_int_distribution<int> n(3, 60), h(0, 6);
    const int vertices = n(rng);
    const std::vector<Poly2> polys = StarWithHoles(rng, vertices, vertices >= 8 ? h(rng) : 0);
    CheckValid(polys, RandomPlane(rng), "star " + std::to_string(iter));
  }
}

TEST(TriangulateLoops, RandomSimplePolygonsWithHolesInRandomPlanes) {
  // Given random simple (not star-shaped) polygons of 5..40 vertices with 0..5 holes.
  std::mt19937_64 rng(12);
  for (int iter = 0; iter < 150; ++iter) {
    std::uniform_int_distribution<int> n(5, 40), h(0, 5);
    const std::vector<Poly2> polys = SimpleWithHoles(rng, n(rng), h(rng));
    CheckValid(polys, RandomPlane(rng), "simple " + std::to_string(iter));
  }
}

TEST(TriangulateLoops, ExactCollinearRunsMakeNoZeroAreaTriangle) {
  // Given a square with 9 collinear vertices on each side (integer coordinates) and a square
  // hole with collinear runs too.
  Poly2 outer, hole;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 10; ++i) {
      const Vec2 corners[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
      outer.push_back(corners[side] + (corners[(side + 1) % 4] - corners[side]) * (i / 10.0));
    }
  }
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 4; ++i) {
      const Vec2 corners[4] = {{3, 3}, {3, 7}, {7, 7}, {7, 3}};  // clockwise
      hole.push_back(corners[side] + (corners[(side + 1) % 4] - corners[side]) * (i / 4.0));
    }
  }
  CheckValid({outer}, Plane{}, "collinear square");
  CheckValid({outer, hole}, Plane{}, "collinear square with hole");
}

TEST(TriangulateLoops, RoundedCollinearRunsAreFannedNotSpanned) {
  // Given a triangle whose long edge is split by 20 points rounded onto a slanted line (so the
  // run bends by ~1e-16 either way), in a random plane.
  std::mt19937_64 rng(13);
  for (int iter = 0; iter < 50; ++iter) {
    const Plane pl = RandomPlane(rng);
    Poly2 p;
    const Vec2 a(0.1, 0.3), b(7.3, 2.9);
    for (int i = 0; i <= 20; ++i) p.push_back(a + (b - a) * (i / 20.0));
    p.push_back({3.0, 6.0});
    Input in;
    in.normal = pl.n;
    in.Add(p, pl);
    const auto tris = in.Run(1e-9);
    ASSERT_EQ(CombinatorialViolation(in.loops, tris, 20), "");
    // Then every triangle uses the apex (21): none spans part of the run.
    for (const Triangle& t : tris) EXPECT_TRUE(t[0] == 21 || t[1] == 21 || t[2] == 21);
    EXPECT_NEAR(Areas(in.positions, tris, pl.n).sum, static_cast<double>(Area(p)), 1e-11);
  }
}

TEST(TriangulateLoops, BadIndicesAndShortLoopsAreRefusedTwoVertexLoopsGiveNothing) {
  const std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const Vec3 z(0, 0, 1);
  EXPECT_THROW(TriangulateLoops(pos, Loops{{0, 1, 3}}, z, 0), InvalidInput);
  EXPECT_THROW(TriangulateLoops(pos, Loops{{0}}, z, 0), InvalidInput);
  EXPECT_THROW(TriangulateLoops(pos, Loops{{}}, z, 0), InvalidInput);
  EXPECT_THROW(TriangulateLoops(pos, Loops{{0, 1, 2}}, z, -1.0), InvalidInput);
  EXPECT_THROW(TriangulateLoops(pos, Loops{{0, 1, 2}}, Vec3(NAN, 0, 1), 0), InvalidInput);
  const std::vector<Vec3> inf{{0, 0, 0}, {INFINITY, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(TriangulateLoops(inf, Loops{{0, 1, 2}}, z, 0), InvalidInput);
  try {
    TriangulateLoops(pos, Loops{{0, 1, 2}, {2, 7, 1}}, z, 0);
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("loop 1 entry 1: vertex index 7"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(TriangulateLoops(pos, Loops{{0, 1}}, z, 0).empty());
  EXPECT_TRUE(TriangulateLoops(pos, Loops{{0, 0, 1, 1}}, z, 0).empty());
  // A zero normal projects onto xy.
  EXPECT_EQ(TriangulateLoops(pos, Loops{{0, 1, 2}}, Vec3(0, 0, 0), 0).size(), 1u);
}

TEST(TriangulateLoops, AHoleTouchingItsOuterAtASharedVertexIsJoinedThere) {
  // Given the square 0..3 (side 10) and a clockwise triangle hole 0, 4, 5 through its corner 0,
  // and a second hole 6, 7, 1... touching corner 1 (clockwise), sharing indices.
  const std::vector<Vec3> pos =
      Flat({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 5}, {5, 3}, {7, 3}, {9, 5}});
  const Loops loops{{0, 1, 2, 3}, {0, 4, 5}, {1, 6, 7}};
  const auto t = TriangulateLoops(pos, loops, {0, 0, 1}, 1e-9);
  // Then no bridge is added: 4 + 3 + 3 vertices, 8 triangles, all positive, area 100 - 8 - 6.
  ASSERT_EQ(CombinatorialViolation(loops, t, 8), "");
  const AreaStats s = Areas(pos, t, {0, 0, 1});
  EXPECT_GT(s.min, 0.0);
  EXPECT_NEAR(s.sum, 86.0, 1e-12);
  // The same touching hole written inside the outer loop (a loop passing corner 0 twice).
  const Loops pinched{{0, 1, 2, 3, 0, 4, 5}};
  const auto u = TriangulateLoops(pos, pinched, {0, 0, 1}, 1e-9);
  ASSERT_EQ(CombinatorialViolation(pinched, u, 5), "");
  EXPECT_GT(Areas(pos, u, {0, 0, 1}).min, 0.0);
  EXPECT_NEAR(Areas(pos, u, {0, 0, 1}).sum, 92.0, 1e-12);
}

TEST(TriangulateLoops, AHoleTouchingItsOuterAtACoincidentPositionIsBridged) {
  // Given the hole's corner 6 at the outer's corner 0, a distinct index (rounded intersection
  // points that met).
  const std::vector<Vec3> pos = Flat({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 5}, {5, 3}, {0, 0}});
  const Loops loops{{0, 1, 2, 3}, {6, 4, 5}};
  const auto t = TriangulateLoops(pos, loops, {0, 0, 1}, 1e-9);
  // Then a bridge joins them: 4 + 3 + 2 - 2 triangles, none inverted, area 92.
  ASSERT_EQ(CombinatorialViolation(loops, t, 7), "");
  const AreaStats s = Areas(pos, t, {0, 0, 1});
  EXPECT_GE(s.min, 0.0);
  EXPECT_NEAR(s.sum, 92.0, 1e-12);
}

TEST(TriangulateLoops, OutersSharingAVertexIndexAndFigureEights) {
  // Given two triangles and two quads meeting in vertex 0, as separate loops and as one loop.
  const std::vector<Vec3> pos = Flat({{0, 0}, {2, -1}, {2, 1}, {-2, 1}, {-2, -1}, {1, 3}, {-1, 3}});
  const Vec3 z(0, 0, 1);
  for (const Loops& loops : {Loops{{0, 1, 2}, {0, 3, 4}}, Loops{{0, 1, 2, 0, 3, 4}},
                             Loops{{0, 1, 2, 5}, {0, 6, 3, 4}}, Loops{{0, 1, 2, 5, 0, 6, 3, 4}}}) {
    long v = 0;
    for (const auto& l : loops) v += static_cast<long>(l.size());
    const auto t = TriangulateLoops(pos, loops, z, 1e-9);
    // Then each lobe is triangulated alone: V - 4 triangles, all positive.
    ASSERT_EQ(CombinatorialViolation(loops, t, v - 4), "");
    EXPECT_GT(Areas(pos, t, z).min, 0.0);
  }
}

TEST(TriangulateLoops, ZeroAreaLoopsStayCombinatoriallyValid) {
  const Vec3 z(0, 0, 1);
  // Given a path 0..3 and its way back through coincident copies 4, 5 (distinct indices).
  const std::vector<Vec3> pos = Flat({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {2, 0}, {1, 0}});
  const Loops sliver{{0, 1, 2, 3, 4, 5}};
  const auto t = TriangulateLoops(pos, sliver, z, 1e-9);
  ASSERT_EQ(CombinatorialViolation(sliver, t, 4), "");
  for (const Triangle& tri : t) EXPECT_EQ(SignedArea(pos, tri, z), 0.0);
  // The same path back through the same indices: spikes, whose edges cancel.
  const Loops spikes{{0, 1, 2, 3, 2, 1}};
  EXPECT_EQ(CombinatorialViolation(spikes, TriangulateLoops(pos, spikes, z, 1e-9), 0), "");
  // A sliver 1e-13 wide with a collinear run, beside a square, in one call.
  const std::vector<Vec3> mixed = Flat({{0, 0},
                                        {1, 1e-13},
                                        {2, 0},
                                        {3, -1e-13},
                                        {2, 2e-13},
                                        {1, -1e-13},
                                        {5, 0},
                                        {6, 0},
                                        {6, 1},
                                        {5, 1}});
  const Loops both{{0, 1, 2, 3, 4, 5}, {6, 7, 8, 9}};
  const auto u = TriangulateLoops(mixed, both, z, 1e-9);
  ASSERT_EQ(CombinatorialViolation(both, u, 6), "");
  EXPECT_NEAR(Areas(mixed, u, z).sum, 1.0, 1e-12);
  EXPECT_LT(Areas(mixed, u, z).invertedHeight, 1e-12);
}

TEST(TriangulateLoops, ALoopCrossingItselfBy1em15InvertsOnlyThatMuch) {
  // Given a square whose notch from the top reaches 1e-15 below the bottom edge.
  const double depth = 1e-15;
  const std::vector<Vec3> pos =
      Flat({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, -depth}, {4, 10}, {0, 10}});
  const Loops loops{{0, 1, 2, 3, 4, 5, 6}};
  const auto t = TriangulateLoops(pos, loops, {0, 0, 1}, 1e-9);
  ASSERT_EQ(CombinatorialViolation(loops, t, 5), "");
  // Then the area is the loop's (100 - 10 + the crossing's 2 * 1e-15 * 0.05 / 2) and inverted
  // triangles are at most a few depths thick.
  const AreaStats s = Areas(pos, t, {0, 0, 1});
  EXPECT_NEAR(s.sum, 90.0, 1e-12);
  EXPECT_LE(s.invertedHeight, 4 * depth);
}

TEST(TriangulateLoops, ThreadsGiveTheSerialResults) {
  // Given 64 random inputs (stars with holes, 8 to 300 vertices) triangulated serially, when 4
  // threads triangulate them again interleaved (each with its own buffers), then every result
  // is the serial one.
  std::mt19937_64 rng(21);
  std::vector<Input> inputs(64);
  std::vector<std::vector<Triangle>> serial;
  for (Input& in : inputs) {
    const Plane pl = RandomPlane(rng);
    in.normal = pl.n;
    for (const Poly2& p : StarWithHoles(rng, std::uniform_int_distribution<int>(8, 300)(rng), 4)) {
      in.Add(p, pl);
    }
    serial.push_back(in.Run());
  }
  std::vector<std::vector<std::vector<Triangle>>> parallel(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 3; ++round) {
        for (std::size_t i = t; i < inputs.size(); i += 2) parallel[t].push_back(inputs[i].Run());
      }
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    std::size_t k = 0;
    for (int round = 0; round < 3; ++round) {
      for (std::size_t i = t; i < inputs.size(); i += 2) EXPECT_EQ(parallel[t][k++], serial[i]);
    }
  }
}

TEST(TriangulateLoops, NestedOuterInHoleInOuter) {
  // Given squares of side 20 (outer), 16 (hole), 12 (outer), 8 (hole), all centred, listed
  // innermost first, in a random plane.
  std::mt19937_64 rng(14);
  const Plane pl = RandomPlane(rng);
  Input in;
  in.normal = pl.n;
  for (const double h : {4.0, 6.0, 8.0, 10.0}) {
    Poly2 sq{{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    if (h == 4.0 || h == 8.0) sq = Reversed(sq);
    in.Add(sq, pl);
  }
  const auto t = in.Run();
  // Then two annuli of 8 triangles each, area 400 - 256 + 144 - 64.
  ASSERT_EQ(CombinatorialViolation(in.loops, t, 16), "");
  const AreaStats s = Areas(in.positions, t, in.normal);
  EXPECT_GT(s.min, 0.0);
  EXPECT_NEAR(s.sum, 224.0, 1e-10);
}

TEST(TriangulateLoops, TenThousandVertexLoopsWithHoles) {
  // Given a 10^4-vertex star with 20 holes, and a square with a 10^4-gon hole (a face cut by
  // a fine cylinder: every hole vertex reflex), in random planes.
  std::mt19937_64 rng(15);
  const auto t0 = std::chrono::steady_clock::now();
  CheckValid(StarWithHoles(rng, 10000, 20), RandomPlane(rng), "star 1e4");
  Poly2 circle;
  for (int i = 0; i < 10000; ++i) {
    const double t = -2 * std::numbers::pi * i / 10000;
    circle.push_back({3 * std::cos(t), 3 * std::sin(t)});
  }
  CheckValid({{{-4, -4}, {4, -4}, {4, 4}, {-4, 4}}, circle}, RandomPlane(rng), "cylinder 1e4");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("two 1e4-vertex cases, triangulated and checked: %.3f s\n", seconds);
}

}  // namespace
}  // namespace gestalt
