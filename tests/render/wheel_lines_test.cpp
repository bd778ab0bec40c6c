// Total visible line length of standard scenes against an independent reference: the wheel of
// examples/wheel.cpp (one mesh, as the example draws it, and as a Scene of instanced parts with
// their intersection lines) and two interpenetrating cylinders.
//
// Reference: every drawn 3D edge is sampled every 0.25 px of its projection and each sample is
// ray-cast toward the eye against every triangle (tests/render/vector_reference_test.h,
// PointHidden); the visible length is the projected length times the visible fraction. For the
// one-mesh wheel even the edge list is built independently (cube edges from the transforms, hub
// rims and silhouette from the cylinder's segment count), so nothing of render/edges.cpp is
// used; for the scenes with intersection curves the edges come from FeatureEdges and only the
// visibility is independent. Tolerance: each change between visible and hidden costs at most one
// sample spacing, so lengths agree within 0.5% (measured: see the printed figures).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "kernel/core/transform_stack.h"
#include "kernel/mesh/primitives.h"
#include "kernel/scene/scene.h"
#include "render/edges.h"
#include "render/hidden_line.h"
#include "render/scene_render.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

constexpr int kSpokes = 16;
constexpr double kHubRadius = 0.15, kHubHeight = 0.3, kHubTolerance = 1e-3;
const double kTyreLength = 2 * 1.075 * std::tan(std::numbers::pi / kSpokes);

// The unit-cube transforms of examples/wheel.cpp: spoke, tyre piece, spoke, ...
std::vector<Transform> WheelCubeTransforms() {
  std::vector<Transform> out;
  TransformStack stack;
  for (int k = 0; k < kSpokes; ++k) {
    stack.RotateDegrees(360.0 / kSpokes, {0, 0, 1});
    stack.Push();
    stack.Translate({0, 0.5, 0});
    stack.Scale({0.02, 1.0, 0.02});
    out.push_back(stack.Top());
    stack.Pop();
    stack.Push();
    stack.Translate({0, 1.0, 0});
    stack.Scale({kTyreLength, 0.15, 0.1});
    out.push_back(stack.Top());
    stack.Pop();
  }
  return out;
}

// The wheel exactly as examples/wheel.cpp builds it: one mesh of overlapping closed shells.
Mesh WheelMesh() {
  const Mesh unitCube = Box({1, 1, 1}, true);
  Mesh wheel = Cylinder(kHubRadius, kHubHeight, Tolerance::Chordal(kHubTolerance), true).mesh;
  for (const Transform& t : WheelCubeTransforms()) wheel.Append(unitCube.Transformed(t));
  return wheel;
}

// A drawn edge and the parts (shells or objects) it lies on.
struct Edge3 {
  Vec3 a, b;
  int owner = 0, owner2 = -1;
};

// Part (shell or object) of every triangle of every object, in order.
using Owners = std::vector<int>;

// The drawn edges of the one-mesh wheel from `towardEye` (parallel view), built from the
// construction: 12 edges per cube; the hub's two rim polygons (n segments, the smallest n with
// r (1 - cos(pi / n)) <= tolerance, vertex 0 at angle 0) and the vertical side edges between a
// side face facing the eye and one facing away.
std::vector<Edge3> WheelEdges(const Vec3& towardEye) {
  std::vector<Edge3> edges;
  int shell = 0;  // the hub; cubes are shells 1, 2, ...
  for (const Transform& t : WheelCubeTransforms()) {
    ++shell;
    for (int i = 0; i < 8; ++i)
      for (int axis = 0; axis < 3; ++axis) {
        if (i & (1 << axis)) continue;
        auto corner = [](int bits) { return Vec3((bits & 1) ? 0.5 : -0.5, (bits & 2) ? 0.5 : -0.5, (bits & 4) ? 0.5 : -0.5); };
        edges.push_back({t.Point(corner(i)), t.Point(corner(i | (1 << axis))), shell});
      }
  }
  int n = 3;
  while (kHubRadius * (1 - std::cos(std::numbers::pi / n)) > kHubTolerance) ++n;
  const double h = 0.5 * kHubHeight;
  auto rim = [&](int k, double z) {
    const double a = 2 * std::numbers::pi * k / n;
    return Vec3(kHubRadius * std::cos(a), kHubRadius * std::sin(a), z);
  };
  for (int k = 0; k < n; ++k) {
    edges.push_back({rim(k, -h), rim(k + 1, -h)});
    edges.push_back({rim(k, h), rim(k + 1, h)});
    auto facing = [&](double angle) { return std::cos(angle) * towardEye.x() + std::sin(angle) * towardEye.y() > 0; };
    const double step = 2 * std::numbers::pi / n;
    if (facing((k - 0.5) * step) != facing((k + 0.5) * step)) edges.push_back({rim(k, -h), rim(k, h)});
  }
  return edges;
}

