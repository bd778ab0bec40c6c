// Hidden-line drawing of 27 fused unit spheres (a 3 x 3 x 3 grid, spacing 1.5: FreeCAD's HLR
// benchmark shape, bench/freecad_hlr.py) against line lengths computed on the exact spheres.
//
// Reference, independent of the mesh and of render/: the union's lines are the spheres'
// outline circles (seen from direction d, the great circle perpendicular to d) and the circles
// where neighbouring spheres meet (radius sqrt(1 - 0.75^2), halfway between centres 1.5
// apart). Each circle is cut into kSamples arcs; an arc whose midpoint lies inside another
// sphere is not on the union's surface and not drawn; otherwise it is hidden when the ray from
// the midpoint toward the eye enters some sphere (for the spheres the point lies on: when the
// ray points inward), else visible. Lengths are of the arcs' chords projected along d; with
// kSamples = 20000 a visibility change costs at most one arc (3e-4), far below the mesh's
// error. FreeCAD 0.20's projectEx on the exact B-rep gives 75.29 visible / 186.77 hidden
// (outline + hard edges) where this reference gives 61.34 / 200.72: it calls about 14 units of
// hidden intersection circle visible (measured by bench/freecad_hlr.py; docs/BENCHMARKS.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/primitives.h"
#include "render/hidden_line.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

constexpr double kSpacing = 1.5;
constexpr int kSamples = 20000;

struct Lengths {
  double visible = 0, hidden = 0;
};

std::vector<Vec3> GridCentres(int n) {
  std::vector<Vec3> c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) c.emplace_back(kSpacing * i, kSpacing * j, kSpacing * k);
  return c;
}

// Adds the drawn length of the circle centre + r (cos t a + sin t b), which lies on the unit
// spheres `own` (indices into `centres`), seen along the unit vector d.
void AddCircle(const std::vector<Vec3>& centres, const std::vector<int>& own, const Vec3& centre, double r,
               const Vec3& a, const Vec3& b, const Vec3& d, Lengths& out) {
  auto at = [&](int i) {
    const double t = 2 * std::numbers::pi * i / kSamples;
    return Vec3(centre + r * (std::cos(t) * a + std::sin(t) * b));
  };
  Vec3 p0 = at(0);
  for (int i = 1; i <= kSamples; ++i) {
    const Vec3 p1 = at(i);
    const Vec3 m = 0.5 * (p0 + p1);
    bool onSurface = true, hidden = false;
    for (int k = 0; k < static_cast<int>(centres.size()) && onSurface; ++k) {
      const Vec3 w = m - centres[k];
      const double bk = w.dot(d), ck = w.squaredNorm() - 1.0;
      if (std::find(own.begin(), own.end(), k) != own.end()) {
        hidden = hidden || bk < -1e-12;  // leaving the surface inward
        continue;
      }
      if (ck <= 0) onSurface = false;
      const double disc = bk * bk - ck;
      if (disc > 0 && -bk + std::sqrt(disc) > 1e-12) hidden = true;  // the ray enters sphere k
    }
    const Vec3 chord = p1 - p0;
    const double projected = (chord - chord.dot(d) * d).norm();
    if (onSurface) (hidden ? out.hidden : out.visible) += projected;
    p0 = p1;
  }
}

Lengths ExactFusedSphereLines(int n, const Vec3& towardEye) {
  const std::vector<Vec3> c = GridCentres(n);
  const Vec3 d = towardEye.normalized();
  const Vec3 u = d.unitOrthogonal(), v = d.cross(u);
  Lengths out;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) AddCircle(c, {i}, c[i], 1.0, u, v, d, out);
  const double r = std::sqrt(1.0 - 0.75 * 0.75);
  for (int i = 0; i < static_cast<int>(c.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(c.size()); ++j) {
      if (std::abs((c[j] - c[i]).norm() - kSpacing) > 1e-9) continue;
      const Vec3 e = (c[j] - c[i]).normalized();
      const Vec3 a = e.unitOrthogonal(), b = e.cross(a);
      AddCircle(c, {i, j}, 0.5 * (c[i] + c[j]), r, a, b, d, out);
    }
  return out;
}

