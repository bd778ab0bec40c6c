#include "kernel/csg/fast/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "kernel/core/error.h"
#include "support/polygon_check.h"

namespace gestalt {
namespace {

using internal::TriangulateLoops;
using testing::CombinatorialViolation;
using Loops = std::vector<std::vector<std::uint32_t>>;
using Poly2 = std::vector<Vec2>;

// A plane through `origin` with unit normal `n` and an orthonormal frame (u, v), u x v = n.
struct Plane {
  Vec3 origin{0, 0, 0}, u{1, 0, 0}, v{0, 1, 0}, n{0, 0, 1};
  Vec3 At(const Vec2& p) const { return origin + p.x() * u + p.y() * v; }
};

Plane RandomPlane(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> o(-100.0, 100.0);
  Plane pl;
  pl.n = Vec3(g(rng), g(rng), g(rng)).normalized();
  pl.u = pl.n.unitOrthogonal();
  pl.v = pl.n.cross(pl.u);
  pl.origin = Vec3(o(rng), o(rng), o(rng));
  return pl;
}

// Shoelace area of a 2D polygon, in long double (the reference area).
long double Area(const Poly2& p) {
  long double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& b = p[i];
    const Vec2& c = p[(i + 1) % p.size()];
    a += static_cast<long double>(b.x()) * c.y() - static_cast<long double>(b.y()) * c.x();
  }
  return a / 2;
}

// The loops' geometry in 3D: positions and index loops, each polygon one loop.
struct Input {
  std::vector<Vec3> positions;
  Loops loops;
  Vec3 normal{0, 0, 1};
  void Add(const Poly2& poly, const Plane& pl) {
    std::vector<std::uint32_t> loop;
    for (const Vec2& p : poly) {
      loop.push_back(static_cast<std::uint32_t>(positions.size()));
      positions.push_back(pl.At(p));
    }
    loops.push_back(loop);
  }
  std::vector<Triangle> Run(double epsilon = 1e-9) const {
    return TriangulateLoops(positions, loops, normal, epsilon);
  }
};

std::string Describe(const std::vector<Vec3>& pos, const Loops& loops) {
  std::ostringstream o;
  o.precision(17);
  o << std::scientific;
  for (std::size_t i = 0; i < pos.size(); ++i) o << "\n  p" << i << " " << pos[i].transpose();
  for (const auto& l : loops) {
    o << "\n  loop";
    for (const auto v : l) o << " " << v;
  }
  return o.str();
}

// Signed area of triangle t seen from unit normal n.
double SignedArea(const std::vector<Vec3>& pos, const Triangle& t, const Vec3& n) {
  return 0.5 * (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]).dot(n);
}

struct AreaStats {
  double sum = 0, min = INFINITY, invertedArea = 0, invertedHeight = 0;
  int inverted = 0;
};

AreaStats Areas(const std::vector<Vec3>& pos, const std::vector<Triangle>& tris, const Vec3& n) {
  AreaStats s;
  for (const Triangle& t : tris) {
    const double a = SignedArea(pos, t, n);
    s.sum += a;
    s.min = std::min(s.min, a);
    if (a <= 0) {
      ++s.inverted;
      s.invertedArea += -a;
      const double longest = std::max({(pos[t[1]] - pos[t[0]]).norm(), (pos[t[2]] - pos[t[1]]).norm(),
                                       (pos[t[0]] - pos[t[2]]).norm()});
      if (longest > 0) s.invertedHeight = std::max(s.invertedHeight, -2 * a / longest);
    }
  }
  return s;
}

Poly2 Reversed(Poly2 p) {
  std::reverse(p.begin(), p.end());
  return p;
}

// Star-shaped polygon around `c`: one vertex per angular slot (jittered), radius in
// [0.5, 1] * r, counter-clockwise.
Poly2 Star(std::mt19937_64& rng, int n, const Vec2& c, double r) {
  std::uniform_real_distribution<double> jitter(0.0, 0.8), radius(0.5, 1.0);
  Poly2 p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * (i + jitter(rng)) / n;
    const double rr = r * radius(rng);
    p.push_back(c + rr * Vec2(std::cos(t), std::sin(t)));
  }
  return p;
}

// Distance from c to the nearest edge of p (for a polygon star-shaped around c: the radius of
// the largest disc around c inside it).
double InnerRadius(const Poly2& p, const Vec2& c) {
  double best = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - c).norm());
  }
  return best;
}