// Shells of the one-mesh wheel: hub triangles first, then 12 per cube.
Owners WheelShells(const Mesh& wheel) {
  const std::size_t hub = wheel.TriangleCount() - 12 * WheelCubeTransforms().size();
  Owners owners(wheel.TriangleCount(), 0);
  for (std::size_t t = hub; t < owners.size(); ++t) owners[t] = 1 + static_cast<int>((t - hub) / 12);
  return owners;
}

// Drawn edges of several objects (from FeatureEdges); owners are the objects.
std::vector<Edge3> DrawnEdges(const std::vector<const Mesh*>& objects, const Camera& camera, bool intersections) {
  std::vector<Edge3> edges;
  for (const FeatureEdge& e : FeatureEdges(objects, camera)) {
    if (!intersections && e.edgeClass == EdgeClass::kIntersection) continue;
    edges.push_back({e.a, e.b, static_cast<int>(e.faceObjects[0]), e.faces[1] == kNoFace ? -1 : static_cast<int>(e.faceObjects[1])});
  }
  return edges;
}

Owners ObjectOwners(const std::vector<const Mesh*>& objects) {
  Owners owners;
  for (std::size_t o = 0; o < objects.size(); ++o) owners.insert(owners.end(), objects[o]->TriangleCount(), static_cast<int>(o));
  return owners;
}

// Distance from p to segment uv.
double SegmentDistance3(const Vec3& p, const Vec3& u, const Vec3& v) {
  const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
  return (u + t * (v - u) - p).norm();
}

// Distance from p to triangle abc.
double TriangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() == 0) return INFINITY;
  const Vec3 q = p - n.dot(p - a) / n.squaredNorm() * n;  // projection into the plane
  const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 && n.dot((a - c).cross(q - c)) >= 0;
  if (inside) return (p - q).norm();
  return std::min({SegmentDistance3(p, a, b), SegmentDistance3(p, b, c), SegmentDistance3(p, c, a)});
}

struct Lengths {
  double visible = 0, hidden = 0;
  double ambiguous = 0;  // reference only: samples touching another part (within 1e-9)
};

// The edges with one copy of each (undirected, bit-identical end points): the renderer welds
// vertices by exact position, so it draws such an edge once.
std::vector<Edge3> Deduplicated(std::vector<Edge3> edges) {
  auto key = [](const Edge3& e) {
    std::array<double, 6> k{e.a.x(), e.a.y(), e.a.z(), e.b.x(), e.b.y(), e.b.z()};
    if (std::lexicographical_compare(k.begin() + 3, k.end(), k.begin(), k.begin() + 3)) {
      std::rotate(k.begin(), k.begin() + 3, k.end());
    }
    return k;
  };
  std::sort(edges.begin(), edges.end(), [&](const Edge3& x, const Edge3& y) { return key(x) < key(y); });
  edges.erase(std::unique(edges.begin(), edges.end(), [&](const Edge3& x, const Edge3& y) { return key(x) == key(y); }), edges.end());
  return edges;
}

