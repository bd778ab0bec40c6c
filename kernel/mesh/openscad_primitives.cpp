// OpenSCAD 2021.01-compatible circles, spheres and cylinders.
//
// The rules, as OpenSCAD 2021.01 (Debian 12's openscad package) applies them and as checked
// against that program by tests/mesh/openscad_primitives_test.cpp:
//  - fragments: r < 2^-20 gives 3; $fn > 0 gives max(int($fn), 3); otherwise
//    ceil(max(min(360 / $fa, r * 2 * pi / $fs), 5)), with $fa and $fs first clamped to at
//    least 0.01 (OpenSCAD warns and clamps).
//  - a circle of n fragments has vertex i at the angle 360 i / n degrees, (r cos, r sin),
//    with OpenSCAD's degree-based sin and cos: the angle is reduced to [0, 90] by symmetry and
//    the values at 0, 30, 45, 60 and 90 degrees are the exact constants (0, 1/2, sqrt(1/2),
//    sqrt(3)/2, 1), so quarter points are exact and mirror images are exact mirrors.
//  - sphere: rings = (n + 1) / 2 (integer division); ring i at the polar angle
//    180 (i + 0.5) / rings, radius r sin, height r cos, each ring a circle of n fragments;
//    neighbouring rings are joined by quads split along the diagonal from ring i's vertex k to
//    ring i+1's vertex k+1; the first and last rings are closed by flat cap polygons.
//  - cylinder: fragments from max(r1, r2); circles at z = 0 and h (or -h/2 and h/2 centred);
//    a zero radius gives a single apex vertex.
// Caps here are fans from the ring's first vertex: OpenSCAD's exporters triangulate the cap
// polygons themselves, so the vertex sets match but the cap triangles may differ.
#include "kernel/mesh/openscad_primitives.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"

namespace gestalt {
namespace {

constexpr double kGridFine = 1.0 / double(1 << 20);  // OpenSCAD's GRID_FINE, 2^-20
constexpr double kFaFsMinimum = 0.01;                 // OpenSCAD clamps $fa and $fs up to this
constexpr double kPi = 3.14159265358979323846;        // M_PI
constexpr double kSqrtHalf = 0.70710678118654752440;  // sin 45 = cos 45
constexpr double kSqrt3Half = 0.86602540378443864676; // sin 60 = cos 30

// Degrees to radians in OpenSCAD's order of operations: (x * pi) / 180.
double Radians(double degrees) { return degrees * kPi / 180.0; }

// Reduces x to [0, 360) the way OpenSCAD does (only when it is outside).
double Reduce360(double x) {
  if (!(x >= 0.0 && x < 360.0)) x -= 360.0 * std::floor(x / 360.0);
  return x;
}

}  // namespace

double OpenScadSinDegrees(double x) {
  x = Reduce360(x);
  const bool negative = x >= 180.0;
  if (negative) x -= 180.0;
  if (x > 90.0) x = 180.0 - x;
  double s;
  if (x < 45.0) {
    s = x == 30.0 ? 0.5 : std::sin(Radians(x));
  } else if (x == 45.0) {
    s = kSqrtHalf;
  } else if (x == 60.0) {
    s = kSqrt3Half;
  } else {
    s = std::cos(Radians(90.0 - x));
  }
  return negative ? -s : s;
}

double OpenScadCosDegrees(double x) {
  x = Reduce360(x);
  bool negative = x >= 180.0;
  if (negative) x -= 180.0;
  if (x > 90.0) {
    x = 180.0 - x;
    negative = !negative;
  }
  double c;
  if (x > 45.0) {
    c = x == 60.0 ? 0.5 : std::sin(Radians(90.0 - x));
  } else if (x == 45.0) {
    c = kSqrtHalf;
  } else if (x == 30.0) {
    c = kSqrt3Half;
  } else {
    c = std::cos(Radians(x));
  }
  return negative ? -c : c;
}

namespace {

// OpenSCAD's generate_circle: n points at 360 i / n degrees.
std::vector<Vec2> Circle(double r, int n) {
  std::vector<Vec2> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double phi = (360.0 * i) / n;
    points.emplace_back(r * OpenScadCosDegrees(phi), r * OpenScadSinDegrees(phi));
  }
  return points;
}

void CheckFinite(double v, const char* name, const char* where) {
  if (!std::isfinite(v)) throw InvalidInput(std::string(where) + ": " + name + " must be finite");
}

void CheckPositiveFinite(double v, const char* name, const char* where) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw InvalidInput(std::string(where) + ": " + name + " must be positive and finite, got " + std::to_string(v));
  }
}

// Fan of a ring's polygon, counter-clockwise seen from the side it faces unless `flip`.
void AppendFan(Mesh& mesh, std::uint32_t first, std::uint32_t n, bool flip, std::uint32_t faceId) {
  for (std::uint32_t k = 1; k + 1 < n; ++k) {
    if (flip) {
      mesh.triangles.push_back({first, first + k + 1, first + k});
    } else {
      mesh.triangles.push_back({first, first + k, first + k + 1});
    }
    mesh.faceIds.push_back(faceId);
  }
}

}  // namespace

