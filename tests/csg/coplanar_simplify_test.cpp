// SimplifyCoplanar (kernel/csg/fast/coplanar_simplify.h) on meshes built here: subdivided boxes,
// boxes with split edges, random fans, a non-convex prism, regions of one plane with distinct
// face ids, boundary vertices off their line. Checks: validity, volume, exact triangle counts.
#include "kernel/csg/fast/coplanar_simplify.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "kernel/core/error.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

using internal::CoplanarSimplifyReport;
using internal::SimplifyCoplanar;

// A box of size `size` whose six faces are n x n grids of quads (two triangles each, the
// diagonal direction alternating), shared vertices on the box edges; planeIds by face.
struct Built {
  Mesh mesh;
  std::vector<std::uint32_t> planeIds;
};

Built SubdividedBox(const Vec3& size, int n) {
  Built b;
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    const auto key = std::tuple(i, j, k);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const auto v = static_cast<std::uint32_t>(b.mesh.positions.size());
    b.mesh.positions.emplace_back(size.x() * i / n, size.y() * j / n, size.z() * k / n);
    index.emplace(key, v);
    return v;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      Vec3 outward = Vec3::Zero();
      outward[axis] = side ? 1.0 : -1.0;
      const auto plane = static_cast<std::uint32_t>(2 * axis + side);
      for (int s = 0; s < n; ++s)
        for (int t = 0; t < n; ++t) {
          auto at = [&](int ds, int dt) {
            int c[3];
            c[axis] = side * n;
            c[(axis + 1) % 3] = s + ds;
            c[(axis + 2) % 3] = t + dt;
            return vertex(c[0], c[1], c[2]);
          };
          const std::uint32_t q[4] = {at(0, 0), at(1, 0), at(1, 1), at(0, 1)};
          const bool alt = (s + t) % 2;
          const Triangle tris[2] = {alt ? Triangle{q[0], q[1], q[2]} : Triangle{q[0], q[1], q[3]},
                                    alt ? Triangle{q[0], q[2], q[3]} : Triangle{q[1], q[2], q[3]}};
          for (Triangle tri : tris) {
            const std::vector<Vec3>& p = b.mesh.positions;
            if ((p[tri[1]] - p[tri[0]]).cross(p[tri[2]] - p[tri[0]]).dot(outward) < 0) std::swap(tri[1], tri[2]);
            b.mesh.triangles.push_back(tri);
            b.planeIds.push_back(plane);
          }
        }
    }
  return b;
}

// Splits triangle t at point p (inside it): three triangles, same plane id.
void SplitTriangle(Built& b, std::uint32_t t, const Vec3& p) {
  const auto v = static_cast<std::uint32_t>(b.mesh.positions.size());
  b.mesh.positions.push_back(p);
  const Triangle tri = b.mesh.triangles[t];
  b.mesh.triangles[t] = {tri[0], tri[1], v};
  b.mesh.triangles.push_back({tri[1], tri[2], v});
  b.mesh.triangles.push_back({tri[2], tri[0], v});
  b.planeIds.push_back(b.planeIds[t]);
  b.planeIds.push_back(b.planeIds[t]);
}

// Splits the edge (a, b) at `p` in both triangles on it.
void SplitEdge(Built& b, std::uint32_t a, std::uint32_t c, const Vec3& p) {
  const auto v = static_cast<std::uint32_t>(b.mesh.positions.size());
  b.mesh.positions.push_back(p);
  const std::size_t n = b.mesh.triangles.size();
  for (std::size_t t = 0; t < n; ++t) {
    Triangle tri = b.mesh.triangles[t];
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t x = tri[i], y = tri[(i + 1) % 3], z = tri[(i + 2) % 3];
      if ((x == a && y == c) || (x == c && y == a)) {
        b.mesh.triangles[t] = {x, v, z};
        b.mesh.triangles.push_back({v, y, z});
        b.planeIds.push_back(b.planeIds[t]);
        break;
      }
    }
  }
}

// The box's edges (axis-parallel edges between two faces), each once.
std::vector<std::pair<std::uint32_t, std::uint32_t>> BoxEdges(const Built& b) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
  for (const Triangle& t : b.mesh.triangles)
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t x = t[i], y = t[(i + 1) % 3];
      const Vec3 d = b.mesh.positions[x] - b.mesh.positions[y];
      if (x < y && (d.array() != 0.0).count() == 1) e.emplace_back(x, y);
    }
  return e;
}