// The reference: ray-cast samples every `spacing` pixels along each edge's projection. A
// sample lying (within 1e-9) on a triangle of a part the edge does not belong to is ambiguous
// (touching parts: which one is in front is decided by the last bit of rounding) and counted
// apart; an edge given twice with the same end points is counted once (the renderer welds it).
Lengths ReferenceLengths(const std::vector<const Mesh*>& objects, const Owners& owners, const Camera& camera,
                         std::vector<Edge3> edges, double spacing = 0.25) {
  edges = Deduplicated(std::move(edges));
  struct Tri {
    Vec3 a, b, c;
    BBox box;
    int owner;
  };
  std::vector<Tri> tris;
  std::size_t k = 0;
  for (const Mesh* m : objects)
    for (const Triangle& t : m->triangles) {
      Tri tri{m->positions[t[0]], m->positions[t[1]], m->positions[t[2]], {}, owners[k++]};
      tri.box.Add(tri.a), tri.box.Add(tri.b), tri.box.Add(tri.c);
      tri.box.min.array() -= 1e-9;
      tri.box.max.array() += 1e-9;
      tris.push_back(tri);
    }
  Lengths out;
  for (const Edge3& e : edges) {
    const double len = (camera.ToPixel(e.b) - camera.ToPixel(e.a)).head<2>().norm();
    if (len < 1e-9) continue;
    const int n = std::max(1, static_cast<int>(std::ceil(len / spacing)));
    int visible = 0, hidden = 0;
    for (int i = 0; i < n; ++i) {
      const Vec3 p = e.a + ((i + 0.5) / n) * (e.b - e.a);  // parallel camera: uniform in screen too
      bool touches = false;
      for (const Tri& t : tris) {
        if (t.owner == e.owner || t.owner == e.owner2 || !t.box.Contains(p)) continue;
        if (TriangleDistance(p, t.a, t.b, t.c) >= 1e-9) continue;
        // Lying inside a coplanar face of another part is no ambiguity: coplanar faces hide
        // nothing (the renderer's rule, and the ray cast ignores hits at t = 0).
        const Vec3 n = (t.b - t.a).cross(t.c - t.a).normalized();
        const bool inPlane = std::abs(n.dot((e.b - e.a).normalized())) < 1e-9;
        const double toBorder = std::min({SegmentDistance3(p, t.a, t.b), SegmentDistance3(p, t.b, t.c),
                                          SegmentDistance3(p, t.c, t.a)});
        if (inPlane && toBorder > 1e-9) continue;
        touches = true;
        break;
      }
      if (touches) continue;
      (testing::PointHidden(objects, camera, p) ? hidden : visible) += 1;
    }
    out.visible += len * visible / n;
    out.hidden += len * hidden / n;
    out.ambiguous += len * (n - visible - hidden) / n;
  }
  return out;
}

Lengths DrawnLengths(const std::vector<const Mesh*>& objects, const Camera& camera, bool intersections = true) {
  Lengths out;
  for (const ScreenSegment& s : HiddenLineSegments(objects, camera)) {
    if (!intersections && s.edgeClass == EdgeClass::kIntersection) continue;
    (s.kind == LineKind::kVisible ? out.visible : out.hidden) += (s.b - s.a).head<2>().norm();
  }
  return out;
}

// Drawn within 0.5% of the reference, where ambiguous samples may have gone either way.
void ExpectAgree(const Lengths& drawn, const Lengths& ref, const char* what) {
  std::printf("%s: visible %.2f px (reference %.2f), hidden %.2f px (reference %.2f), ambiguous %.2f px\n", what,
              drawn.visible, ref.visible, drawn.hidden, ref.hidden, ref.ambiguous);
  EXPECT_GE(drawn.visible, ref.visible * 0.995) << what;
  EXPECT_LE(drawn.visible, (ref.visible + ref.ambiguous) * 1.005) << what;
  EXPECT_GE(drawn.hidden, ref.hidden * 0.995) << what;
  EXPECT_LE(drawn.hidden, (ref.hidden + ref.ambiguous) * 1.005) << what;
}

