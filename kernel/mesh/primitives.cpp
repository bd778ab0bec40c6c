// Box, Cylinder, Cone and Torus (Sphere is in primitives_sphere.cpp).
#include "kernel/mesh/primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/primitive_util.h"

namespace gestalt {
namespace {

constexpr double kPi = std::numbers::pi;

// Allowance for rounding in the vertex positions, added to the analytic bounds: a few units in
// the last place of the shape's size.
double RoundingAllowance(double size) { return 8.0 * std::numeric_limits<double>::epsilon() * size; }

// The n - 2 triangles of a convex polygon whose vertices ring[0..n) run counter-clockwise as
// seen from the side the cap faces: a zigzag strip (0, 1, n-1), (1, 2, n-1), (n-1, 2, n-2), ...
// whose triangles are better shaped than a fan's slivers. `flip` reverses them.
void AppendCap(Mesh& mesh, std::uint32_t first, std::uint32_t n, bool flip, std::uint32_t faceId) {
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip) std::swap(b, c);
    mesh.triangles.push_back({first + a, first + b, first + c});
    mesh.faceIds.push_back(faceId);
  };
  std::uint32_t lo = 1, hi = n - 1;
  add(0, lo, hi);
  for (bool advanceLo = true; hi - lo > 1; advanceLo = !advanceLo) {
    if (advanceLo) {
      add(lo, lo + 1, hi);
      ++lo;
    } else {
      add(lo, hi - 1, hi);
      --hi;
    }
  }
}

void CheckRadius(double r, const char* name, const char* where) {
  if (!std::isfinite(r) || r < 0.0) {
    throw InvalidInput(std::string(where) + ": " + name + " must be finite and >= 0, got " + std::to_string(r));
  }
}

// The frustum with n segments; apex vertices where a radius is 0.
Tessellated BuildFrustum(double r1, double r2, double z0, double z1, int n) {
  Tessellated out;
  Mesh& m = out.mesh;
  const auto segments = static_cast<std::uint32_t>(n);
  auto ring = [&](double r, double z) {
    const auto first = static_cast<std::uint32_t>(m.positions.size());
    if (r == 0.0) {
      m.positions.emplace_back(0.0, 0.0, z);
    } else {
      for (int i = 0; i < n; ++i) {
        const Vec2 c = internal::UnitCircle(i, n);
        m.positions.emplace_back(r * c.x(), r * c.y(), z);
      }
    }
    return first;
  };
  const std::uint32_t bottom = ring(r1, z0), top = ring(r2, z1);
  for (std::uint32_t i = 0; i < segments; ++i) {
    const std::uint32_t j = (i + 1) % segments;
    if (r1 > 0.0 && r2 > 0.0) {
      // The quad between the rings is planar (its two rim edges are parallel chords).
      m.triangles.push_back({bottom + i, bottom + j, top + j});
      m.triangles.push_back({bottom + i, top + j, top + i});
      m.faceIds.insert(m.faceIds.end(), {0u, 0u});
    } else if (r2 == 0.0) {
      m.triangles.push_back({bottom + i, bottom + j, top});
      m.faceIds.push_back(0);
    } else {
      m.triangles.push_back({bottom, top + j, top + i});
      m.faceIds.push_back(0);
    }
  }
  if (r1 > 0.0) AppendCap(m, bottom, segments, /*flip=*/true, 1);
  if (r2 > 0.0) AppendCap(m, top, segments, /*flip=*/false, 2);
  // Every horizontal slice of a side quad is a chord of the slice's circle at the rim angles,
  // so the side is within max(r1, r2) (1 - cos(pi / n)) of the cone; each cap polygon is within
  // r_i (1 - cos(pi / n)) of its disk. Both ways, and tight at the larger cap's rim.
  out.chordalError = internal::CircleSag(std::max(r1, r2), n) +
                     RoundingAllowance(std::max({r1, r2, std::abs(z0), std::abs(z1)}));
  out.angleError = internal::MaxNormalAngle(m);
  return out;
}