// A star-shaped outer around the origin with up to `holes` disjoint star-shaped holes.
std::vector<Poly2> StarWithHoles(std::mt19937_64& rng, int n, int holes) {
  std::vector<Poly2> polys{Star(rng, n, {0, 0}, 10.0)};
  const double rin = InnerRadius(polys[0], {0, 0});
  std::uniform_real_distribution<double> pos(-rin, rin), size(0.05, 0.3), count(3, 12);
  std::vector<std::pair<Vec2, double>> discs;
  for (int tries = 0; tries < 200 && static_cast<int>(discs.size()) < holes; ++tries) {
    const Vec2 c(pos(rng), pos(rng));
    const double r = size(rng) * rin;
    if (c.norm() + r > 0.95 * rin) continue;
    bool free = true;
    for (const auto& [dc, dr] : discs) free = free && (c - dc).norm() > 1.05 * (r + dr);
    if (!free) continue;
    discs.push_back({c, r});
    polys.push_back(Reversed(Star(rng, static_cast<int>(count(rng)), c, r)));
  }
  return polys;
}

// Independent orientation with a margin: +1 / -1 when clearly turning, 0 when too close to
// call (the generators reject such configurations).
int ClearOrient(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  return d > 1e-9 ? 1 : d < -1e-9 ? -1 : 0;
}

bool SegmentsClear(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = ClearOrient(a, b, c), o2 = ClearOrient(a, b, d);
  const int o3 = ClearOrient(c, d, a), o4 = ClearOrient(c, d, b);
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return false;
  return !(o1 != o2 && o3 != o4);
}

// A random simple polygon: random points in [0, 10]^2 untangled by 2-opt moves (each move
// shortens the tour, so it ends), counter-clockwise. Empty when the points are too degenerate.
Poly2 RandomSimple(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.0, 10.0);
  Poly2 p(n);
  for (Vec2& q : p) q = Vec2(u(rng), u(rng));
  for (int pass = 0; pass < 10000; ++pass) {
    bool changed = false;
    for (int i = 0; i < n && !changed; ++i) {
      for (int j = i + 2; j < n && !changed; ++j) {
        if (i == 0 && j == n - 1) continue;
        const Vec2 &a = p[i], &b = p[i + 1], &c = p[j], &d = p[(j + 1) % n];
        const int o1 = ClearOrient(a, b, c), o2 = ClearOrient(a, b, d);
        const int o3 = ClearOrient(c, d, a), o4 = ClearOrient(c, d, b);
        if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return {};
        if (o1 != o2 && o3 != o4) {
          std::reverse(p.begin() + i + 1, p.begin() + j + 1);
          changed = true;
        }
      }
    }
    if (!changed) break;
  }
  for (int i = 0; i < n; ++i) {  // every vertex clear of every other edge
    for (int j = 0; j < n; ++j) {
      if (j == i || (j + 1) % n == i) continue;
      const Vec2 a = p[j], b = p[(j + 1) % n];
      const double t = std::clamp((p[i] - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      if ((a + t * (b - a) - p[i]).norm() < 1e-3) return {};
    }
  }
  if (Area(p) < 0) std::reverse(p.begin(), p.end());
  return p;
}

bool InsideClear(const Poly2& poly, const Vec2& q) {  // crossing parity, q off the edges
  bool in = false;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      in = !in;
    }
  }
  return in;
}

// A random simple outer with up to `holes` random triangle or quadrilateral holes inside it,
// clear of its edges and of each other.
std::vector<Poly2> SimpleWithHoles(std::mt19937_64& rng, int n, int holes) {
  std::vector<Poly2> polys;
  while (polys.empty()) {
    Poly2 outer = RandomSimple(rng, n);
    if (!outer.empty()) polys.push_back(outer);
  }
  std::uniform_real_distribution<double> u(0.0, 10.0), s(0.1, 0.8), ang(0.0, 2 * std::numbers::pi);
  std::uniform_int_distribution<int> sides(3, 4);
  for (int tries = 0; tries < 300 && static_cast<int>(polys.size()) <= holes; ++tries) {
    const Vec2 c(u(rng), u(rng));
    const double r = s(rng), a0 = ang(rng);
    const int k = sides(rng);
    Poly2 h;
    for (int i = 0; i < k; ++i) {
      const double t = a0 - 2 * std::numbers::pi * i / k;  // clockwise
      h.push_back(c + r * Vec2(std::cos(t), std::sin(t)));
    }
    bool ok = true;
    for (const Vec2& q : h) ok = ok && InsideClear(polys[0], q);
    for (const Poly2& other : polys) {
      for (std::size_t i = 0; ok && i < h.size(); ++i) {
        for (std::size_t j = 0; ok && j < other.size(); ++j) {
          ok = SegmentsClear(h[i], h[(i + 1) % h.size()], other[j], other[(j + 1) % other.size()]);
        }
      }
      if (&other != &polys[0]) ok = ok && !InsideClear(other, h[0]) && !InsideClear(h, other[0]);
    }
    if (ok) polys.push_back(h);
  }
  return polys;
}

