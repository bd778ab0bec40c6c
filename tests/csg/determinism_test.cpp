// Determinism: the same boolean, evaluated again in the same process (other allocations in
// between, so CGAL's address-ordered containers see different addresses), gives the same Mesh:
// the same positions, the same triangles in the same order, the same face ids.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "kernel/csg/csg_tree.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace {

Solid SphereMinusCylinders(int fn) {
  const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
  const Solid cyl(OpenScadCylinder(3.0, 0.5, 0.5, true, {.fn = double(fn)}));
  return CsgTree::Difference(CsgTree::Leaf(sphere), {CsgTree::Leaf(cyl), CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {1, 0, 0})),
                                                     CsgTree::Leaf(cyl, Transform::RotateDegrees(90, {0, 1, 0}))})
      .Evaluate();
}

Solid SphereGrid(int n, int fn, bool parallel) {
  const Solid sphere(OpenScadSphere(1.0, {.fn = double(fn)}));
  std::vector<CsgTree> leaves;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) leaves.push_back(CsgTree::Leaf(sphere, Transform::Translate({1.5 * i, 1.5 * j, 1.5 * k})));
  return CsgTree::Union(leaves).Evaluate({.parallel = parallel});
}

// A cube with a grid of rotated boxes united on top and holes through it: coplanar faces,
// cocircular corners (squares) and rotated coordinates.
Solid Plate() {
  const Solid plate(Box({10, 10, 1}));
  const Solid tooth(Box({1.5, 0.8, 1.0}).Transformed(Transform::Translate({-0.75, -0.4, 0.5})));
  const Solid hole(OpenScadCylinder(3.0, 0.6, 0.6, true, {.fn = 16}));
  std::vector<CsgTree> body = {CsgTree::Leaf(plate)};
  std::vector<CsgTree> holes;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      body.push_back(CsgTree::Leaf(tooth, Transform::Translate({1.25 + 2.5 * i, 1.25 + 2.5 * j, 0}) *
                                              Transform::RotateDegrees(15.0 * (i + 4 * j), {0, 0, 1})));
      holes.push_back(CsgTree::Leaf(hole, Transform::Translate({2.5 * i + 0.2, 2.5 * j + 0.2, 0.5})));
    }
  return CsgTree::Difference(CsgTree::Union(body), holes).Evaluate();
}

// The same mesh listed differently: vertices and triangles in reverse order, each triangle
// starting at its second corner (same orientation).
Mesh Relisted(const Mesh& m) {
  Mesh r;
  const auto n = static_cast<std::uint32_t>(m.positions.size());
  r.positions.assign(m.positions.rbegin(), m.positions.rend());
  for (std::size_t t = m.triangles.size(); t-- > 0;) {
    const Triangle& tri = m.triangles[t];
    r.triangles.push_back({n - 1 - tri[1], n - 1 - tri[2], n - 1 - tri[0]});
    if (!m.faceIds.empty()) r.faceIds.push_back(m.faceIds[t]);
  }
  return r;
}

// The main job's wheel (examples/wheel.cpp): a hub and rotated boxes placed in doubles,
// united in parallel, minus the axle hole; optionally with every part relisted.
Solid Wheel(int spokes, bool relist = false, BooleanOptions o = {}) {
  auto solid = [&](const Mesh& m) { return Solid(relist ? Relisted(m) : m); };
  const Mesh unitCube = Box({1, 1, 1}, /*center=*/true);
  std::vector<Solid> parts = {solid(Cylinder(0.15, 0.3, Tolerance::Chordal(1e-3), /*center=*/true).mesh)};
  const double tyreLength = 2 * 1.075 * std::tan(std::numbers::pi / spokes) + 0.02;
  for (int k = 1; k <= spokes; ++k) {
    const Transform turn = Transform::RotateDegrees(360.0 * k / spokes, {0, 0, 1});
    parts.push_back(solid(unitCube.Transformed(turn * Transform::Translate({0, 0.5, 0}) * Transform::Scale({0.02, 1.0, 0.02}))));
    parts.push_back(solid(unitCube.Transformed(turn * Transform::Translate({0, 1.0, 0}) * Transform::Scale({tyreLength, 0.15, 0.1}))));
  }
  const Solid axleHole = solid(Cylinder(0.05, 0.4, Tolerance::Chordal(1e-3), /*center=*/true).mesh);
  return Difference(UnionAll(std::move(parts), {.engine = o.engine}), axleHole, o);
}

void ExpectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.positions.size(); ++i) ASSERT_EQ(a.positions[i], b.positions[i]) << "vertex " << i;
  std::size_t differ = 0;
  for (std::size_t t = 0; t < a.triangles.size(); ++t) differ += a.triangles[t] != b.triangles[t];
  EXPECT_EQ(differ, 0u) << "of " << a.triangles.size() << " triangles";
  EXPECT_EQ(a.faceIds, b.faceIds);
}

