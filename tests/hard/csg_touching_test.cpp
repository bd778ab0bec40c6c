// Hard cases of regularized booleans: touching, coincident and nearly coincident operands,
// slivers and small features far from the origin. Each checks an exact volume and that the
// result is a valid closed 2-manifold (Validate, with the exact self-intersection test).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace gestalt {
namespace {

Solid Cuboid(const Vec3& lo, const Vec3& hi) { return Solid(Box(hi - lo).Transformed(Transform::Translate(lo))); }

// `tolerance` is the exact engine's; the fast engine (the default) sums its own triangulation
// of the same faces, a few ulps of the volume apart.
void ExpectSolid(const Solid& s, double volume, double tolerance, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(s.Empty());
  const ValidationReport r = Validate(s.ToMesh());
  EXPECT_TRUE(r.ValidSolid());
  EXPECT_NEAR(s.Volume(), volume, std::max(tolerance, 1e-14 * std::abs(volume)));
}

// How many positions are held by more than one vertex (where a solid touches itself).
std::size_t CoincidentPositions(const Mesh& m) {
  std::vector<Vec3> p = m.positions;
  std::sort(p.begin(), p.end(), [](const Vec3& x, const Vec3& y) { return std::tie(x.x(), x.y(), x.z()) < std::tie(y.x(), y.y(), y.z()); });
  std::size_t n = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    if (p[i] == p[i - 1] && (i < 2 || p[i - 1] != p[i - 2])) ++n;
  return n;
}

const Solid kUnit = Cuboid({0, 0, 0}, {1, 1, 1});

TEST(CsgTouching, CubesSharingAFaceUniteIntoOneBox) {
  // Given two unit cubes sharing the face x = 1, the union is a 2x1x1 box with no inner face.
  const Solid b = Cuboid({1, 0, 0}, {2, 1, 1});
  const Solid u = kUnit + b;
  ExpectSolid(u, 2.0, 1e-15, "union");
  EXPECT_EQ(u.TriangleCount(), 12u);
  EXPECT_EQ(u.ToMesh().Bounds().max.x(), 2.0);
  // They only touch: the regularized intersection is empty, the difference is the first cube.
  EXPECT_TRUE((kUnit & b).Empty());
  const Solid d = kUnit - b;
  ExpectSolid(d, 1.0, 1e-15, "difference");
  EXPECT_EQ(d.TriangleCount(), 12u);
  // A partly shared face: an L-shaped union.
  const Solid shifted = Cuboid({1, 0.5, 0}, {2, 1.5, 1});
  ExpectSolid(kUnit + shifted, 2.0, 1e-15, "shifted union");
  EXPECT_TRUE((kUnit & shifted).Empty());
  ExpectSolid(kUnit - shifted, 1.0, 1e-15, "shifted difference");
}

TEST(CsgTouching, CubesSharingAnEdgeOrAVertex) {
  // Given unit cubes touching along an edge (2 shared corner positions) or in a vertex (1):
  // the union is a Solid of two shells with the contact duplicated (coincident but distinct
  // vertices, kernel/csg/README.md), volume exactly 2; the intersection is empty; the
  // difference leaves the first cube.
  for (const auto& [lo, shared] : {std::pair(Vec3(1, 1, 0), 2u), std::pair(Vec3(1, 1, 1), 1u)}) {
    SCOPED_TRACE(shared);
    const Solid b = Cuboid(lo, lo + Vec3(1, 1, 1));
    const Solid u = kUnit + b;
    ExpectSolid(u, 2.0, 0.0, "union");
    EXPECT_EQ(u.TriangleCount(), 24u);
    EXPECT_EQ(u.ToMesh().positions.size(), 16u);
    EXPECT_EQ(CoincidentPositions(u.ToMesh()), shared);
    EXPECT_EQ(ComputeTopology(u.ToMesh()).components, 2u);
    EXPECT_TRUE((kUnit & b).Empty());
    const Solid d = kUnit - b;
    ExpectSolid(d, 1.0, 0.0, "difference");
    EXPECT_EQ(d.TriangleCount(), 12u);
    // Its Mesh is accepted at the door again (coincident vertices are not a self-intersection).
    const Solid again(u.ToMesh());
    EXPECT_EQ(again.Volume(), 2.0);
    // The touching Solid is an operand like any other: a box over the contact fills it.
    const Solid c = Cuboid({0.5, 0.5, -0.5}, {1.5, 1.5, 1.75});
    const Solid filled = u + c;
    ExpectSolid(filled, shared == 2 ? 3.75 : 3.8125, 1e-15, "filled");
    EXPECT_EQ(CoincidentPositions(filled.ToMesh()), 0u);
    EXPECT_EQ(ComputeTopology(filled.ToMesh()).components, 1u);
    ExpectSolid(u - c, shared == 2 ? 1.5 : 1.5625, 1e-15, "cut around the contact");
    // A cutter whose face passes exactly through the contact (corefined with the copies made
    // known to CGAL as one feature, kernel/csg/README.md).
    const Solid lid = Cuboid({0, 0, 0.5}, {2, 2, 3});
    ExpectSolid(u - lid, shared == 2 ? 1.0 : 0.5, 1e-15, "cut through the contact");
    ExpectSolid(u & lid, shared == 2 ? 1.0 : 1.5, 1e-15, "intersection through the contact");
    ExpectSolid(u + lid, shared == 2 ? 2.0 * 2.0 * 2.5 + 1.0 : 2.0 * 2.0 * 2.5 + 0.5, 1e-15, "union through the contact");
    EXPECT_EQ(CoincidentPositions((u - lid).ToMesh()), shared == 2 ? 2u : 0u);
  }
  // The ring of three cubes around one edge is one shell without a contact.
  const Solid edge = kUnit + Cuboid({1, 1, 0}, {2, 2, 1});
  const Solid three = edge + Cuboid({0, 1, 0}, {1, 2, 1});  // the third fills a quadrant beside the edge
  ExpectSolid(three, 3.0, 0.0, "L of three cubes");
  EXPECT_EQ(ComputeTopology(three.ToMesh()).components, 1u);
  EXPECT_EQ(CoincidentPositions(three.ToMesh()), 0u);
}

TEST(CsgTouching, OneShellTouchingItselfWhereACutterPasses) {
  // Given one shell touching itself along the edge x = y = 1, z in [0, 1], whose upper end is
  // joined (two diagonal cubes under a slab): the lower end is held by two coincident vertices.
  const Solid step = kUnit + Cuboid({0, 0, 1}, {2, 2, 2}) + Cuboid({1, 1, 0}, {2, 2, 1});
  ExpectSolid(step, 6.0, 0.0, "one shell touching itself");
  EXPECT_EQ(ComputeTopology(step.ToMesh()).components, 1u);
  EXPECT_EQ(CoincidentPositions(step.ToMesh()), 1u);
  // When a cutter's face crosses the contact edge, the booleans are exact.
  const Solid below = Cuboid({0, 0, -1}, {2, 2, 0.5});
  const Solid cut = step - below;
  ExpectSolid(cut, 5.0, 0.0, "difference");
  EXPECT_EQ(CoincidentPositions(cut.ToMesh()), 1u);
  const Solid lower = step & below;
  ExpectSolid(lower, 1.0, 0.0, "intersection: two half cubes touching along an edge");
  EXPECT_EQ(ComputeTopology(lower.ToMesh()).components, 2u);
  EXPECT_EQ(CoincidentPositions(lower.ToMesh()), 2u);
  // A box around the lower half of the contact: what remains of the contact is joined at both
  // ends (by the slab above, by the box below), and is split at its midpoint.
  const Solid plug = Cuboid({0.5, 0.5, -0.5}, {1.5, 1.5, 0.5});
  const Solid plugged = step + plug;
  ExpectSolid(plugged, 6.0 + 1.0 - 0.25, 0.0, "union");
  EXPECT_EQ(ComputeTopology(plugged.ToMesh()).components, 1u);
  // The exact engine splits the contact at its midpoint (one coincident position); the fast
  // engine's result holds the two ends of the remaining contact apart.
  EXPECT_EQ(CoincidentPositions(Union(step, plug, {BooleanEngine::kExact}).ToMesh()), 1u);
  ExpectSolid(step - plug, 6.0 - 0.25, 0.0, "difference around the contact");
  ExpectSolid(step & plug, 0.25, 0.0, "intersection around the contact");
}

TEST(CsgTouching, SheetsTouchingAlongAnEdgeJoinedAtBothEnds) {
  // Given a 2x2x3 block with two diagonal unit cubes cut from its middle layer, the two cubes
  // left there touch along the edge x = y = 1, z in [1, 2], joined to the slabs at both ends:
  // the edge is split at its midpoint, which has one copy per sheet.
  const Solid block = Cuboid({0, 0, 0}, {2, 2, 3}) - Cuboid({1, 0, 1}, {2, 1, 2});
  const Solid pinched = block - Cuboid({0, 1, 1}, {1, 2, 2});
  ExpectSolid(pinched, 10.0, 0.0, "block minus two diagonal cubes");
  EXPECT_EQ(ComputeTopology(pinched.ToMesh()).components, 1u);
  EXPECT_EQ(CoincidentPositions(pinched.ToMesh()), 1u);
  EXPECT_TRUE(Solid(pinched.ToMesh()).Volume() == 10.0);  // accepted at the door again
  // When the result is cut through the midpoint, through an end, or filled around the middle of
  // the contact, the booleans are exact.
  ExpectSolid(pinched - Cuboid({-1, -1, 1.5}, {3, 3, 4}), 5.0, 0.0, "cut through the midpoint");
  ExpectSolid(pinched - Cuboid({-1, -1, 2}, {3, 3, 4}), 6.0, 0.0, "cut through an end");
  const Solid middle = Cuboid({0.5, 0.5, 1.25}, {1.5, 1.5, 1.75});
  ExpectSolid(pinched + middle, 10.25, 0.0, "filled in the middle");
  const Solid core = pinched & middle;
  ExpectSolid(core, 0.25, 0.0, "intersection in the middle");
  EXPECT_EQ(ComputeTopology(core.ToMesh()).components, 2u);
  ExpectSolid(pinched - middle, 9.75, 0.0, "cut in the middle");
}

TEST(CsgTouching, ACutterThroughAVertexContact) {
  // Given two unit cubes touching in the vertex (1, 1, 1), and planes of a cutter through it.
  const Solid u = kUnit + Cuboid({1, 1, 1}, {2, 2, 2});
  const Solid above = Cuboid({-1, -1, 1}, {3, 3, 3});
  ExpectSolid(u - above, 1.0, 0.0, "difference");
  ExpectSolid(u & above, 1.0, 0.0, "intersection");
  const Solid slab = Cuboid({0, 0, 1}, {2, 2, 1.5});
  ExpectSolid(u + slab, 3.5, 0.0, "union with a slab on the contact");
  ExpectSolid(u - Cuboid({-1, -1, -1}, {1, 3, 3}), 1.0, 0.0, "difference through x = 1");
  // The same contact inside one shell: walls join the two cubes away from it.
  const Solid ring = u + Cuboid({0, -1, 0}, {3, 0, 2}) + Cuboid({2, -1, 0}, {3, 2, 2});
  ExpectSolid(ring, 1.0 + 1.0 + 6.0 + 6.0 - 2.0, 0.0, "one shell touching itself in a vertex");
  EXPECT_EQ(ComputeTopology(ring.ToMesh()).components, 1u);
  EXPECT_EQ(CoincidentPositions(ring.ToMesh()), 1u);
  const Solid top = Cuboid({-1, -2, 1}, {4, 4, 3});
  ExpectSolid(ring - top, 6.0, 0.0, "one shell minus the half above the contact");
  ExpectSolid(ring & top, 6.0, 0.0, "one shell and the half above the contact");
  // Tangent spheres, cut by the plane x = 1 through their contact point.
  const Solid a(OpenScadSphere(1.0, {.fn = 10}));
  const Solid b = a.Transformed(Transform::Translate({2, 0, 0}));
  const Solid t = a + b;
  const Solid right = Cuboid({1, -2, -2}, {4, 2, 2});
  ExpectSolid(t - right, a.Volume(), 1e-14, "tangent spheres minus the right half-space");
  ExpectSolid(t & right, b.Volume(), 1e-14, "tangent spheres and the right half-space");
}

TEST(CsgTouching, BothOperandsTouchThemselvesAlongOneEdge) {
  // Given two pairs of diagonal cubes touching along the same vertical line x = y = 1: the first
  // along z in [0, 1], the second (the other diagonal) along z in [0.5, 1.5]. They meet only on
  // faces, so the union is their sum, the intersection empty, the difference the first.
  const Solid first = kUnit + Cuboid({1, 1, 0}, {2, 2, 1});
  const Solid second = Cuboid({0, 1, 0.5}, {1, 2, 1.5}) + Cuboid({1, 0, 0.5}, {2, 1, 1.5});
  ExpectSolid(first + second, 4.0, 0.0, "union");
  EXPECT_TRUE((first & second).Empty());
  ExpectSolid(first - second, 2.0, 0.0, "difference");
  // The complementary diagonal at the same height fills the 2x2x1 box: one box, no contact.
  const Solid other = Cuboid({0, 1, 0}, {1, 2, 1}) + Cuboid({1, 0, 0}, {2, 1, 1});
  const Solid box = first + other;
  ExpectSolid(box, 4.0, 0.0, "box");
  EXPECT_EQ(CoincidentPositions(box.ToMesh()), 0u);
  EXPECT_EQ(box.TriangleCount(), 12u);
}

TEST(CsgTouching, CoincidentFacesWithSeparateVerticesAreRefused) {
  // Given two tetrahedra glued along a face whose vertices are duplicated (a zero-thickness
  // inner wall): each edge has two triangles by its indices, but two triangles lie on the same
  // three positions, which the door refuses as a self-intersection.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {4, 5, 6}, {4, 7, 5}, {5, 7, 6}, {6, 7, 4}};
  std::string e;
  try {
    (void)Solid(m);
  } catch (const GeometryError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("self-intersecting mesh"), std::string::npos) << e;
}

TEST(CsgTouching, ASolidWithItself) {
  // Built twice, so the booleans really run on coincident surfaces.
  const Solid a = Cuboid({0, 0, 0}, {1, 2, 3});
  const Solid b = Cuboid({0, 0, 0}, {1, 2, 3});
  EXPECT_TRUE((a - b).Empty());
  const Solid u = a + b, i = a & b;
  ExpectSolid(u, 6.0, 1e-14, "A u A");
  ExpectSolid(i, 6.0, 1e-14, "A n A");
  EXPECT_EQ(u.TriangleCount(), 12u);
  EXPECT_EQ(i.TriangleCount(), 12u);
  // The same for a sphere (no coplanar faces to merge).
  const Solid s1(OpenScadSphere(1.0, {.fn = 24}));
  const Solid s2(OpenScadSphere(1.0, {.fn = 24}));
  EXPECT_TRUE((s1 - s2).Empty());
  ExpectSolid(s1 + s2, s1.Volume(), 1e-14, "S u S");
  EXPECT_EQ((s1 + s2).TriangleCount(), s1.TriangleCount());
}

TEST(CsgTouching, TangentSpheres) {
  // OpenSCAD spheres with $fn = 10 have an equator ring with vertices at (+-r, 0, 0) exactly,
  // so spheres at distance 2r touch in exactly one point.
  const Solid a(OpenScadSphere(1.0, {.fn = 10}));
  const Solid b = a.Transformed(Transform::Translate({2, 0, 0}));
  // The union is two shells touching in one point, stored with the contact vertex duplicated:
  // a valid Solid whose volume is the sum of the two polyhedra's (kernel/csg/README.md).
  const Solid t = a + b;
  ExpectSolid(t, a.Volume() + b.Volume(), 1e-14, "union");
  EXPECT_EQ(t.TriangleCount(), a.TriangleCount() + b.TriangleCount());
  EXPECT_EQ(CoincidentPositions(t.ToMesh()), 1u);
  EXPECT_EQ(ComputeTopology(t.ToMesh()).components, 2u);
  EXPECT_TRUE((a & b).Empty());
  ExpectSolid(a - b, a.Volume(), 1e-15, "difference");
  // Slightly overlapping: a lens, symmetric about x = 0.99.
  const Solid c = a.Transformed(Transform::Translate({1.98, 0, 0}));
  const Solid u = a + c, i = a & c;
  ExpectSolid(u, 2 * a.Volume() - i.Volume(), 1e-13, "overlapping union");
  EXPECT_TRUE(Validate(i.ToMesh()).ValidSolid());
  EXPECT_GT(i.Volume(), 0.0);
}

TEST(CsgTouching, APointTouchingTheInsideOfAFace) {
  // Given an octahedron standing on its lower corner, placed exactly on the flat top cap of an
  // OpenSCAD sphere (caps are polygons, so the contact point is inside a face, not a vertex):
  // the union is both, touching in a point; the intersection is empty; the difference leaves
  // the sphere.
  const Solid sphere(OpenScadSphere(1.0, {.fn = 10}));
  const double top = sphere.Bounds().max.z();
  EXPECT_EQ(top, sphere.ToMesh().Bounds().max.z());  // the cap's height is a double: exact contact
  const std::vector<Vec3> corners = {{0, 0, top},      {0.25, 0, top + 0.25}, {-0.25, 0, top + 0.25},
                                     {0, 0.25, top + 0.25}, {0, -0.25, top + 0.25}, {0, 0, top + 0.5}};
  const Solid octahedron = ConvexHull(corners);
  ASSERT_FALSE(octahedron.Empty());
  const Solid touching = sphere + octahedron;
  ExpectSolid(touching, sphere.Volume() + octahedron.Volume(), 1e-14, "union touching in a point");
  EXPECT_EQ(CoincidentPositions(touching.ToMesh()), 1u);
  EXPECT_TRUE((sphere & octahedron).Empty());
  ExpectSolid(sphere - octahedron, sphere.Volume(), 1e-15, "difference");
  // Lifted by 1e-12 the two are disjoint and unite; lowered by 1e-12 they overlap and unite.
  for (double dz : {1e-12, -1e-12}) {
    SCOPED_TRACE(dz);
    const Solid o = octahedron.Transformed(Transform::Translate({0, 0, dz}));
    const Solid u = sphere + o;
    ExpectSolid(u, sphere.Volume() + o.Volume() - (sphere & o).Volume(), 1e-14, "union");
    EXPECT_EQ(ComputeTopology(u.ToMesh()).components, dz > 0 ? 2u : 1u);
  }
}

TEST(CsgCoplanar, PocketFlushWithAFace) {
  // A cutter whose top is exactly the cube's top: an open pocket.
  const Solid p = kUnit - Cuboid({0.25, 0.25, 0.5}, {0.75, 0.75, 1.0});
  ExpectSolid(p, 0.875, 1e-15, "pocket");
  // Top: a square with a square hole, 8 triangles; walls 8; bottom 2; five faces 10.
  EXPECT_EQ(p.TriangleCount(), 28u);
  EXPECT_EQ(ComputeTopology(p.ToMesh()).genus, 0);
}

TEST(CsgCoplanar, CutterOnAndNearAFace) {
  // The cutter's bottom face at 1 + d, against the cube's top face at 1.
  for (double d : {0.0, 1e-9, -1e-9, 1e-12, -1e-12}) {
    SCOPED_TRACE(d);
    const Solid r = kUnit - Cuboid({0.25, 0.25, 1.0 + d}, {0.75, 0.75, 2.0});
    const double depth = d < 0 ? (1.0 - (1.0 + d)) : 0.0;
    ExpectSolid(r, 1.0 - 0.25 * depth, 1e-15, "cutter bottom near the top face");
    if (d >= 0) {
      EXPECT_EQ(r.TriangleCount(), 12u);
    }
  }
  // The cutter's top face at 1 + d: an open pocket (d >= 0) or a cavity under a lid |d| thick.
  for (double d : {0.0, 1e-9, -1e-9, 1e-12, -1e-12}) {
    SCOPED_TRACE(d);
    const Solid r = kUnit - Cuboid({0.25, 0.25, 0.5}, {0.75, 0.75, 1.0 + d});
    const double top = d < 0 ? 1.0 + d : 1.0;
    ExpectSolid(r, 1.0 - 0.25 * (top - 0.5), 1e-15, "cutter top near the top face");
    EXPECT_EQ(ComputeTopology(r.ToMesh()).components, d < 0 ? 2u : 1u);
  }
  // The same thin configurations as unions: a plate 1e-12 above the cube is separate.
  const Solid plate = Cuboid({0, 0, 1.0 + 1e-12}, {1, 1, 1.5});
  const Solid u = kUnit + plate;
  ExpectSolid(u, 1.0 + 0.5 - 1e-12, 1e-15, "union with a gap");
  EXPECT_EQ(ComputeTopology(u.ToMesh()).components, 2u);
}

TEST(CsgCoplanar, SliverResult) {
  // Two cubes overlapping by 1e-9: the intersection is a 1e-9-thin slab.
  const double x = 1.0 - 1e-9;
  const Solid b = Cuboid({x, 0, 0}, {2, 1, 1});
  const Solid i = kUnit & b;
  ExpectSolid(i, 1.0 - x, 1e-22, "slab");
  EXPECT_EQ(Intersection(kUnit, b, {BooleanEngine::kExact}).TriangleCount(), 12u);
  ExpectSolid(kUnit + b, 2.0, 1e-15, "union");
  ExpectSolid(kUnit - b, x, 1e-15, "difference");
  // A wedge: a cube cut by a plane through an edge, nearly parallel to a face.
  Mesh wedge;
  wedge.positions = {{-1, -1, 1}, {2, -1, 1}, {2, 2, 1}, {-1, 2, 1}, {-1, -1, 2}, {2, -1, 2}, {2, 2, 2}, {-1, 2, 2}};
  wedge.positions[0].z() = wedge.positions[1].z() = 1.0 - 3e-9;  // the slab's bottom tilts
  wedge.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                     {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {3, 0, 4}, {3, 4, 7}};
  const Solid w(wedge);
  const Solid cut = kUnit - w;
  // The plane z = 1 - 1e-9 (2 - y) over y in [0, 1]... removed volume: integral of 1e-9 (2 - y) - 1e-9 ... >= 0
  // for y < 2 within the cube: thickness t(y) = 3e-9 (2 - y) / 3 = 1e-9 (2 - y).
  const double removed = 1e-9 * (2.0 - 0.5);
  ExpectSolid(cut, 1.0 - removed, 1e-15, "wedge cut");
}

TEST(CsgPrecision, SmallFeaturesFarFromTheOrigin) {
  // A unit part at 1e6 with a 1e-3 slot and a 1e-3 boss.
  const double o = 1e6;
  const Solid part = Cuboid({o, o, o}, {o + 1, o + 1, o + 1});
  const double x0 = o + 0.5, x1 = o + 0.501;
  const Solid slot = Cuboid({x0, o - 1, o + 0.5}, {x1, o + 2, o + 2});
  const Solid boss = Cuboid({o + 0.2, o + 0.2, o + 1 - 0.5e-3}, {o + 0.201, o + 0.201, o + 1 + 1e-3});
  const double w = x1 - x0;  // exact (Sterbenz)
  const Solid s = part - slot;
  ExpectSolid(s, 1.0 - w * 0.5, 1e-9, "slot");
  EXPECT_EQ(ComputeTopology(s.ToMesh()).genus, 0);
  const double bw = (o + 0.201) - (o + 0.2);
  const double bh = (o + 1 + 1e-3) - (o + 1);
  const Solid t = s + boss;
  ExpectSolid(t, 1.0 - w * 0.5 + bw * bw * bh, 1e-9, "slot and boss");
  // Bounds are exact doubles.
  EXPECT_EQ(t.ToMesh().Bounds().max.z(), o + 1 + 1e-3);
}

}  // namespace
}  // namespace gestalt