Lengths Drawn(const std::vector<ScreenSegment>& segs, double scale) {
  Lengths out;
  for (const ScreenSegment& s : segs)
    (s.kind == LineKind::kVisible ? out.visible : out.hidden) += (s.b - s.a).head<2>().norm() / scale;
  return out;
}

TEST(FusedSpheresLines, TwentySevenSpheresMatchTheExactSpheresFromThreeViews) {
  // The union at chordal 2e-3 (FreeCAD's benchmark asks OpenCASCADE for 8.7e-3). Lines of the
  // mesh lie within that of the exact curves; where a line changes between visible and hidden
  // the change moves by about the error over the sine of the angle at which the curves cross.
  // Measured (printed below): visible within 0.06%, hidden within 0.9% (hidden lines cross far
  // more often, and the mesh's hidden contours zigzag); asserted: 0.5% and 1.5%.
  const Mesh sphere = Sphere(1.0, Tolerance::Chordal(2e-3)).mesh;
  std::vector<Solid> parts;
  for (const Vec3& c : GridCentres(3)) parts.emplace_back(sphere.Transformed(Transform::Translate(c)));
  const Mesh fused = UnionAll(parts).ToMesh();
  constexpr double kScale = 100.0;
  for (const Vec3& d : {Vec3(1, 1, 1), Vec3(1, -0.4, 0.25), Vec3(-0.2, 0.7, 1)}) {
    const Camera cam = testing::ParallelCamera(Vec3::Constant(1.5), d, 800, kScale);
    const Lengths ours = Drawn(HiddenLineSegments({&fused}, cam), kScale);
    const Lengths exact = ExactFusedSphereLines(3, d);
    std::printf("view (%g, %g, %g): visible %.4f (exact %.4f, %+.3f%%), hidden %.4f (exact %.4f, %+.3f%%)\n", d.x(),
                d.y(), d.z(), ours.visible, exact.visible, 100 * (ours.visible / exact.visible - 1), ours.hidden,
                exact.hidden, 100 * (ours.hidden / exact.hidden - 1));
    EXPECT_NEAR(ours.visible, exact.visible, 0.005 * exact.visible) << d.transpose();
    EXPECT_NEAR(ours.hidden, exact.hidden, 0.015 * exact.hidden) << d.transpose();
  }
}

TEST(FusedSpheresLines, ReferenceGivesTheTwoSphereFiguresByHand) {
  // Two spheres 1.5 apart seen across their axis: each outline loses the arc inside the other
  // (half-angle acos(0.75)), so 2 (2 pi - 2 acos 0.75) is drawn, all visible; the circle where
  // they meet is seen edge-on (projected length 4 r, half of it in front). Each of the four
  // outline ends and two crease turns costs at most one sample arc.
  const Lengths two = [] {
    const std::vector<Vec3> c = {Vec3::Zero(), Vec3(kSpacing, 0, 0)};
    const Vec3 d(0, 0, 1);
    Lengths out;
    for (int i = 0; i < 2; ++i) AddCircle(c, {i}, c[i], 1.0, Vec3::UnitX(), Vec3::UnitY(), d, out);
    const double r = std::sqrt(1.0 - 0.75 * 0.75);
    AddCircle(c, {0, 1}, Vec3(0.75, 0, 0), r, Vec3::UnitY(), Vec3::UnitZ(), d, out);
    return out;
  }();
  const double r = std::sqrt(1.0 - 0.75 * 0.75);
  const double arc = 2 * std::numbers::pi / kSamples;
  EXPECT_NEAR(two.visible, 2 * (2 * std::numbers::pi - 2 * std::acos(0.75)) + 2 * r, 6 * arc);
  EXPECT_NEAR(two.hidden, 2 * r, 2 * arc);
}

}  // namespace
}  // namespace gestalt
