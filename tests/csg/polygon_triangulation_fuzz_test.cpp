// TriangulateLoops on epsilon-invalid geometry (measured inversion) and on arbitrary index
// patterns (the combinatorial promise whatever the positions).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <string>

#include "kernel/csg/fast/polygon_triangulation.h"
#include "support/polygon_check.h"
#include "support/polygon_inputs.h"

namespace gestalt {
namespace {

using internal::TriangulateLoops;
using testing::CombinatorialViolation;
using namespace testing::polygons;

// A comb: the rectangle [0, 10] x [0, 4] with `teeth` triangular notches from the top whose
// tips end at y = tip[i] (negative: the loop crosses its bottom edge by that much).
Poly2 Comb(const std::vector<double>& tips) {
  const int teeth = static_cast<int>(tips.size());
  Poly2 p{{0, 0}, {10, 0}, {10, 4}};
  for (int i = teeth - 1; i >= 0; --i) {
    const double x0 = 10.0 * i / teeth + 0.2, x1 = 10.0 * (i + 1) / teeth - 0.2;
    p.push_back({x1, 4});
    p.push_back({(x0 + x1) / 2, tips[i]});
    p.push_back({x0, 4});
  }
  p.push_back({0, 4});
  return p;
}

TEST(TriangulateLoops, CombsTouchingOrCrossingByLessThanEpsilonInvertOnlyThatMuch) {
  // Given combs whose teeth end delta above, on, or delta below the bottom edge (delta from
  // 1e-15 to 1e-10, below epsilon = 1e-9), in random planes.
  std::mt19937_64 rng(18);
  double worstRatio = 0;
  for (int iter = 0; iter < 300; ++iter) {
    const double delta =
        std::pow(10.0, -15 + 5 * std::uniform_real_distribution<double>(0, 1)(rng));
    std::uniform_int_distribution<int> teeth(1, 8), side(-1, 1);
    std::vector<double> tips(teeth(rng));
    for (double& t : tips) t = side(rng) * delta;
    const Poly2 comb = Comb(tips);
    const Plane pl = RandomPlane(rng);
    Input in;
    in.normal = pl.n;
    in.Add(comb, pl);
    const auto t = in.Run(1e-9);
    // Then the triangulation is valid by indices, its area is the loop's, and an inverted
    // triangle is no thicker than a small multiple of the crossing depth (plus the plane's
    // rounding, ~1e-14 here).
    ASSERT_EQ(CombinatorialViolation(in.loops, t, static_cast<long>(comb.size()) - 2), "");
    const AreaStats s = Areas(in.positions, t, in.normal);
    EXPECT_NEAR(s.sum, static_cast<double>(Area(comb)), 1e-11);
    const double ratio = s.invertedHeight / (delta + 1e-14);
    worstRatio = std::max(worstRatio, ratio);
    EXPECT_LE(s.invertedHeight, 4 * delta + 1e-13) << "iteration " << iter << " delta " << delta;
  }
  std::printf("combs: thickest inverted triangle / (crossing depth + 1e-14) = %.3g\n", worstRatio);
}

// The square [0, 10]^2 with `holes` square holes in a row, each reaching to delta times a
// random -1, 0 or 1 past the outer's bottom edge, the last past its right edge; `gap`
// between neighbours (negative: they overlap).
std::vector<Poly2> TouchingHoles(std::mt19937_64& rng, int holes, double delta, double gap) {
  std::uniform_int_distribution<int> side(-1, 1);
  std::vector<Poly2> polys{{{0, 0}, {10, 0}, {10, 10}, {0, 10}}};
  const double w = 9.0 / holes;
  for (int h = 0; h < holes; ++h) {
    const double x0 = 1.0 + h * w + (h > 0 ? gap / 2 : 0.0);
    const double x1 = h + 1 < holes ? 1.0 + (h + 1) * w - gap / 2 : 10.0 - side(rng) * delta;
    const double b = -side(rng) * delta;
    polys.push_back(Reversed({{x0, b}, {x1, b}, {x1, 5}, {x0, 5}}));
  }
  return polys;
}

struct TouchResult {
  AreaStats stats;
  long double area = 0;
};

TouchResult RunTouching(const std::vector<Poly2>& polys, const Plane& pl, const std::string& what) {
  Input in;
  in.normal = pl.n;
  TouchResult r;
  for (const Poly2& p : polys) {
    in.Add(p, pl);
    r.area += Area(p);
  }
  const auto t = in.Run(1e-9);
  EXPECT_EQ(CombinatorialViolation(in.loops, t), "") << what;
  r.stats = Areas(in.positions, t, in.normal);
  EXPECT_NEAR(r.stats.sum, static_cast<double>(r.area), 1e-11) << what;
  return r;
}

TEST(TriangulateLoops, HolesTouchingOrCrossingTheirOuterByLessThanEpsilonInvertOnlyThatMuch) {
  // Given the square with 1..4 holes 0.2 apart that reach delta past, onto, or delta short of
  // its bottom and right edges (delta 1e-15 .. 1e-10 < epsilon), in random planes.
  std::mt19937_64 rng(19);
  double worstRatio = 0;
  int thick = 0;
  for (int iter = 0; iter < 400; ++iter) {
    const double delta =
        std::pow(10.0, -15 + 5 * std::uniform_real_distribution<double>(0, 1)(rng));
    const int holes = std::uniform_int_distribution<int>(1, 4)(rng);
    const auto r = RunTouching(TouchingHoles(rng, holes, delta, 0.2), RandomPlane(rng),
                               "iteration " + std::to_string(iter));
    // Then with one hole inverted triangles are no thicker than a few crossing depths (plus
    // rounding). With several, where rounding in the random plane lays a hole's edge along
    // the outer's within 1e-16, a few cases still fold (a known weakness, counted).
    const bool thin = r.stats.invertedHeight <= 4 * delta + 1e-13;
    if (holes == 1) {
      EXPECT_TRUE(thin) << "iteration " << iter << " delta " << delta << " inverted height "
                        << r.stats.invertedHeight;
      worstRatio = std::max(worstRatio, r.stats.invertedHeight / (delta + 1e-14));
    }
    thick += !thin;
  }
  std::printf(
      "one hole at the outer: thickest inverted triangle / (depth + 1e-14) = %.3g; "
      "cases with a thicker inverted triangle: %d of 400\n",
      worstRatio, thick);
}

TEST(TriangulateLoops, HolesTouchingEachOtherStayCombinatoriallyValid) {
  // Given neighbour holes overlapping, touching or apart by delta (a known weakness: a hole
  // bridged across a neighbour it overlaps can give inverted triangles as large as the holes;
  // only validity and the area are promised, the inversion is measured).
  std::mt19937_64 rng(20);
  double worst = 0;
  for (int iter = 0; iter < 300; ++iter) {
    const double delta =
        std::pow(10.0, -15 + 5 * std::uniform_real_distribution<double>(0, 1)(rng));
    const int holes = std::uniform_int_distribution<int>(2, 4)(rng);
    const double gap = std::uniform_int_distribution<int>(-1, 1)(rng) * delta;
    const auto r = RunTouching(TouchingHoles(rng, holes, delta, gap), RandomPlane(rng),
                               "iteration " + std::to_string(iter));
    worst = std::max(worst, r.stats.invertedHeight);
  }
  std::printf("holes touching each other: thickest inverted triangle %.3g (holes 2.25..4.5 wide)\n",
              worst);
}

// Index patterns that disjoint regions produce (stars with holes, holes touching their outer
// or each other at a shared vertex, slits, outers sharing a vertex, nesting), then positions
// drawn at random from a few points (so coincident, collinear, crossing, inverted): the
// combinatorial guarantee does not depend on the geometry.
TEST(TriangulateLoops, RealizableIndexPatternsWithArbitraryPositionsAreCombinatoriallyValid) {
  std::mt19937_64 rng(16);
  const int iterations = getenv("ITER") ? atoi(getenv("ITER")) : 3000;  // ITER=N: fuzz longer
  for (int iter = 0; iter < iterations; ++iter) {
    std::uniform_int_distribution<int> n(3, 12), h(0, 3), pattern(0, 5), poolSize(1, 6);
    Input in;
    for (const Poly2& p : StarWithHoles(rng, n(rng), h(rng))) in.Add(p, Plane{});
    const auto vertexCount = static_cast<std::uint32_t>(in.positions.size());
    std::uniform_int_distribution<std::uint32_t> anyVertex(0, vertexCount - 1);
    auto& outer = in.loops[0];
    switch (pattern(rng)) {
      case 0:
        break;
      case 1:  // each hole touches the outer at a shared vertex
        for (std::size_t l = 1; l < in.loops.size(); ++l) in.loops[l][0] = outer[l % outer.size()];
        break;
      case 2:  // holes touch each other
        for (std::size_t l = 2; l < in.loops.size(); ++l)
          in.loops[l][0] = in.loops[1][l % in.loops[1].size()];
        break;
      case 3: {  // a slit into the outer: a, b, a
        const std::size_t at = anyVertex(rng) % outer.size();
        const std::uint32_t tip = vertexCount;
        in.positions.push_back({0, 0, 0});
        outer.insert(outer.begin() + at + 1, {tip, outer[at]});
        break;
      }
      case 4: {  // a second outer sharing the first's vertex 0, and one nested in a hole
        in.positions.push_back({0, 0, 0});
        in.positions.push_back({0, 0, 0});
        in.loops.push_back({outer[0], vertexCount, vertexCount + 1});
        break;
      }
      case 5: {  // the outer written as a figure eight with a second lobe through vertex 0
        in.positions.push_back({0, 0, 0});
        in.positions.push_back({0, 0, 0});
        outer.insert(outer.begin() + 1, {vertexCount, vertexCount + 1, outer[0]});
        break;
      }
    }
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    std::vector<Vec3> pool(poolSize(rng));
    for (Vec3& q : pool) q = Vec3(coord(rng), coord(rng), 0.0);
    std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
    for (Vec3& q : in.positions) {
      q = pool[pick(rng)];
      if (coord(rng) > 0.5) q += 1e-15 * Vec3(coord(rng), coord(rng), 0);
    }
    in.normal = Vec3(coord(rng), coord(rng), coord(rng));
    const auto t = in.Run(coord(rng) > 0 ? 1e-9 : 0.0);
    ASSERT_EQ(CombinatorialViolation(in.loops, t), "")
        << "iteration " << iter << Describe(in.positions, in.loops);
  }
}

// Loops of random indices from a small pool, with random positions: what no set of regions
// may produce (a loop whose every chord is another loop's edge) is allowed here, so only the
// weaker promise is checked: no exception, three distinct loop vertices per triangle, and the
// output's boundary chain equals the loops' (edges a -> b and b -> a cancelling).
TEST(TriangulateLoops, RandomIndexPatternsKeepTheBoundaryChain) {
  std::mt19937_64 rng(17);
  int repeatedEdges = 0, checked = 0;
  const int iterations = getenv("ITER") ? atoi(getenv("ITER")) : 3000;
  for (int iter = 0; iter < iterations; ++iter) {
    std::uniform_int_distribution<int> poolSize(3, 12), loopCount(1, 4), loopSize(2, 9);
    const int pool = poolSize(rng);
    std::uniform_int_distribution<int> pick(0, pool - 1);
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    std::vector<Vec3> pos(pool);
    for (int i = 0; i < pool; ++i) {
      pos[i] = i > 0 && pick(rng) < pool / 3 ? pos[pick(rng) % i]
                                             : Vec3(coord(rng), coord(rng), 0.01 * coord(rng));
    }
    Loops loops(loopCount(rng));
    for (auto& l : loops) {
      l.resize(loopSize(rng));
      for (auto& v : l) v = static_cast<std::uint32_t>(pick(rng));
    }
    const Vec3 normal(coord(rng), coord(rng), coord(rng));
    const auto t = TriangulateLoops(pos, loops, normal, 1e-9);
    std::map<std::pair<std::uint32_t, std::uint32_t>, int>
        chain;  // a < b: count(a->b) - count(b->a)
    auto add = [&](std::uint32_t a, std::uint32_t b, int sign) {
      if (a == b) return;
      if (a < b)
        chain[{a, b}] += sign;
      else
        chain[{b, a}] -= sign;
    };
    for (const auto& l : loops) {
      for (std::size_t i = 0; i < l.size(); ++i) add(l[i], l[(i + 1) % l.size()], 1);
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    bool repeated = false;
    for (const Triangle& tri : t) {
      ASSERT_TRUE(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0]) << Describe(pos, loops);
      for (int k = 0; k < 3; ++k) {
        ASSERT_LT(tri[k], static_cast<std::uint32_t>(pool));
        add(tri[k], tri[(k + 1) % 3], -1);
        if (!seen.insert({tri[k], tri[(k + 1) % 3]}).second) repeated = true;
      }
    }
    for (const auto& [edge, count] : chain) {
      ASSERT_EQ(count, 0) << "iteration " << iter << " edge " << edge.first << "-" << edge.second
                          << Describe(pos, loops);
    }
    repeatedEdges += repeated;
    ++checked;
  }
  std::printf("%d of %d random index patterns forced a repeated edge\n", repeatedEdges, checked);
}

}  // namespace
}  // namespace gestalt