// Booleans through the touching path (kernel/csg/README.md, "Touching in a point or along an
// edge"): one shell touching itself under a cutter, an edge contact joined at both ends (split
// at its midpoint), tangent spheres cut through their contact point; each input optionally
// relisted.
std::vector<Solid> TouchingResults(bool relist, BooleanOptions o = {}) {
  auto box = [&](const Vec3& lo, const Vec3& hi) {
    const Mesh m = Box(hi - lo).Transformed(Transform::Translate(lo));
    return Solid(relist ? Relisted(m) : m);
  };
  auto add = [&](const Solid& x, const Solid& y) { return Union(x, y, o); };
  auto sub = [&](const Solid& x, const Solid& y) { return Difference(x, y, o); };
  const Solid step = add(add(box({0, 0, 0}, {1, 1, 1}), box({0, 0, 1}, {2, 2, 2})), box({1, 1, 0}, {2, 2, 1}));
  const Solid pinched = sub(sub(box({0, 0, 0}, {2, 2, 3}), box({1, 0, 1}, {2, 1, 2})), box({0, 1, 1}, {1, 2, 2}));
  const Mesh sphere = OpenScadSphere(1.0, {.fn = 10});
  const Solid a(relist ? Relisted(sphere) : sphere);
  const Solid tangent = add(a, a.Transformed(Transform::Translate({2, 0, 0})));
  return {sub(step, box({0, 0, -1}, {2, 2, 0.5})), add(step, box({0.5, 0.5, -0.5}, {1.5, 1.5, 0.5})), pinched,
          Intersection(pinched, box({0.5, 0.5, 1.25}, {1.5, 1.5, 1.75}), o), sub(tangent, box({1, -2, -2}, {4, 2, 2})),
          add(tangent, box({0.5, -0.5, -0.5}, {1.5, 0.5, 0.5}))};
}

// Given the same part evaluated twice, with unrelated allocations of `noiseBytes` and up in
// between (other memory addresses), then both meshes are identical, triangle for triangle.
template <typename Build>
void ExpectTwiceTheSame(Build build, std::size_t noiseBytes) {
  const Mesh first = build().ToMesh();
  std::vector<std::vector<char>> noise;
  for (std::size_t i = 0; i < 100; ++i) noise.emplace_back(noiseBytes + 37 * i);
  const Mesh second = build().ToMesh();
  ExpectSameMesh(first, second);
}

TEST(CsgDeterminism, SphereMinusCylindersTwiceGivesTheSameMesh) {
  ExpectTwiceTheSame([] { return SphereMinusCylinders(32); }, 1000);
}

TEST(CsgDeterminism, PlateWithTeethAndHolesTwiceGivesTheSameMesh) {
  ExpectTwiceTheSame([] { return Plate(); }, 5000);
}

TEST(CsgDeterminism, WheelTwiceGivesTheSameMesh) {
  ExpectTwiceTheSame([] { return Wheel(16); }, 3000);
}

TEST(CsgDeterminism, TheResultDependsOnTheGeometryNotOnTheOrderOfTheInputTriangles) {
  // Given the wheel's parts listed in two orders (which changes the order in which CGAL's
  // corefinement and the coplanar merge meet the points, as memory addresses do between
  // calls), then the wheels are identical: where a planar face's Delaunay triangulation is not
  // unique (the spokes' rectangles), the choice depends on the geometry alone. On the exact
  // engine: the fast engine's ties still follow the input's order (kernel/csg/fast/README.md,
  // "Status").
  constexpr BooleanOptions kExact{BooleanEngine::kExact};
  ExpectSameMesh(Wheel(16, false, kExact).ToMesh(), Wheel(16, /*relist=*/true, kExact).ToMesh());
  const Solid sphere(OpenScadSphere(1.0, {.fn = 16}));
  const Solid sphere2(Relisted(OpenScadSphere(1.0, {.fn = 16})));
  const Transform t = Transform::Translate({1.2, 0.3, 0.1});
  ExpectSameMesh(Union(sphere, sphere.Transformed(t), kExact).ToMesh(), Union(sphere2, sphere2.Transformed(t), kExact).ToMesh());
}

TEST(CsgDeterminism, SphereUnionSerialAndParallelGiveTheSameMesh) {
  // Given a union of 8 spheres evaluated serially, in parallel, and serially again,
  // then all three meshes are identical.
  const Mesh serial = SphereGrid(2, 16, false).ToMesh();
  const Mesh parallel = SphereGrid(2, 16, true).ToMesh();
  const Mesh again = SphereGrid(2, 16, false).ToMesh();
  ExpectSameMesh(serial, parallel);
  ExpectSameMesh(serial, again);
}

TEST(CsgDeterminism, TouchingBooleansTwiceAndRelistedGiveTheSameMesh) {
  // Given booleans whose operands or results touch themselves, evaluated twice (unrelated
  // allocations in between) and, on the exact engine, with every input's vertices and
  // triangles relisted, then the meshes are identical, coincident vertices included. (The fast
  // engine's ties still follow the input's order: kernel/csg/fast/README.md, "Status".)
  for (const BooleanEngine engine : {BooleanEngine::kFast, BooleanEngine::kExact}) {
    SCOPED_TRACE(engine == BooleanEngine::kFast ? "fast" : "exact");
    const std::vector<Solid> first = TouchingResults(false, {engine});
    std::vector<std::vector<char>> noise;
    for (int i = 0; i < 100; ++i) noise.emplace_back(std::size_t(2000 + 37 * i));
    const std::vector<Solid> second = TouchingResults(false, {engine});
    const std::vector<Solid> relisted = engine == BooleanEngine::kExact ? TouchingResults(true, {engine}) : second;
    for (std::size_t k = 0; k < first.size(); ++k) {
      SCOPED_TRACE(k);
      ExpectSameMesh(first[k].ToMesh(), second[k].ToMesh());
      ExpectSameMesh(first[k].ToMesh(), relisted[k].ToMesh());
    }
  }
}

}  // namespace
}  // namespace gestalt