void ExpectSimplified(Built& b, double volume, std::size_t triangles, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(Validate(b.mesh).ValidSolid()) << "the test's input";
  const CoplanarSimplifyReport r = SimplifyCoplanar(b.mesh, b.planeIds, 1e-9);
  EXPECT_TRUE(Validate(b.mesh).ValidSolid());
  EXPECT_EQ(b.mesh.TriangleCount(), triangles);
  EXPECT_EQ(b.planeIds.size(), b.mesh.TriangleCount());
  EXPECT_NEAR(SignedVolume(b.mesh), volume, 1e-12 * volume);
  EXPECT_LE(r.maxDistance, 1e-9);
}

TEST(SimplifyCoplanar, SubdividedBoxBecomesTwelveTriangles) {
  // Given a box whose faces are 8 x 8 grids (768 triangles, coordinates size * i / 8), when
  // simplified, then 12 triangles and 8 vertices are left, valid, with the same volume.
  Built b = SubdividedBox({1.3, 2.1, 0.7}, 8);
  EXPECT_EQ(b.mesh.TriangleCount(), 768u);
  ASSERT_TRUE(Validate(b.mesh).ValidSolid());
  const CoplanarSimplifyReport r = SimplifyCoplanar(b.mesh, b.planeIds, 1e-9);
  EXPECT_TRUE(Validate(b.mesh).ValidSolid());
  EXPECT_EQ(b.mesh.TriangleCount(), 12u);
  EXPECT_EQ(b.mesh.VertexCount(), 8u);
  EXPECT_EQ(r.interiorRemoved, 6u * 7 * 7);
  EXPECT_EQ(r.boundaryRemoved, 12u * 7);
  EXPECT_NEAR(SignedVolume(b.mesh), 1.3 * 2.1 * 0.7, 1e-14);
}

TEST(SimplifyCoplanar, SeveralBoxesTwelveTrianglesEach) {
  // Given three disjoint subdivided boxes in one mesh, the two lower ones' tops on one plane id
  // (as an engine gives coplanar faces of different operands), when simplified, then 36
  // triangles: regions are found around each vertex, not per plane id.
  Built all;
  const Vec3 offsets[3] = {{0, 0, 0}, {3, 0, 0}, {0, 3, 1.5}};
  for (int k = 0; k < 3; ++k) {
    Built b = SubdividedBox({1.5, 1.25, 1.0}, 5 + k);
    const auto base = static_cast<std::uint32_t>(all.mesh.positions.size());
    for (const Vec3& p : b.mesh.positions) all.mesh.positions.push_back(p + offsets[k]);
    for (Triangle t : b.mesh.triangles) all.mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    for (std::uint32_t id : b.planeIds) all.planeIds.push_back(k < 2 && id == 5 ? 5 : id + 6 * (k + 1));
  }
  ExpectSimplified(all, 3 * 1.5 * 1.25, 36, "three boxes");
}

TEST(SimplifyCoplanar, BoxWithCollinearSplitEdgeVertices) {
  // Given a unit box whose 12 edges are each split at 1 to 3 random points (in both faces),
  // when simplified, then the 12 triangles of the box.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  Built b = SubdividedBox({1, 1, 1}, 1);
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> edges = BoxEdges(b);
  ASSERT_EQ(edges.size(), 12u);
  for (auto [x, y] : edges) {
    const int splits = 1 + static_cast<int>(rng() % 3);
    std::uint32_t a = x;
    for (int s = 0; s < splits; ++s) {
      const Vec3 pa = b.mesh.positions[a], py = b.mesh.positions[y];
      SplitEdge(b, a, y, pa + u(rng) * (py - pa));
      a = static_cast<std::uint32_t>(b.mesh.positions.size() - 1);
    }
  }
  ExpectSimplified(b, 1.0, 12, "split edges");
}

TEST(SimplifyCoplanar, RandomFans) {
  // Given boxes with random points inserted into their triangles (each split into three) and
  // on their edges, for 10 seeds, when simplified, then 12 triangles each.
  for (std::uint32_t seed = 0; seed < 10; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Built b = SubdividedBox({2.0, 1.0 / 3.0, 0.9}, 2);
    for (int k = 0; k < 200; ++k) {
      const auto t = static_cast<std::uint32_t>(rng() % b.mesh.triangles.size());
      const Triangle tri = b.mesh.triangles[t];
      const Vec3& p0 = b.mesh.positions[tri[0]];
      const Vec3& p1 = b.mesh.positions[tri[1]];
      const Vec3& p2 = b.mesh.positions[tri[2]];
      if (rng() % 4 == 0) {
        SplitEdge(b, tri[0], tri[1], p0 + (0.2 + 0.6 * u(rng)) * (p1 - p0));
      } else {
        // Barycentric weights in [0.1, 1], normalized: strictly inside, and exactly on the
        // face's plane (its constant coordinate gets zero differences).
        const double w0 = 0.1 + 0.9 * u(rng), w1 = 0.1 + 0.9 * u(rng), w2 = 0.1 + 0.9 * u(rng);
        const double sum = w0 + w1 + w2;
        SplitTriangle(b, t, p0 + (w1 / sum) * (p1 - p0) + (w2 / sum) * (p2 - p0));
      }
    }
    const std::string what = "seed " + std::to_string(seed);
    ExpectSimplified(b, 2.0 / 3.0 * 0.9, 12, what.c_str());
  }
}