Tessellated FrustumChecked(double r1, double r2, double h, const Tolerance& tol, bool center, const char* where) {
  CheckRadius(r1, "r1", where);
  CheckRadius(r2, "r2", where);
  internal::CheckPositive(h, "height", where);
  const double rMax = std::max(r1, r2);
  if (rMax == 0.0) throw InvalidInput(std::string(where) + ": at least one radius must be positive");
  internal::CheckRoundTolerance(tol, rMax, where);
  int n = internal::CircleSegments(rMax, tol.chordal, where);
  if (tol.angle > 0.0 && tol.angle < kPi) {
    // Neighbouring side facets: each is the plane through a rim chord, whose profile at the
    // chord's midpoint runs (r1 - r2) cos(pi / k) across and h up, so the normals, a step
    // 2 pi / k apart, meet at 2 asin(cos(alpha_k) sin(pi / k)), cos(alpha_k) =
    // h / hypot(h, (r1 - r2) cos(pi / k)). Caps are flat.
    auto sideAngle = [&](int k) {
      const double cosAlpha = h / std::hypot(h, (r1 - r2) * std::cos(kPi / k));
      return 2.0 * std::asin(cosAlpha * std::sin(kPi / k));
    };
    // Estimate with cos(pi / k) = 1 (the smallest angle for a given k), then step.
    const double x = std::sin(0.5 * tol.angle) * std::hypot(h, r1 - r2) / h;
    if (x < 1.0 || sideAngle(3) > tol.angle) {
      const double estimate = x < 1.0 ? std::ceil(kPi / std::asin(x)) : 3.0;
      if (!(estimate - 1.0 <= double(eps::kMaxSegments))) {
        throw InvalidInput(std::string(where) + ": the angle tolerance needs more than eps::kMaxSegments segments");
      }
      int k = std::max(3, int(estimate));
      while (k > 3 && sideAngle(k - 1) <= tol.angle) --k;
      while (sideAngle(k) > tol.angle) ++k;
      n = std::max(n, k);
    }
  }
  if (n > eps::kMaxSegments) throw InvalidInput(std::string(where) + ": more than eps::kMaxSegments segments");
  const double z0 = center ? -0.5 * h : 0.0;
  return BuildFrustum(r1, r2, z0, z0 + h, n);
}

}  // namespace

Mesh Box(const Vec3& size, bool center) {
  for (int k = 0; k < 3; ++k) internal::CheckPositive(size[k], "size component", "Box");
  Mesh m;
  const Vec3 origin = center ? Vec3(-0.5 * size) : Vec3::Zero();
  for (int v = 0; v < 8; ++v) {  // vertex v has corner bits (x, y, z) = (v & 1, v & 2, v & 4)
    m.positions.push_back(origin + Vec3(v & 1 ? size.x() : 0.0, v & 2 ? size.y() : 0.0, v & 4 ? size.z() : 0.0));
  }
  // Faces -x, +x, -y, +y, -z, +z, each a quad counter-clockwise from outside.
  static constexpr std::uint32_t kQuads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                 {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (std::uint32_t f = 0; f < 6; ++f) {
    const auto& q = kQuads[f];
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
    m.faceIds.insert(m.faceIds.end(), {f, f});
  }
  return m;
}

Mesh UvSphere(double r, int segments, int rings) {
  if (!(r > 0.0) || !std::isfinite(r) || segments < 3 || rings < 2 || segments > eps::kMaxSegments || rings > eps::kMaxSegments) {
    throw InvalidInput("UvSphere: needs r > 0, 3 <= segments and 2 <= rings (each <= eps::kMaxSegments); got r = " +
                       std::to_string(r) + ", segments = " + std::to_string(segments) + ", rings = " + std::to_string(rings));
  }
  Mesh m;
  m.positions.emplace_back(0, 0, r);
  for (int j = 1; j < rings; ++j) {
    const double theta = kPi * j / rings;
    for (int i = 0; i < segments; ++i) {
      const double phi = 2 * kPi * i / segments;
      m.positions.emplace_back(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
    }
  }
  m.positions.emplace_back(0, 0, -r);
  const auto ring = [&](int j, int i) { return static_cast<std::uint32_t>(1 + (j - 1) * segments + (i % segments)); };
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int i = 0; i < segments; ++i) {
    m.triangles.push_back({0, ring(1, i), ring(1, i + 1)});
    for (int j = 1; j + 1 < rings; ++j) {
      m.triangles.push_back({ring(j, i), ring(j + 1, i), ring(j + 1, i + 1)});
      m.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j, i + 1)});
    }
    m.triangles.push_back({ring(rings - 1, i), south, ring(rings - 1, i + 1)});
  }
  m.faceIds.assign(m.triangles.size(), 0);
  return m;
}

Tessellated Cylinder(double r, double h, const Tolerance& tol, bool center) {
  internal::CheckPositive(r, "radius", "Cylinder");
  return FrustumChecked(r, r, h, tol, center, "Cylinder");
}

Tessellated Cone(double r1, double r2, double h, const Tolerance& tol, bool center) {
  return FrustumChecked(r1, r2, h, tol, center, "Cone");
}