TEST(WheelLines, OneMeshWheelMatchesTheConstructedEdgesRayCast) {
  // Given the wheel as the example builds it, from near-iso and from a low oblique view (not
  // exactly iso: from (1, -1, 1) the faces of the 45-degree spokes are edge-on, and the two
  // long edges of an edge-on face project onto one line, one visible, one hidden), when drawn
  // hidden-line, then the visible and hidden lengths agree with the independent reference.
  const Mesh wheel = WheelMesh();
  for (const Vec3& d : {Vec3(1, -1.2, 0.9), Vec3(0.3, -1, 0.45)}) {
    const Camera cam = testing::ParallelCamera(Vec3::Zero(), d, 600, 250);
    const std::vector<Edge3> mine = WheelEdges(d.normalized());
    // The constructed edge list is the renderer's, as a set of lengths.
    double mine3d = 0, theirs3d = 0;
    for (const Edge3& e : Deduplicated(mine)) mine3d += (e.b - e.a).norm();
    for (const Edge3& e : DrawnEdges({&wheel}, cam, true)) theirs3d += (e.b - e.a).norm();
    EXPECT_NEAR(mine3d, theirs3d, 1e-9 * mine3d);
    ExpectAgree(DrawnLengths({&wheel}, cam), ReferenceLengths({&wheel}, WheelShells(wheel), cam, mine), "one-mesh wheel");
  }
}

TEST(WheelLines, SceneWheelWithIntersectionLinesMatchesTheRayCast) {
  // Given the wheel as a Scene (one unit cube instanced 32 times under TransformStack
  // transforms, the hub a cylinder tessellated for the view), then its parts are separate
  // objects, their intersection lines are drawn, and the lengths agree with the reference.
  Scene scene;
  const ShapePtr cube = MeshShape(Box({1, 1, 1}, true));
  scene.Add(CylinderShape(kHubRadius, kHubHeight, true), Transform(), "hub");
  const std::vector<Transform> parts = WheelCubeTransforms();
  for (std::size_t i = 0; i < parts.size(); ++i) scene.Add(cube, parts[i], (i % 2 ? "tyre-" : "spoke-") + std::to_string(i / 2));
  const Camera cam = testing::ParallelCamera(Vec3::Zero(), {1, -1.2, 0.9}, 600, 250);
  const SceneMeshes m = TessellateForView(scene, cam);
  ASSERT_EQ(m.meshes.size(), 33u);
  EXPECT_EQ(m.tessellations, 2u);  // the hub and the one cube
  const std::vector<const Mesh*> objects = m.Objects();
  double intersections = 0;
  for (const FeatureEdge& e : FeatureEdges(objects, cam))
    if (e.edgeClass == EdgeClass::kIntersection) intersections += (e.b - e.a).norm();
  EXPECT_GT(intersections, 1.0);  // spokes through hub and tyre, tyre pieces through each other
  // Some intersection pieces run along a tyre piece's own edge (its top face meets the next
  // piece's end face there, the top facing the eye, the end away): they are visible.
  ExpectAgree(DrawnLengths(objects, cam), ReferenceLengths(objects, ObjectOwners(objects), cam, DrawnEdges(objects, cam, true)),
              "scene wheel with intersection lines");
}

TEST(WheelLines, InterpenetratingCylindersMatchTheRayCast) {
  // Given two perpendicular cylinders of radius 0.5 through each other (a Steinmetz cross) as
  // a scene, from two views, then the drawn lengths agree with the reference.
  Scene scene;
  const ShapePtr cylinder = CylinderShape(0.5, 3.0, true);
  scene.Add(cylinder, Transform(), "upright");
  scene.Add(cylinder, Transform::RotateDegrees(90, {1, 0, 0}), "lying");
  for (const Vec3& d : {Vec3(1, -1.5, 0.8), Vec3(-0.4, -1, 0.3)}) {
    const Camera cam = testing::ParallelCamera(Vec3::Zero(), d, 500, 120);
    const SceneMeshes m = TessellateForView(scene, cam);
    const std::vector<const Mesh*> objects = m.Objects();
    ExpectAgree(DrawnLengths(objects, cam), ReferenceLengths(objects, ObjectOwners(objects), cam, DrawnEdges(objects, cam, true)), "cylinders");
  }
}

}  // namespace
}  // namespace gestalt
