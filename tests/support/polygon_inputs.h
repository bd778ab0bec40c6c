// Polygon inputs for the TriangulateLoops tests (tests/csg/polygon_triangulation*_test.cpp):
// random planes, star-shaped and random simple polygons with holes, exact reference areas,
// and the checks of every guarantee for valid input.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kernel/csg/fast/polygon_triangulation.h"
#include "support/polygon_check.h"

namespace gestalt::testing::polygons {

using Loops = std::vector<std::vector<std::uint32_t>>;
using Poly2 = std::vector<Vec2>;

// A plane through `origin` with unit normal `n` and an orthonormal frame (u, v), u x v = n.
struct Plane {
  Vec3 origin{0, 0, 0}, u{1, 0, 0}, v{0, 1, 0}, n{0, 0, 1};
  Vec3 At(const Vec2& p) const { return origin + p.x() * u + p.y() * v; }
};

inline Plane RandomPlane(std::mt19937_64& rng) {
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
inline long double Area(const Poly2& p) {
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
    return internal::TriangulateLoops(positions, loops, normal, epsilon);
  }
};

inline std::string Describe(const std::vector<Vec3>& pos, const Loops& loops) {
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
inline double SignedArea(const std::vector<Vec3>& pos, const Triangle& t, const Vec3& n) {
  return 0.5 * (pos[t[1]] - pos[t[0]]).cross(pos[t[2]] - pos[t[0]]).dot(n);
}

struct AreaStats {
  double sum = 0, min = INFINITY, invertedArea = 0, invertedHeight = 0;
  int inverted = 0;
};

inline AreaStats Areas(const std::vector<Vec3>& pos, const std::vector<Triangle>& tris,
                       const Vec3& n) {
  AreaStats s;
  for (const Triangle& t : tris) {
    const double a = SignedArea(pos, t, n);
    s.sum += a;
    s.min = std::min(s.min, a);
    if (a <= 0) {
      ++s.inverted;
      s.invertedArea += -a;
      const double longest =
          std::max({(pos[t[1]] - pos[t[0]]).norm(), (pos[t[2]] - pos[t[1]]).norm(),
                    (pos[t[0]] - pos[t[2]]).norm()});
      if (longest > 0) s.invertedHeight = std::max(s.invertedHeight, -2 * a / longest);
    }
  }
  return s;
}

inline Poly2 Reversed(Poly2 p) {
  std::reverse(p.begin(), p.end());
  return p;
}

// Star-shaped polygon around `c`: one vertex per angular slot (jittered), radius in
// [0.5, 1] * r, counter-clockwise.
inline Poly2 Star(std::mt19937_64& rng, int n, const Vec2& c, double r) {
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
inline double InnerRadius(const Poly2& p, const Vec2& c) {
  double best = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()];
    const double t = std::clamp((c - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - c).norm());
  }
  return best;
}

// A star-shaped outer around the origin with up to `holes` disjoint star-shaped holes.
inline std::vector<Poly2> StarWithHoles(std::mt19937_64& rng, int n, int holes) {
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
inline int ClearOrient(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  return d > 1e-9 ? 1 : d < -1e-9 ? -1 : 0;
}

inline bool SegmentsClear(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = ClearOrient(a, b, c), o2 = ClearOrient(a, b, d);
  const int o3 = ClearOrient(c, d, a), o4 = ClearOrient(c, d, b);
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return false;
  return !(o1 != o2 && o3 != o4);
}

// A random simple polygon: random points in [0, 10]^2 untangled by 2-opt moves (each move
// shortens the tour, so it ends), counter-clockwise. Empty when the points are too degenerate.
inline Poly2 RandomSimple(std::mt19937_64& rng, int n) {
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

inline bool InsideClear(const Poly2& poly, const Vec2& q) {  // crossing parity, q off the edges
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
inline std::vector<Poly2> SimpleWithHoles(std::mt19937_64& rng, int n, int holes) {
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

inline long ExpectedTriangles(const std::vector<Poly2>& outerThenHoles) {
  long v = 0;
  for (const Poly2& p : outerThenHoles) v += static_cast<long>(p.size());
  return v + 2 * static_cast<long>(outerThenHoles.size() - 1) - 2;
}

// Runs one valid input in a random plane and checks every guarantee for valid input.
inline void CheckValid(const std::vector<Poly2>& polys, const Plane& pl, const std::string& what) {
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

// Positions in the xy-plane from 2D points.
inline std::vector<Vec3> Flat(const Poly2& pts) {
  std::vector<Vec3> pos;
  for (const Vec2& p : pts) pos.push_back({p.x(), p.y(), 0.0});
  return pos;
}

}  // namespace gestalt::testing::polygons