// Torus. Vertices on N meridians (u_i = 2 pi i / N) and M parallels (v_j = 2 pi (j + 1/2) / M,
// half a step off the outer equator), quads split into two triangles.
//
// Bound (two stages, joined by the triangle inequality for the Hausdorff distance):
//  1. Replace each meridian circle by its inscribed M-gon: the surface of revolution of that
//     polygon is within a (1 - cos(pi / M)) of the torus both ways (for two surfaces of
//     revolution about one axis the distance is the distance in the meridian half-plane).
//  2. That surface is a stack of frustum bands; each quad of the mesh is planar (its two
//     parallel edges are chords of horizontal circles at the same angles) and each horizontal
//     slice of it is a chord of the band's slice circle, so the mesh is within
//     rho_max (1 - cos(pi / N)) of the bands both ways, rho_max = R + a cos(pi / M) the largest
//     parallel radius.
// So the deviation is at most a (1 - cos(pi / M)) + (R + a cos(pi / M)) (1 - cos(pi / N)), and
// nearly that at the outer equator, where both sags point the same way. The counts minimise
// 2 N M subject to it (the optimum splits the tolerance about evenly). Staggering alternate
// rings by half a step would make the triangles nearly equilateral and save up to ~23% of
// them, but stage 2 no longer holds for non-planar quads and no equally simple proof was found.
Tessellated Torus(double major, double minor, const Tolerance& tol) {
  internal::CheckPositive(major, "major radius", "Torus");
  internal::CheckPositive(minor, "minor radius", "Torus");
  if (major <= minor) {
    throw InvalidInput("Torus: the major radius (" + std::to_string(major) + ") must exceed the minor radius (" +
                       std::to_string(minor) + ")");
  }
  internal::CheckRoundTolerance(tol, minor, "Torus");
  const int angleN = tol.angle > 0.0 ? internal::AngleSegments(tol.angle, "Torus") : 3;
  const int minM = std::max(internal::CircleSegments(minor, tol.chordal, "Torus"), angleN);
  long bestN = 0, bestM = 0;
  const long lastM = std::min<long>(eps::kMaxSegments, 4L * minM + 64);
  for (long m = minM; m <= lastM; ++m) {
    const double rest = tol.chordal - internal::CircleSag(minor, int(m));
    const double rhoMax = major + minor * internal::UnitCircle(1, 2 * m).x();
    const int chordN = internal::CircleSegmentsOrZero(rhoMax, rest);
    if (chordN == 0) continue;
    const long n = std::max(chordN, angleN);
    // Across a parallel, neighbouring facet normals differ by at most the polygon's turning
    // angle 2 pi / M stretched by 1 / cos(pi / N) (the profile seen at the chords' midpoints).
    if (tol.angle > 0.0 && 2.0 * kPi / double(m) > tol.angle * std::cos(kPi / double(n))) continue;
    if (bestN == 0 || n * m < bestN * bestM) {
      bestN = n;
      bestM = m;
    }
    if (chordN <= angleN) break;  // more parallels cannot reduce the meridians further
  }
  if (bestN == 0) throw InvalidInput("Torus: the tolerance needs more than eps::kMaxSegments segments");
  internal::CheckTriangleCount(2.0 * double(bestN) * double(bestM), "Torus");

  Tessellated out;
  Mesh& mesh = out.mesh;
  const auto nu = static_cast<std::uint32_t>(bestN), nv = static_cast<std::uint32_t>(bestM);
  mesh.positions.reserve(std::size_t(nu) * nv);
  for (std::uint32_t i = 0; i < nu; ++i) {
    const Vec2 u = internal::UnitCircle(i, nu);
    for (std::uint32_t j = 0; j < nv; ++j) {
      const Vec2 v = internal::UnitCircle(2 * j + 1, 2L * nv);
      const double rho = major + minor * v.x();
      mesh.positions.emplace_back(rho * u.x(), rho * u.y(), minor * v.y());
    }
  }
  auto at = [&](std::uint32_t i, std::uint32_t j) { return (i % nu) * nv + (j % nv); };
  mesh.triangles.reserve(2 * std::size_t(nu) * nv);
  for (std::uint32_t i = 0; i < nu; ++i) {
    for (std::uint32_t j = 0; j < nv; ++j) {
      // (u, v) increasing is counter-clockwise from outside: P_u x P_v points outward.
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  mesh.faceIds.assign(mesh.triangles.size(), 0);
  out.chordalError = internal::CircleSag(minor, int(bestM)) +
                     internal::CircleSag(major + minor * internal::UnitCircle(1, 2L * nv).x(), int(bestN)) +
                     RoundingAllowance(major + minor);
  out.angleError = internal::MaxNormalAngle(mesh);
  return out;
}

}  // namespace gestalt
