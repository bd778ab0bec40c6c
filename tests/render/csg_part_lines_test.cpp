// Hidden-line drawing of a CSG part read from OpenSCAD's .csg: a sphere (r = 10) minus three
// cylinders (r = 4) along the axes, at $fn 32, 64, 128 and 256, against line lengths computed
// on the exact solid; and the property that the drawing does not depend on how a planar facet
// is split into triangles.
//
// Reference, independent of the mesh and of render/: the part's lines are the sphere's outline
// (the great circle perpendicular to the view direction d), the rims where the sphere meets a
// cylinder (circles of radius 4 at +-sqrt(84) along the axis), the curves where two cylinders
// meet (p_i = +-r cos t, p_j = r cos t, p_k = r sin t) and the contour generators of the
// cylinders (where the wall's normal is perpendicular to d). Each is cut into kSamples pieces;
// a piece whose midpoint is not on the solid's surface (inside a cylinder or outside the
// sphere) is not drawn; otherwise it is hidden when the ray from the midpoint toward the eye
// runs through material (inside the sphere, outside all cylinders) for more than kRayEps,
// else visible. Lengths are of the chords projected along d.
//
// Before facets (render/internal/mesh_view.h) the boolean's slivers along the cylinder walls
// (heights of 1e-16) made spurious creases and silhouettes: at $fn = 128 from the iso view the
// visible length was 18% too long (bundles of generators inside the top hole).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "io/csg_reader.h"
#include "kernel/csg/solid.h"
#include "render/bvh.h"
#include "render/hidden_line.h"
#include "tests/render/vector_reference_test.h"

namespace gestalt {
namespace {

constexpr double kR = 10.0, kr = 4.0;
constexpr int kSamples = 20000;
constexpr double kRayEps = 1e-5;  // a tangent ray's rounding gives runs of ~4e-7

// The part as OpenSCAD 2021.01 exports it (openscad -o part.csg of the three-cylinder .scad).
std::string PartCsg(int fn) {
  const std::string f = "$fn = " + std::to_string(fn) + ", $fa = 12, $fs = 2";
  return "difference() {\n\tsphere(" + f + ", r = 10);\n\tcylinder(" + f +
         ", h = 30, r1 = 4, r2 = 4, center = true);\n"
         "\tmultmatrix([[1, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]]) {\n\t\tcylinder(" + f +
         ", h = 30, r1 = 4, r2 = 4, center = true);\n\t}\n"
         "\tmultmatrix([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]) {\n\t\tcylinder(" + f +
         ", h = 30, r1 = 4, r2 = 4, center = true);\n\t}\n}\n";
}

Mesh Part(int fn) {
  const CsgDesign design = ReadCsgDesignFromMemory(PartCsg(fn), "part.csg", ".");
  return EvaluateCsgDesign(design, "part.csg").ToMesh();
}

struct Lengths {
  double visible = 0, hidden = 0;
};

// Squared distance of p from the axis i.
double AxisDistance2(const Vec3& p, int i) { return p.squaredNorm() - p[i] * p[i]; }

// On the solid's surface, for a point on one of the curves (on a sphere or cylinder by
// construction): inside the closed sphere and outside the open cylinders.
bool OnSurface(const Vec3& p) {
  if (p.squaredNorm() > kR * kR * (1 + 1e-12)) return false;
  for (int i = 0; i < 3; ++i)
    if (AxisDistance2(p, i) < kr * kr * (1 - 1e-12)) return false;
  return true;
}

// The interval of s where |q + s e|^2 < c (q, e already projected), or an empty one.
std::pair<double, double> QuadraticInterval(const Vec3& q, const Vec3& e, double c) {
  const double a = e.squaredNorm(), b = q.dot(e), cc = q.squaredNorm() - c;
  if (a <= 0) return cc < 0 ? std::make_pair(-HUGE_VAL, HUGE_VAL) : std::make_pair(1.0, 0.0);
  const double disc = b * b - a * cc;
  if (disc <= 0) return {1.0, 0.0};
  const double r = std::sqrt(disc);
  return {(-b - r) / a, (-b + r) / a};
}

// The ray p + s d (s > kRayEps) runs through material for more than kRayEps: inside the
// sphere and outside every cylinder (a ray grazing a cylinder wall at distance r, within
// 1e-9 relative, runs along the surface, not through material).
bool RayHidden(const Vec3& p, const Vec3& d) {
  auto [s0, s1] = QuadraticInterval(p, d, kR * kR);
  s0 = std::max(s0, kRayEps);
  if (s1 - s0 <= kRayEps) return false;
  std::vector<std::pair<double, double>> holes;
  for (int i = 0; i < 3; ++i) {
    Vec3 q = p, e = d;
    q[i] = 0;
    e[i] = 0;
    holes.push_back(QuadraticInterval(q, e, kr * kr * (1 + 1e-9)));
  }
  std::sort(holes.begin(), holes.end());
  double at = s0;
  for (const auto& [h0, h1] : holes) {
    if (h1 <= h0) continue;
    if (h0 > at + kRayEps && std::min(h0, s1) - at > kRayEps) return true;
    at = std::max(at, h1);
    if (at >= s1) return false;
  }
  return s1 - at > kRayEps;
}

// Adds the drawn length of the curve at(u), u in [0, 1], seen along d.
template <typename Curve>
void AddCurve(Curve&& at, const Vec3& d, Lengths& out) {
  Vec3 p0 = at(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const Vec3 p1 = at(double(k) / kSamples);
    const Vec3 m = at((k - 0.5) / kSamples);
    const Vec3 chord = p1 - p0;
    if (OnSurface(m)) (RayHidden(m, d) ? out.hidden : out.visible) += (chord - chord.dot(d) * d).norm();
    p0 = p1;
  }
}

// The exact lines by family: the sphere's outline, the rims, the cylinders' contour
// generators, the curves where two cylinders meet.
struct PartLines {
  Lengths outline, rims, generators, crossings;
  Lengths Total() const {
    return {outline.visible + rims.visible + generators.visible + crossings.visible,
            outline.hidden + rims.hidden + generators.hidden + crossings.hidden};
  }
};

PartLines ExactPartLines(const Vec3& towardEye) {
  const Vec3 d = towardEye.normalized();
  const double h = std::sqrt(kR * kR - kr * kr);
  const double tau = 2 * std::numbers::pi;
  PartLines out;
  const Vec3 u = d.unitOrthogonal(), v = d.cross(u);
  AddCurve([&](double s) { return Vec3(kR * (std::cos(tau * s) * u + std::sin(tau * s) * v)); }, d, out.outline);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const Vec3 ej = Vec3::Unit(j), ek = Vec3::Unit(k), ei = Vec3::Unit(i);
    for (double side : {-1.0, 1.0})  // the rims
      AddCurve([&](double s) { return Vec3(side * h * ei + kr * (std::cos(tau * s) * ej + std::sin(tau * s) * ek)); }, d,
               out.rims);
    // The contour generators: n(t) = cos t ej + sin t ek with n . d = 0.
    if (d[j] == 0 && d[k] == 0) continue;  // seen end-on: every generator, of length 0
    const double t0 = std::atan2(-d[j], d[k]);
    for (double t : {t0, t0 + std::numbers::pi}) {
      const Vec3 foot = kr * (std::cos(t) * ej + std::sin(t) * ek);
      AddCurve([&](double s) { return Vec3(foot + (2 * s - 1) * h * ei); }, d, out.generators);
    }
  }
  for (int i = 0; i < 3; ++i)  // cylinder i meets cylinder j = i + 1: p_i = +-r cos t
    for (double side : {-1.0, 1.0}) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      AddCurve([&](double s) {
        Vec3 p;
        p[i] = side * kr * std::cos(tau * s);
        p[j] = kr * std::cos(tau * s);
        p[k] = kr * std::sin(tau * s);
        return p;
      }, d, out.crossings);
    }
  return out;
}