TEST(SimplifyCoplanar, NonConvexPrismKeepsItsCorners) {
  // Given an L-shaped prism (the union of three unit cubes in an L, height 1), its faces
  // subdivided into unit squares: after simplification each L face (6 corners) has 4
  // triangles and each of the 6 side rectangles 2: 20, volume 3.
  Built b;
  // Build the L as a 2 x 2 x 1 grid box minus the cell (1,1): faces of the kept cells that are
  // not shared.
  const bool cell[2][2] = {{true, true}, {true, false}};
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  auto vertex = [&](int i, int j, int k) {
    auto [it, fresh] = index.emplace(std::tuple(i, j, k), static_cast<std::uint32_t>(b.mesh.positions.size()));
    if (fresh) b.mesh.positions.emplace_back(i, j, k);
    return it->second;
  };
  auto quad = [&](std::uint32_t a, std::uint32_t c, std::uint32_t d, std::uint32_t e, std::uint32_t plane) {
    b.mesh.triangles.push_back({a, c, d});
    b.mesh.triangles.push_back({a, d, e});
    b.planeIds.push_back(plane);
    b.planeIds.push_back(plane);
  };
  auto filled = [&](int i, int j) { return i >= 0 && j >= 0 && i < 2 && j < 2 && cell[i][j]; };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      if (!cell[i][j]) continue;
      quad(vertex(i, j, 0), vertex(i, j + 1, 0), vertex(i + 1, j + 1, 0), vertex(i + 1, j, 0), 0);  // bottom
      quad(vertex(i, j, 1), vertex(i + 1, j, 1), vertex(i + 1, j + 1, 1), vertex(i, j + 1, 1), 1);  // top
      // Sides: plane id by the side's plane (x = const or y = const).
      if (!filled(i - 1, j)) quad(vertex(i, j, 0), vertex(i, j, 1), vertex(i, j + 1, 1), vertex(i, j + 1, 0), 10 + i);
      if (!filled(i + 1, j)) quad(vertex(i + 1, j, 0), vertex(i + 1, j + 1, 0), vertex(i + 1, j + 1, 1), vertex(i + 1, j, 1), 10 + i + 1);
      if (!filled(i, j - 1)) quad(vertex(i, j, 0), vertex(i + 1, j, 0), vertex(i + 1, j, 1), vertex(i, j, 1), 20 + j);
      if (!filled(i, j + 1)) quad(vertex(i, j + 1, 0), vertex(i, j + 1, 1), vertex(i + 1, j + 1, 1), vertex(i + 1, j + 1, 0), 20 + j + 1);
    }
  ExpectSimplified(b, 3.0, 20, "L prism");
}