int OpenScadFragmentCount(double r, const OpenScadFragments& f) {
  CheckFinite(r, "r", "OpenScadFragmentCount");
  CheckFinite(f.fn, "$fn", "OpenScadFragmentCount");
  CheckFinite(f.fa, "$fa", "OpenScadFragmentCount");
  CheckFinite(f.fs, "$fs", "OpenScadFragmentCount");
  if (f.fn <= 0.0 && (f.fa <= 0.0 || f.fs <= 0.0)) {
    throw InvalidInput("OpenScadFragmentCount: $fa and $fs must be positive when $fn is 0");
  }
  if (r < kGridFine) return 3;
  double count;
  if (f.fn > 0.0) {
    count = f.fn >= 3.0 ? std::floor(f.fn) : 3.0;
  } else {
    const double fa = std::max(f.fa, kFaFsMinimum), fs = std::max(f.fs, kFaFsMinimum);
    count = std::ceil(std::max(std::min(360.0 / fa, r * 2 * kPi / fs), 5.0));
  }
  if (count > double(eps::kMaxSegments)) {
    throw InvalidInput("OpenScadFragmentCount: " + std::to_string(count) + " fragments exceed eps::kMaxSegments (" +
                       std::to_string(eps::kMaxSegments) + ")");
  }
  return int(count);
}

std::vector<Vec2> OpenScadCircle(double r, const OpenScadFragments& f) {
  CheckPositiveFinite(r, "r", "OpenScadCircle");
  return Circle(r, OpenScadFragmentCount(r, f));
}

Mesh OpenScadSphere(double r, const OpenScadFragments& f) {
  CheckPositiveFinite(r, "r", "OpenScadSphere");
  const int n = OpenScadFragmentCount(r, f);
  const int rings = (n + 1) / 2;
  Mesh mesh;
  mesh.positions.reserve(std::size_t(rings) * n);
  for (int i = 0; i < rings; ++i) {
    const double phi = (180.0 * (i + 0.5)) / rings;
    const double z = r * OpenScadCosDegrees(phi);
    for (const Vec2& p : Circle(r * OpenScadSinDegrees(phi), n)) mesh.positions.emplace_back(p.x(), p.y(), z);
  }
  const auto segments = static_cast<std::uint32_t>(n);
  AppendFan(mesh, 0, segments, /*flip=*/false, 0);  // ring 0 is the top one
  for (std::uint32_t i = 0; i + 1 < std::uint32_t(rings); ++i) {
    const std::uint32_t upper = i * segments, lower = upper + segments;
    for (std::uint32_t k = 0; k < segments; ++k) {
      const std::uint32_t j = (k + 1) % segments;
      mesh.triangles.push_back({lower + k, lower + j, upper + k});
      mesh.triangles.push_back({upper + k, lower + j, upper + j});
      mesh.faceIds.insert(mesh.faceIds.end(), {0u, 0u});
    }
  }
  AppendFan(mesh, (rings - 1) * segments, segments, /*flip=*/true, 0);
  return mesh;
}

Mesh OpenScadCylinder(double h, double r1, double r2, bool center, const OpenScadFragments& f) {
  CheckPositiveFinite(h, "h", "OpenScadCylinder");
  CheckFinite(r1, "r1", "OpenScadCylinder");
  CheckFinite(r2, "r2", "OpenScadCylinder");
  if (r1 < 0.0 || r2 < 0.0 || (r1 == 0.0 && r2 == 0.0)) {
    throw InvalidInput("OpenScadCylinder: r1 and r2 must be >= 0 and not both 0");
  }
  const int n = OpenScadFragmentCount(std::max(r1, r2), f);
  const double z1 = center ? -h / 2 : 0.0, z2 = center ? h / 2 : h;
  Mesh mesh;
  auto ring = [&](double r, double z) {
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    if (r == 0.0) {
      mesh.positions.emplace_back(0.0, 0.0, z);
    } else {
      for (const Vec2& p : Circle(r, n)) mesh.positions.emplace_back(p.x(), p.y(), z);
    }
    return first;
  };
  const std::uint32_t bottom = ring(r1, z1), top = ring(r2, z2);
  const auto segments = static_cast<std::uint32_t>(n);
  for (std::uint32_t i = 0; i < segments; ++i) {
    const std::uint32_t j = (i + 1) % segments;
    if (r1 > 0.0 && r2 > 0.0) {  // OpenSCAD's diagonal: top i to bottom j
      mesh.triangles.push_back({bottom + i, bottom + j, top + i});
      mesh.triangles.push_back({top + i, bottom + j, top + j});
      mesh.faceIds.insert(mesh.faceIds.end(), {0u, 0u});
    } else if (r2 == 0.0) {
      mesh.triangles.push_back({bottom + i, bottom + j, top});
      mesh.faceIds.push_back(0);
    } else {
      mesh.triangles.push_back({bottom, top + j, top + i});
      mesh.faceIds.push_back(0);
    }
  }
  if (r1 > 0.0) AppendFan(mesh, bottom, segments, /*flip=*/true, 1);
  if (r2 > 0.0) AppendFan(mesh, top, segments, /*flip=*/false, 2);
  return mesh;
}

}  // namespace gestalt
