// Hard case: sweeps along paths with inflection points and torsion. Rotation-minimizing frames
// show no flip (the frame twist between samples stays small); Frenet frames flip by ~π at the
// inflection of the same path. A near-cusp between two curvature samples is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/closest_point.h"
#include "kernel/curve/conic.h"
#include "kernel/curve/interpolate.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/internal/path_curvature.h"
#include "kernel/surface/sweep.h"

namespace gestalt {
namespace {

std::vector<double> Params(int n) {
  std::vector<double> u;
  for (int i = 0; i <= n; ++i) u.push_back(static_cast<double>(i) / n);
  return u;
}

TEST(SurfaceSweep, InflectionRmfDoesNotFlipFrenetDoes) {
  // A planar S: curvature changes sign in the middle (an inflection).
  const Nurbs<3> s = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(3, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, -1, 0), Vec3(3, 0, 0)}));
  const auto rmf = RotationMinimizingFrames(s, Params(400));
  const auto frenet = FrenetFrames(s, Params(401));
  EXPECT_LT(MaxFrameTwist(rmf), 1e-3);
  EXPECT_GT(MaxFrameTwist(frenet), 3.0);  // the flip
  // The RMF of a planar curve keeps its normal perpendicular to the plane if it starts so.
  const auto up = RotationMinimizingFrames(s, Params(400), Vec3(0, 0, 1));
  for (const Frame& f : up) ASSERT_NEAR(std::abs(f.normal.z()), 1.0, 1e-9);
  const Tessellated t = Sweep(Circle(Vec2(0, 0), 0.1), s, {.tolerance = Tolerance::Chordal(2e-3)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
}

TEST(SurfaceSweep, TorsionRmfTwistIsSmall) {
  // A space curve with inflection and torsion (non-planar S), and a helix-like spring.
  const Nurbs<3> c = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(
      3, {Vec3(0, 0, 0), Vec3(1, 1, 0.5), Vec3(2, -1, 1.0), Vec3(3, 0, 0.2), Vec3(4, 1, 1.5)}));
  const auto rmf = RotationMinimizingFrames(c, Params(500));
  EXPECT_LT(MaxFrameTwist(rmf), 2e-3);
  for (const Frame& f : rmf) {
    ASSERT_NEAR(f.normal.norm(), 1.0, 1e-12);
    ASSERT_NEAR(f.normal.dot(f.tangent), 0.0, 1e-12);
  }
  const Tessellated t = Sweep(Circle(Vec2(0, 0), 0.15), c, {.tolerance = Tolerance::Chordal(2e-3)});
  EXPECT_TRUE(Validate(t.mesh).ValidSolid());
}

// The helix (cos t, sin t, c t), t in [0, 4π], as a C2 cubic spline through 401 of its points
// (chord-length parameters, clamped with the exact unit tangents): within ~1e-9 of the helix.
constexpr double kPitch = 0.25;
Vec3 Helix(double t) { return Vec3(std::cos(t), std::sin(t), kPitch * t); }
Nurbs<3> HelixPath() {
  std::vector<Vec3> pts;
  for (int i = 0; i <= 400; ++i) pts.push_back(Helix(4 * std::numbers::pi * i / 400));
  const double speed = std::hypot(1.0, kPitch);
  CubicSplineOptions<3> o{.end = SplineEnd::kClamped, .startTangent = Vec3(0, 1, kPitch) / speed,
                          .endTangent = Vec3(0, 1, kPitch) / speed};
  return Nurbs<3>::FromBSpline(InterpolateCubicSpline(pts, o).ToBSpline());
}

// Points on the side triangles (face id 0), a barycentric grid of 4 steps per edge (the tube
// tests look at every 7th).
std::vector<Vec3> SidePoints(const Mesh& m) {
  std::vector<Vec3> pts;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (m.faceIds[f] != 0) continue;
    const Triangle& t = m.triangles[f];
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; i + j <= 4; ++j)
        pts.push_back((1 - i / 4.0 - j / 4.0) * m.positions[t[0]] + i / 4.0 * m.positions[t[1]] + j / 4.0 * m.positions[t[2]]);
  }
  return pts;
}