long ExpectedTriangles(const std::vector<Poly2>& outerThenHoles) {
  long v = 0;
  for (const Poly2& p : outerThenHoles) v += static_cast<long>(p.size());
  return v + 2 * static_cast<long>(outerThenHoles.size() - 1) - 2;
}

// Runs one valid input in a random plane and checks every guarantee for valid input.
void CheckValid(const std::vector<Poly2>& polys, const Plane& pl, const std::string& what) {
  Input in;
  in.normal = pl.n;
  long double area = 0;
  for (const Poly2& p : polys) {
    in.Add(p, pl);
    area += Area(p);
  }
  const std::vector<Triangle> tris = in.Run();
  ASSERT_EQ(CombinatorialViolation(in.loops, tris, ExpectedTriangles(polys)), "") << what;
  const AreaStats s = Areas(in.positions, tris, in.normal);
  EXPECT_GT(s.min, 0.0) << what << ": " << s.inverted << " inverted";
  EXPECT_NEAR(s.sum, static_cast<double>(area), 1e-11 * static_cast<double>(area)) << what;
}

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


// Positions in the xy-plane from 2D points.
std::vector<Vec3> Flat(const Poly2& pts) {
  std::vector<Vec3> pos;
  for (const Vec2& p : pts) pos.push_back({p.x(), p.y(), 0.0});
  return pos;
}

TEST(TriangulateLoops, AHoleTouchingItsOuterAtASharedVertexIsJoinedThere) {
  // Given the square 0..3 (side 10) and a clockwise triangle hole 0, 4, 5 through its corner 0,
  // and a second hole 6, 7, 1... touching corner 1 (clockwise), sharing indices.
  const std::vector<Vec3> pos = Flat({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {3, 5}, {5, 3}, {7, 3}, {9, 5}});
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
  const std::vector<Vec3> mixed = Flat({{0, 0}, {1, 1e-13}, {2, 0}, {3, -1e-13}, {2, 2e-13},
                                         {1, -1e-13}, {5, 0}, {6, 0}, {6, 1}, {5, 1}});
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
    const double delta = std::pow(10.0, -15 + 5 * std::uniform_real_distribution<double>(0, 1)(rng));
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
    const double delta = std::pow(10.0, -15 + 5 * std::uniform_real_distribution<double>(0, 1)(rng));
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
  std::printf("one hole at the outer: thickest inverted triangle / (depth + 1e-14) = %.3g; "
              "cases with a thicker inverted triangle: %d of 400\n", worstRatio, thick);
}

TEST(TriangulateLoops, HolesTouchingEachOtherStayCombinatoriallyValid) {
  // Given neighbour holes overlapping, touching or apart by delta (a known weakness: a hole
  // bridged across a neighbour it overlaps can give inverted triangles as large as the holes;
  // only validity and the area are promised, the inversion is measured).
  std::mt19937_64 rng(20);
  double worst = 0;
  for (int iter = 0; iter < 300; ++iter) {
    const double delta = std::pow(10.0, -15 + 5 * std::uniform_real_distribution<double>(0, 1)(rng));
    const int holes = std::uniform_int_distribution<int>(2, 4)(rng);
    const double gap = std::uniform_int_distribution<int>(-1, 1)(rng) * delta;
    const auto r = RunTouching(TouchingHoles(rng, holes, delta, gap), RandomPlane(rng),
                               "iteration " + std::to_string(iter));
    worst = std::max(worst, r.stats.invertedHeight);
  }
  std::printf("holes touching each other: thickest inverted triangle %.3g (holes 2.25..4.5 wide)\n", worst);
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
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("two 1e4-vertex cases, triangulated and checked: %.3f s\n", seconds);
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
        for (std::size_t l = 2; l < in.loops.size(); ++l) in.loops[l][0] = in.loops[1][l % in.loops[1].size()];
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
    ASSERT_EQ(CombinatorialViolation(in.loops, t), "") << "iteration " << iter << Describe(in.positions, in.loops);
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
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> chain;  // a < b: count(a->b) - count(b->a)
    auto add = [&](std::uint32_t a, std::uint32_t b, int sign) {
      if (a == b) return;
      if (a < b) chain[{a, b}] += sign;
      else chain[{b, a}] -= sign;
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
      ASSERT_EQ(count, 0) << "iteration " << iter << " edge " << edge.first << "-" << edge.second << Describe(pos, loops);
    }
    repeatedEdges += repeated;
    ++checked;
  }
  std::printf("%d of %d random index patterns forced a repeated edge\n", repeatedEdges, checked);
}

}  // namespace
}  // namespace gestalt