Lengths Drawn(const std::vector<ScreenSegment>& segs, double scale) {
  Lengths out;
  for (const ScreenSegment& s : segs)
    (s.kind == LineKind::kVisible ? out.visible : out.hidden) += (s.b - s.a).head<2>().norm() / scale;
  return out;
}

// A parallel camera from direction d, the part (radius 10) wholly between near and far.
Camera PartCamera(const Vec3& d, int size, double pixelsPerUnit) {
  const Vec3 dir = d.normalized();
  const double half = size / (2.0 * pixelsPerUnit);
  Camera c = Camera::LookAt(40.0 * dir, Vec3::Zero(), std::abs(dir.z()) > 0.9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  c.Orthographic(half, half, 1.0, 80.0).Viewport(size, size);
  return c;
}

// General views: no hole's mouth is near tangency with the outline (where the outline plane
// meets a mouth's plane at a distance from its centre close to r, the outline dips into the
// mouth by less than the facets resolve: (0.3, -1, 0.45) dips 0.05 into the bottom mouth and
// the mesh's outline misses the dip, 1% of the visible length).
const Vec3 kViews[] = {Vec3(1, -1, 1), Vec3(1, -0.4, 0.25), Vec3(-0.2, 0.7, 1), Vec3(0.6, -1, 0.3)};

// How far the outline plane is from tangency with the nearest mouth circle.
double MouthMargin(const Vec3& towardEye) {
  const Vec3 d = towardEye.normalized();
  const double h = std::sqrt(kR * kR - kr * kr);
  double margin = INFINITY;
  for (int i = 0; i < 3; ++i) margin = std::min(margin, std::abs(h * std::abs(d[i]) / std::sqrt(1 - d[i] * d[i]) - kr));
  return margin;
}
constexpr double kScale = 30.0;

TEST(CsgPartLines, ReferenceGivesTheFiguresByHandSeenDownTheZAxis) {
  // Given the view straight down z: the outline circle (z = 0, radius 10) loses the four arcs
  // inside the x and y holes (|y| < 4, |x| < 4), 2 asin(0.4) each, and is visible (its rays
  // touch the sphere only there). Every rim is visible: the top one's rays leave through the
  // hole, the bottom one's graze the wall, the x and y rims' rays graze their mouths' planes
  // (which touch the material only along the rims); those project to segments of length 8,
  // run twice. The x and y cylinders' contour generators are
  // the lines y = +-4, z = 0 (resp. x = +-4) where they are outside the other holes, 4 <= |x|
  // <= sqrt(84): 8 pieces, all under material. A visibility change costs one sample arc.
  const PartLines exact = ExactPartLines(Vec3(0, 0, 1));
  const double h = std::sqrt(kR * kR - kr * kr);
  const double arc = 2 * std::numbers::pi * kR / kSamples;
  EXPECT_NEAR(exact.outline.visible, kR * (2 * std::numbers::pi - 8 * std::asin(kr / kR)), 8 * arc);
  EXPECT_NEAR(exact.outline.hidden, 0.0, 1e-12);
  EXPECT_NEAR(exact.rims.visible, 2 * 2 * std::numbers::pi * kr + 4 * 2 * 2 * kr, 1e-6);
  EXPECT_NEAR(exact.rims.hidden, 0.0, 1e-12);
  EXPECT_NEAR(exact.generators.hidden, 8 * (h - kr), 16 * 2 * h / kSamples);
  EXPECT_NEAR(exact.generators.visible, 0.0, 1e-12);
}

TEST(CsgPartLines, MatchTheExactSolidAtEverySegmentCountAndView) {
  // Lines of the mesh lie on the polygonal part; the sphere's outline zigzags over the facets,
  // rims and curves are chords of the exact ones; where a line changes between visible and
  // hidden the change moves by about the facets' error over the sine of the crossing angle.
  // Measured (printed below): visible within 0.25% at every $fn, hidden within 0.98% at 32,
  // 0.32% at 64, 0.24% at 128 and 0.07% at 256; asserted 0.4% for visible and
  // 1.2% x 32 / fn + 0.2% for hidden lines.
  for (const Vec3& d : kViews) ASSERT_GT(MouthMargin(d), 0.4) << d.transpose();
  for (int fn : {32, 64, 128, 256}) {
    const Mesh part = Part(fn);
    for (const Vec3& d : kViews) {
      const Camera cam = PartCamera(d, 800, kScale);
      const Lengths ours = Drawn(HiddenLineSegments({&part}, cam), kScale);
      const Lengths exact = ExactPartLines(d).Total();
      std::printf("fn %3d view (%5.2f, %5.2f, %5.2f): visible %8.3f (exact %8.3f, %+.3f%%), hidden %8.3f (exact %8.3f, %+.3f%%)\n",
                  fn, d.x(), d.y(), d.z(), ours.visible, exact.visible, 100 * (ours.visible / exact.visible - 1),
                  ours.hidden, exact.hidden, 100 * (ours.hidden / exact.hidden - 1));
      EXPECT_NEAR(ours.visible, exact.visible, 0.004 * exact.visible) << "fn " << fn << " view " << d.transpose();
      EXPECT_NEAR(ours.hidden, exact.hidden, (0.012 * 32 / fn + 0.002) * exact.hidden) << "fn " << fn << " view " << d.transpose();
    }
  }
}

TEST(CsgPartLines, EveryPieceAgreesWithTheBvhRayCast) {
  // Given the part at $fn = 128 and 256 from the four views, when drawn with hidden pieces,
  // then samples along every piece (every 2 px, off a 1-pixel band round the other edges) are
  // hidden exactly where a ray toward the eye meets the mesh (render/bvh.h). Measured: printed.
  for (int fn : {128, 256}) {
    const Mesh part = Part(fn);
    const TriangleBvh bvh({&part});
    for (const Vec3& d : kViews) {
      const Camera cam = PartCamera(d, 800, kScale);
      const Vec3 toEye = 100.0 * d.normalized();
      const testing::Agreement r = testing::CheckAgainst({&part}, cam, HiddenLineSegments({&part}, cam),
                                                         [&](const Vec3& p) { return bvh.Any(p, toEye, 1e-7, 1.0); });
      std::printf("fn %d view (%5.2f, %5.2f, %5.2f): %d of %d samples agree\n", fn, d.x(), d.y(), d.z(), r.agree, r.total);
      EXPECT_GT(r.total, 1000);
      EXPECT_GE(r.Ratio(), 0.995) << "fn " << fn << " view " << d.transpose();
    }
  }
}

}  // namespace
}  // namespace gestalt