// A tube of radius r about a path, measured both ways against the exact tube: a point's
// distance from it is |dist(point, path) − r| (whatever the frames).
void ExpectTubeWithinBound(const Nurbs<3>& path, double r, const SweepOptions& o, const char* what) {
  const auto t0 = std::chrono::steady_clock::now();
  const Tessellated t = Sweep(Circle(Vec2(0, 0), r), path, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // dist(point, path): the exact closest point on the polynomial pieces next to the nearest of
  // 64 samples per piece (the path's pieces are polynomial: unit weights).
  std::vector<Bezier<3>> pieces;
  for (const auto& piece : path.BezierPieces()) {
    std::vector<Vec3> cp;
    for (const Vec4& h : piece.homogeneous.ControlPoints()) cp.push_back(h.head<3>() / h.w());
    pieces.emplace_back(cp);
  }
  std::vector<std::pair<Vec3, std::size_t>> samples;
  for (std::size_t i = 0; i < pieces.size(); ++i)
    for (int k = 0; k < 64; ++k) samples.emplace_back(pieces[i].Evaluate(k / 64.0), i);
  // The mesh's triangles come ring by ring, so the nearest sample is searched near the last one
  // (a window of +-512 samples; all of them for the first point).
  std::size_t best = 0;
  bool first = true;
  auto distToPath = [&](const Vec3& p) {
    const std::size_t count = samples.size();
    const std::size_t from = first ? 0 : best + count - std::min<std::size_t>(512, count / 2), span = first ? count : 1024;
    first = false;
    std::size_t found = best;
    for (std::size_t s = 0; s < span; ++s) {
      const std::size_t c = (from + s) % count;
      if ((samples[c].first - p).squaredNorm() < (samples[found].first - p).squaredNorm()) found = c;
    }
    best = found;
    double d = 1e300;
    const std::size_t i = samples[best].second, m = pieces.size();
    for (std::size_t j : {(i + m - 1) % m, i, (i + 1) % m}) d = std::min(d, ClosestPoint(pieces[j], p).distance);
    return d;
  };
  double meshToSurface = 0.0;
  const std::vector<Vec3> side = SidePoints(t.mesh);
  for (std::size_t q = 0; q < side.size(); q += 7) meshToSurface = std::max(meshToSurface, std::abs(distToPath(side[q]) - r));
  std::vector<Vec3> exact;
  const auto [a, b] = path.Domain();
  std::vector<double> u;
  for (int i = 0; i <= 600; ++i) u.push_back(a + (b - a) * i / 600.0);
  for (const Frame& f : RotationMinimizingFrames(path, u))
    for (int k = 0; k < 64; ++k) {
      const double phi = 2 * std::numbers::pi * k / 64;
      exact.push_back(f.origin + r * (std::cos(phi) * f.normal + std::sin(phi) * f.binormal));
    }
  double surfaceToMesh = 0.0;
  for (double d : PointDistances(exact, t.mesh)) surfaceToMesh = std::max(surfaceToMesh, d);
  std::printf("%-24s tol %.0e triangles %7zu time %.3f s bound %.3e mesh->surf %.3e surf->mesh %.3e\n", what,
              o.tolerance.chordal, t.mesh.TriangleCount(), seconds, t.chordalError, meshToSurface, surfaceToMesh);
  EXPECT_LE(t.chordalError, o.tolerance.chordal) << what;
  EXPECT_LE(meshToSurface, t.chordalError) << what;
  EXPECT_LE(surfaceToMesh, t.chordalError) << what;
  EXPECT_GE(std::max(meshToSurface, surfaceToMesh), 0.1 * t.chordalError) << what;  // not absurdly loose
}

TEST(SurfaceSweep, TubeAlongHelixWithinBoundBothWays) {
  // Given a circle swept along a helix, when tessellated with Frenet or rotation-minimizing
  // frames, then the exact tube is within the reported bound both ways.
  for (double tol : {1e-2, 1e-3}) {
    for (FrameMethod fm : {FrameMethod::kFrenet, FrameMethod::kRotationMinimizing}) {
      ExpectTubeWithinBound(HelixPath(), 0.2, {.tolerance = Tolerance::Chordal(tol), .frames = fm, .checkSelfIntersection = false},
                            fm == FrameMethod::kFrenet ? "helix tube, Frenet" : "helix tube, RMF");
    }
  }
}

TEST(SurfaceSweep, TubeAlongTorusKnotWithLargeClosingMismatch) {
  // A (2,3) torus knot as a closed periodic cubic B-spline: its rotation-minimizing frame comes
  // back turned by a large angle, spread along the path; the bound still holds both ways.
  std::vector<Vec3> ctrl;
  for (int i = 0; i < 48; ++i) {
    const double t = 2 * std::numbers::pi * i / 48;
    ctrl.push_back(Vec3((2 + std::cos(3 * t)) * std::cos(2 * t), (2 + std::cos(3 * t)) * std::sin(2 * t), std::sin(3 * t)));
  }
  const Nurbs<3> knot = Nurbs<3>::FromBSpline(BSpline<3>::Periodic(3, ctrl));
  const auto [a, b] = knot.Domain();
  std::vector<double> u;
  for (int i = 0; i <= 4000; ++i) u.push_back(a + (b - a) * i / 4000.0);
  const std::vector<Frame> f = RotationMinimizingFrames(knot, u);
  const double mismatch = std::acos(std::clamp(f.front().normal.dot(f.back().normal), -1.0, 1.0));
  std::printf("torus knot: RMF closing mismatch %.3f rad\n", mismatch);
  EXPECT_GT(mismatch, 0.5);
  for (double tol : {1e-2, 1e-3}) {
    ExpectTubeWithinBound(knot, 0.15, {.tolerance = Tolerance::Chordal(tol), .checkSelfIntersection = false}, "torus knot tube, RMF");
  }
}

TEST(SurfaceSweep, SquareAlongHelixAgainstAnalyticFrames) {
  // Given a square profile along the helix, when swept with Frenet frames (analytic for the
  // helix: N = −(cos t, sin t, 0)) or rotation-minimizing ones (Frenet turned by −τ·s, τ the
  // torsion, s the arc length), then the exact surface is within the bound: each side cell of
  // the mesh against the exact strip between the same two rings (θ linear over the cell,
  // profile linear along each side), parameter-wise, which bounds the distance both ways.
  const double h = 0.15;  // half side
  const Nurbs<2> square = Nurbs<2>::FromBSpline(
      BSpline<2>(1, {Vec2(h, -h), Vec2(h, h), Vec2(-h, h), Vec2(-h, -h), Vec2(h, -h)}, {0, 0, 0.25, 0.5, 0.75, 1, 1}));
  const double speed = std::hypot(1.0, kPitch), tau = kPitch / (1 + kPitch * kPitch);
  auto frenetN = [](double t) { return Vec3(-std::cos(t), -std::sin(t), 0); };
  auto frenetB = [&](double t) { return Vec3(Vec3(-std::sin(t), std::cos(t), kPitch).normalized().cross(frenetN(t))); };
  for (FrameMethod fm : {FrameMethod::kFrenet, FrameMethod::kRotationMinimizing}) {
    for (double tol : {1e-2, 1e-3}) {
      const Nurbs<3> helix = HelixPath();
      const auto t0 = std::chrono::steady_clock::now();
      const Tessellated t = Sweep(square, helix, {.tolerance = Tolerance::Chordal(tol), .frames = fm, .checkSelfIntersection = false});
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Mesh& m = t.mesh;
      const std::size_t n = 4, rings = m.positions.size() / n;
      ASSERT_EQ(rings * n, m.positions.size());
      // Ring i: centre (the mean of the square's corners) on the helix at θ = z / pitch.
      std::vector<double> theta(rings);
      for (std::size_t i = 0; i < rings; ++i) {
        Vec3 c = Vec3::Zero();
        for (std::size_t k = 0; k < n; ++k) c += m.positions[i * n + k] / n;
        theta[i] = c.z() / kPitch;
      }
      // The first ring's normal: its corners k = 0, 1 are (h, −h), (h, h) in (N, B).
      const Vec3 nAxis = (m.positions[0] + m.positions[1] - 2 * Helix(theta[0])) / (2 * h);
      const double psi0 = std::atan2(nAxis.dot(frenetB(theta[0])), nAxis.dot(frenetN(theta[0])));
      auto exact = [&](double th, const Vec2& p) {
        const double psi = fm == FrameMethod::kFrenet ? 0.0 : psi0 - tau * speed * (th - theta[0]);
        const Vec3 nn = std::cos(psi) * frenetN(th) + std::sin(psi) * frenetB(th);
        const Vec3 bb = -std::sin(psi) * frenetN(th) + std::cos(psi) * frenetB(th);
        return Vec3(Helix(th) + p.x() * nn + p.y() * bb);
      };
      const Vec2 corner[4] = {Vec2(h, -h), Vec2(h, h), Vec2(-h, h), Vec2(-h, -h)};
      double dev = 0.0;
      std::vector<Vec3> exactPts;
      for (std::size_t i = 0; i + 1 < rings; ++i)
        for (std::size_t k = 0; k < n; ++k) {
          const std::size_t k1 = (k + 1) % n;
          const Vec3 &a = m.positions[i * n + k], &b = m.positions[(i + 1) * n + k], &c = m.positions[(i + 1) * n + k1],
                     &d = m.positions[i * n + k1];
          for (int iw = 0; iw <= 8; ++iw)
            for (int it = 0; it <= 8; ++it) {
              const double w = iw / 8.0, s = it / 8.0;
              // The mesh's triangles (a, b, c) and (a, c, d) at (w, s).
              const Vec3 onMesh = w >= s ? Vec3(a + w * (b - a) + s * (c - b)) : Vec3(a + s * (d - a) + w * (c - d));
              const Vec3 onSurface = exact(theta[i] + w * (theta[i + 1] - theta[i]), (1 - s) * corner[k] + s * corner[k1]);
              dev = std::max(dev, (onMesh - onSurface).norm());
              exactPts.push_back(onSurface);
            }
        }
      double surfaceToMesh = 0.0;
      for (double x : PointDistances(exactPts, m)) surfaceToMesh = std::max(surfaceToMesh, x);
      std::printf("square helix %-7s tol %.0e triangles %6zu time %.3f s bound %.3e parameter-wise %.3e surf->mesh %.3e\n",
                  fm == FrameMethod::kFrenet ? "Frenet" : "RMF", tol, m.TriangleCount(), seconds, t.chordalError, dev, surfaceToMesh);
      EXPECT_LE(t.chordalError, tol);
      EXPECT_LE(dev, t.chordalError);
      EXPECT_LE(surfaceToMesh, t.chordalError);
    }
  }
}

TEST(SurfaceSweep, NearCuspBetweenCurvatureSamplesIsRefused) {
  // Given the cubic O(t) = (ε δ + δ³/3, A δ²/2, 0), δ = t − t*, a near-cusp: O' = (ε + δ², A δ)
  // nearly vanishes at t*, where the curvature is A / ε² = 1e17, falling like 1 / (A² |δ|) away
  // from it; t* lies midway between two of the 513 parameters k/512 the local check used to
  // sample, where the curvature is ~10 (radius ~0.1 > the profile's 0.05: that check accepted).
  // When swept (without the global test), then the proven curvature test refuses it, at t*.
  const double eps = 1e-8, A = 10.0, ts = 256.5 / 512, reach = 0.05;
  auto o = [&](double t) { const double d = t - ts; return Vec3(eps * d + d * d * d / 3, A * d * d / 2, 0); };
  auto o1 = [&](double t) { const double d = t - ts; return Vec3(eps + d * d, A * d, 0); };
  const Nurbs<3> path = Nurbs<3>::FromBSpline(BSpline<3>::Clamped(3, {o(0), o(0) + o1(0) / 3, o(1) - o1(1) / 3, o(1)}));
  ASSERT_LT((path.Evaluate(0.3) - o(0.3)).norm(), 1e-14);
  double sampled = 0.0;
  for (int k = 0; k <= 512; ++k) {
    const Vec3 d1 = path.Derivative(k / 512.0, 1), d2 = path.Derivative(k / 512.0, 2);
    sampled = std::max(sampled, d1.cross(d2).norm() / std::pow(d1.norm(), 3));
  }
  std::printf("near-cusp: largest sampled curvature x reach %.3f\n", sampled * reach);
  EXPECT_LT(sampled * reach, 1.0);  // the old sampled check accepted this path
  const auto found = internal::FindCurvatureAtLeast(path, path.BezierPieces(), 1.0 / reach);
  ASSERT_TRUE(found.has_value());
  EXPECT_LT(std::abs(found->parameter - ts), 1.0 / 1024);
  EXPECT_GE(found->curvature * reach, 1.0);
  try {
    Sweep(Circle(Vec2(0, 0), reach), path, {.tolerance = Tolerance::Chordal(1e-2), .checkSelfIntersection = false});
    ADD_FAILURE() << "the near-cusp was accepted";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("at parameter 0.50"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gestalt