TEST(SimplifyCoplanar, CollapsesThatWouldFlipAreRefused) {
  // Given a prism over a non-convex pentagon (2,0) (0.1,0.1) (0,2) (-2,0) (0,-2), its top and
  // bottom each a fan from a centre vertex at the origin: collapsing the centre onto (2,0) or
  // (0,2) would flip a triangle of the fan (exactly: e.g. (2,0) (0.1,0.1) (0,2) turns
  // clockwise), onto the other three it is valid. For every rotation of the vertex order and
  // both diagonals of the sides, when simplified, then a valid prism of 3 + 3 + 10 triangles.
  const Vec2 ring[5] = {{2, 0}, {0.1, 0.1}, {0, 2}, {-2, 0}, {0, -2}};
  for (int rotation = 0; rotation < 5; ++rotation)
    for (int diagonal = 0; diagonal < 2; ++diagonal) {
      Built b;
      for (int z = 0; z < 2; ++z) {
        for (int i = 0; i < 5; ++i) {
          const Vec2& q = ring[(i + rotation) % 5];
          b.mesh.positions.emplace_back(q.x(), q.y(), z);
        }
        b.mesh.positions.emplace_back(0, 0, z);  // the centres: 5 (bottom) and 11 (top)
      }
      auto top = [](int i) { return static_cast<std::uint32_t>(6 + i % 5); };
      auto bottom = [](int i) { return static_cast<std::uint32_t>(i % 5); };
      for (int i = 0; i < 5; ++i) {
        b.mesh.triangles.push_back({11, top(i), top(i + 1)});
        b.planeIds.push_back(0);
        b.mesh.triangles.push_back({5, bottom(i + 1), bottom(i)});
        b.planeIds.push_back(1);
        const std::uint32_t a = bottom(i), c = bottom(i + 1), d = top(i + 1), e = top(i);
        if (diagonal) {
          b.mesh.triangles.push_back({a, c, d});
          b.mesh.triangles.push_back({a, d, e});
        } else {
          b.mesh.triangles.push_back({a, c, e});
          b.mesh.triangles.push_back({c, d, e});
        }
        b.planeIds.push_back(2 + i);
        b.planeIds.push_back(2 + i);
      }
      const double area = 0.5 * (0.2 + 0.2 + 4 + 4 + 4);  // the fan's five triangles, height 1
      const std::string what = "rotation " + std::to_string(rotation) + " diagonal " + std::to_string(diagonal);
      ExpectSimplified(b, area, 16, what.c_str());
    }
}

TEST(SimplifyCoplanar, FaceIdsSeparateRegionsOfOnePlane) {
  // Given a 2 x 1 x 1 box (faces 4 x 4 grids) whose top face carries face id 1 for x < 1 and 2
  // for x > 1, when simplified, then the line x = 1 stays as an edge between the two top
  // rectangles (2 triangles each), its ends stay (three regions meet there), so the front and
  // back faces have 5 corners (3 triangles each): 2 + 2 + 2 + 3 + 3 + 4 = 16.
  Built b = SubdividedBox({2, 1, 1}, 4);
  b.mesh.faceIds.assign(b.mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t) {
    if (b.planeIds[t] != 5) continue;  // the top, z = 1
    const Triangle& tri = b.mesh.triangles[t];
    const double cx = (b.mesh.positions[tri[0]].x() + b.mesh.positions[tri[1]].x() + b.mesh.positions[tri[2]].x()) / 3;
    b.mesh.faceIds[t] = cx < 1.0 ? 1 : 2;
  }
  ExpectSimplified(b, 2.0, 16, "two face ids on the top");
  for (std::size_t t = 0; t < b.mesh.triangles.size(); ++t) EXPECT_EQ(b.mesh.faceIds[t] != 0, b.planeIds[t] == 5);
}

TEST(SimplifyCoplanar, BoundaryVertexOffItsLineByMoreThanEpsilonStays) {
  // Given a unit box with one edge split at its midpoint moved off the edge's line by d, when
  // simplified with epsilon 1e-9: d = 1e-10 is removed (reported distance d), d = 1e-8 stays.
  for (double d : {1e-10, 1e-8}) {
    Built b = SubdividedBox({1, 1, 1}, 1);
    const auto [x, y] = BoxEdges(b).front();
    const Vec3 p0 = b.mesh.positions[x], p1 = b.mesh.positions[y];
    Vec3 mid = 0.5 * (p0 + p1);
    for (int c = 0; c < 3; ++c)
      if (p0[c] == p1[c]) mid[c] += p0[c] == 0.0 ? -d : d;  // outward, across both faces' planes
    SplitEdge(b, x, y, mid);
    ASSERT_TRUE(Validate(b.mesh).ValidSolid());
    const CoplanarSimplifyReport r = SimplifyCoplanar(b.mesh, b.planeIds, 1e-9);
    EXPECT_TRUE(Validate(b.mesh).ValidSolid());
    EXPECT_EQ(b.mesh.TriangleCount(), d < 1e-9 ? 12u : 14u) << d;
    if (d < 1e-9) {
      EXPECT_NEAR(r.maxDistance, d * std::sqrt(2.0), 1e-15);
    }
  }
}

TEST(SimplifyCoplanar, BadInput) {
  Built b = SubdividedBox({1, 1, 1}, 2);
  std::vector<std::uint32_t> few(3, 0);
  EXPECT_THROW(SimplifyCoplanar(b.mesh, few, 1e-9), InvalidInput);
  EXPECT_THROW(SimplifyCoplanar(b.mesh, b.planeIds, -1.0), InvalidInput);
}

}  // namespace
}  // namespace gestalt
