// Sphere(): a geodesic sphere, the fewest triangles found for a chordal bound.
//
// Algorithm note. For a polyhedron inscribed in a sphere of radius r, the distance to the
// sphere (both ways: the polyhedron is convex and inside) is the largest over its triangles of
// r - min |p| for p in the triangle. The foot of the perpendicular from the centre onto a
// triangle's plane is its circumcentre (the vertices are equidistant from the centre), so the
// triangle's sag is r - sqrt(r^2 - Rc^2) when the circumcentre lies inside it (a non-obtuse
// triangle), and otherwise the sag of its longest edge, r - sqrt(r^2 - l^2 / 4). This is
// exact, so the bound reported is the true deviation of the actual triangles (plus a few
// units of rounding in the vertex positions).
//
// The sag of a triangle of circumradius Rc is about Rc^2 / 2r, and the triangle of largest
// area for a given circumradius is equilateral, so the fewest triangles for a sag e come from
// near-equilateral triangles of equal size: about 16 pi / (3 sqrt 3) r^2 / Rc^2 = 4.84 r / e
// triangles. A UV sphere (OpenSCAD's) needs about pi^2 r / e = 9.9 r / e (its quads at the
// equator are squares whose half-diagonal is the circumradius). An icosahedron with each face
// split into n^2 triangles (any integer frequency n, not only powers of two) comes close to
// the ideal; tetrahedron and octahedron bases fill the gaps at coarse tolerances (4 and 8
// triangles for tolerances above 0.67 r and 0.42 r).
//
// Vertex placement: the central projection of the flat subdivision makes the triangles at the
// face centres larger than those at the corners (by about 1.5 in area for the icosahedron).
// Placing the points with weights sin(lambda_i * beta) instead of the barycentric lambda_i
// (beta = theta, the base edge angle, spaces the base edges evenly by arc length, as a slerp
// does) evens the sizes out; the warp fraction beta / theta was chosen by measurement (see
// kWarp; bench/sphere_bench.cpp compares with OpenSCAD).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/mesh/internal/geodesic.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/mesh/primitives.h"

namespace gestalt {
namespace internal {
namespace {

struct BasePolyhedron {
  std::vector<Vec3> vertices;  // unit length
  std::vector<Triangle> faces;  // counter-clockwise from outside
  double edgeAngle = 0.0;       // angle at the centre spanned by an edge
};

// All faces of a regular polyhedron: the triples of vertices pairwise at the shortest
// distance, oriented outward.
BasePolyhedron MakeBase(std::vector<Vec3> points) {
  BasePolyhedron b;
  for (Vec3& p : points) p.normalize();
  double edge = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) edge = std::min(edge, (points[i] - points[j]).norm());
  }
  auto adjacent = [&](std::size_t i, std::size_t j) { return (points[i] - points[j]).norm() < edge * (1.0 + 1e-9); };
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    for (std::uint32_t j = i + 1; j < points.size(); ++j) {
      for (std::uint32_t k = j + 1; k < points.size(); ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const bool outward = (points[j] - points[i]).cross(points[k] - points[i]).dot(points[i]) > 0.0;
        b.faces.push_back(outward ? Triangle{i, j, k} : Triangle{i, k, j});
      }
    }
  }
  b.edgeAngle = 2.0 * std::asin(0.5 * edge);
  b.vertices = std::move(points);
  return b;
}

const BasePolyhedron& Base(GeodesicBase base) {
  static const BasePolyhedron kTetra = MakeBase({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}});
  static const BasePolyhedron kOcta = MakeBase({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}});
  static const BasePolyhedron kIcosa = [] {
    const double g = std::numbers::phi;
    std::vector<Vec3> p;
    for (double s : {-1.0, 1.0}) {
      for (double t : {-1.0, 1.0}) {
        p.emplace_back(0, s, t * g);
        p.emplace_back(s, t * g, 0);
        p.emplace_back(t * g, 0, s);
      }
    }
    return MakeBase(std::move(p));
  }();
  switch (base) {
    case GeodesicBase::kTetrahedron: return kTetra;
    case GeodesicBase::kOctahedron: return kOcta;
    case GeodesicBase::kIcosahedron: break;
  }
  return kIcosa;
}

}  // namespace

int BaseFaceCount(GeodesicBase base) { return int(Base(base).faces.size()); }

Mesh GeodesicSphere(GeodesicBase base, int n, double r, double warp) {
  const BasePolyhedron& b = Base(base);
  const double beta = warp * b.edgeAngle;
  auto weight = [&](int i) { return beta > 0.0 ? std::sin(beta * i / n) : double(i) / n; };
  Mesh mesh;
  mesh.positions.reserve(b.faces.size() * n * n / 2 + 2);
  mesh.triangles.reserve(b.faces.size() * n * n);
  for (const Vec3& v : b.vertices) mesh.positions.push_back(r * v);
  auto place = [&](int wa, int wb, int wc, const Triangle& f) {
    const Vec3 p = weight(wa) * b.vertices[f[0]] + weight(wb) * b.vertices[f[1]] + weight(wc) * b.vertices[f[2]];
    return Vec3(r * p.normalized());
  };
  // The n - 1 inner vertices of each base edge, stored once, ordered from the lower index.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edgeStart;
  auto edgeVertex = [&](std::uint32_t p, std::uint32_t q, int t) -> std::uint32_t {  // t steps from p toward q
    const auto key = std::minmax(p, q);
    auto it = edgeStart.find(key);
    if (it == edgeStart.end()) {
      const auto first = static_cast<std::uint32_t>(mesh.positions.size());
      const Triangle f{key.first, key.second, key.first};
      for (int s = 1; s < n; ++s) mesh.positions.push_back(place(n - s, s, 0, f));
      it = edgeStart.emplace(key, first).first;
    }
    const int s = p == key.first ? t : n - t;
    return it->second + std::uint32_t(s - 1);
  };
  std::vector<std::uint32_t> grid;  // (i, j) with i + j <= n, weights (n - i - j, i, j) on (A, B, C)
  for (const Triangle& f : b.faces) {
    grid.assign(std::size_t(n + 1) * (n + 1), 0);
    auto at = [&](int i, int j) -> std::uint32_t& { return grid[std::size_t(i) * (n + 1) + j]; };
    for (int i = 0; i <= n; ++i) {
      Checkpoint();  // kernel/core/progress.h: a fine sphere takes seconds
      for (int j = 0; i + j <= n; ++j) {
        const int k = n - i - j;
        std::uint32_t v;
        if (k == n) v = f[0];
        else if (i == n) v = f[1];
        else if (j == n) v = f[2];
        else if (j == 0) v = edgeVertex(f[0], f[1], i);
        else if (i == 0) v = edgeVertex(f[0], f[2], j);
        else if (k == 0) v = edgeVertex(f[1], f[2], j);
        else {
          v = static_cast<std::uint32_t>(mesh.positions.size());
          mesh.positions.push_back(place(k, i, j, f));
        }
        at(i, j) = v;
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; i + j < n; ++j) {
        mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j + 1 < n) mesh.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    }
  }
  return mesh;
}

double InscribedTriangleSag(const Vec3& a, const Vec3& b, const Vec3& c, double r) {
  const Vec3 ab = b - a, bc = c - b, ca = a - c;
  const double lab = ab.squaredNorm(), lbc = bc.squaredNorm(), lca = ca.squaredNorm();
  // The circumcentre is inside (or on) the triangle exactly when no angle is obtuse.
  const bool acute = ab.dot(ca) <= 0.0 && bc.dot(ab) <= 0.0 && ca.dot(bc) <= 0.0;
  double half2;  // squared radius of the circle (in the triangle's plane) whose sag we need
  if (acute) {
    const double area2 = ab.cross(-ca).squaredNorm();  // (2 * area)^2
    half2 = lab * lbc * lca / (4.0 * area2);          // Rc^2 = (|ab| |bc| |ca| / (4 area))^2
  } else {
    half2 = 0.25 * std::max({lab, lbc, lca});
  }
  half2 = std::min(half2, r * r);
  // r - sqrt(r^2 - x) = x / (r + sqrt(r^2 - x)): no cancellation for small x.
  return half2 / (r + std::sqrt(r * r - half2));
}

SphereSag MaxInscribedSag(const Mesh& mesh, double r) {
  SphereSag s;
  std::size_t count = 0;
  for (const Triangle& t : mesh.triangles) {
    if ((++count & 0xfff) == 0) Checkpoint();
    const Vec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
    s.sag = std::max(s.sag, InscribedTriangleSag(a, b, c, r));
    const double area2 = (b - a).cross(c - a).squaredNorm();
    const double rc2 = (b - a).squaredNorm() * (c - b).squaredNorm() * (a - c).squaredNorm() / (4.0 * area2);
    s.circumradius = std::max(s.circumradius, std::sqrt(rc2));
  }
  return s;
}

}  // namespace internal

namespace {

// The warp fraction (see the file note), chosen by measuring triangles x sag / r of the
// icosahedral sphere over frequencies 4..171: 5.84 for the central projection (warp 0), 5.32
// for even arc length along the base edges (1.0), 5.21-5.26 at 1.1 (the best; 1.15 is
// already worse at high frequency). The ideal is 4.84 and OpenSCAD's UV sphere 9.9.
constexpr double kWarp = 1.1;

struct SphereCandidate {
  internal::GeodesicBase base;
  int frequency;
  Mesh mesh;
  double sag;
};

// Whether a candidate meets the tolerance; the angle is checked with the cheap bound first
// (two facets sharing an edge have normals within 2 asin(Rc / r) of each other), exactly only
// when that fails.
bool Meets(const Mesh& mesh, double r, const Tolerance& tol, double* sag) {
  const internal::SphereSag s = internal::MaxInscribedSag(mesh, r);
  *sag = s.sag;
  if (s.sag > tol.chordal) return false;
  if (tol.angle <= 0.0) return true;
  if (2.0 * std::asin(std::min(1.0, s.circumradius / r)) <= tol.angle) return true;
  return internal::MaxNormalAngle(mesh) <= tol.angle;
}

}  // namespace

Tessellated Sphere(double r, const Tolerance& tol) {
  internal::CheckPositive(r, "radius", "Sphere");
  internal::CheckRoundTolerance(tol, r, "Sphere");
  using internal::GeodesicBase;
  const double limit = double(kMaxPrimitiveTriangles);
  std::optional<SphereCandidate> best;
  double smallestEstimate = 0.0;  // triangles, for the refusal's message
  // The icosahedron first: it is the most efficient at fine tolerances, and its count then
  // lets the others be skipped without building them.
  for (GeodesicBase base : {GeodesicBase::kIcosahedron, GeodesicBase::kOctahedron, GeodesicBase::kTetrahedron}) {
    const double faces = internal::BaseFaceCount(base);
    const double bestCount = best ? double(best->mesh.TriangleCount()) : limit;
    // Start from the small-angle estimate sag ~ C r / n^2 (C measured at n = 8), then step.
    double sag = 0.0;
    Meets(internal::GeodesicSphere(base, 8, 1.0, kWarp), 1.0, Tolerance::Chordal(1.0), &sag);
    double estimate = std::max(1.0, std::floor(std::sqrt(sag * 64.0 * r / tol.chordal)));
    if (tol.angle > 0.0) estimate = std::max(estimate, std::ceil(0.5 * internal::Base(base).edgeAngle / tol.angle));
    if (smallestEstimate == 0.0 || faces * estimate * estimate < smallestEstimate) smallestEstimate = faces * estimate * estimate;
    if (faces * estimate * estimate > bestCount) {
      continue;
    }
    int n = int(estimate);
    Mesh mesh = internal::GeodesicSphere(base, n, r, kWarp);
    bool found = true;
    while (!Meets(mesh, r, tol, &sag)) {
      if (faces * (n + 1) * (n + 1) > bestCount) {
        found = false;
        break;
      }
      mesh = internal::GeodesicSphere(base, ++n, r, kWarp);
    }
    if (!found) {
      continue;
    }
    while (n > 1) {
      Mesh coarser = internal::GeodesicSphere(base, n - 1, r, kWarp);
      double coarserSag = 0.0;
      if (!Meets(coarser, r, tol, &coarserSag)) break;
      mesh = std::move(coarser);
      sag = coarserSag;
      --n;
    }
    if (!best || mesh.TriangleCount() < best->mesh.TriangleCount()) best = SphereCandidate{base, n, std::move(mesh), sag};
  }
  if (!best) {
    // (Frequencies stay below 1900 here, so a great circle stays far below eps::kMaxSegments.)
    char estimate[32];
    std::snprintf(estimate, sizeof estimate, "%.3g", smallestEstimate);
    throw InvalidInput("Sphere: the tolerance asks for about " + std::string(estimate) +
                       " triangles, more than kMaxPrimitiveTriangles (" + std::to_string(kMaxPrimitiveTriangles) + ")");
  }
  Tessellated out;
  out.mesh = std::move(best->mesh);
  out.mesh.faceIds.assign(out.mesh.triangles.size(), 0);
  // Exact for the triangles as built; the allowance covers rounding in the vertex positions.
  out.chordalError = best->sag + 8.0 * std::numeric_limits<double>::epsilon() * r;
  out.angleError = internal::MaxNormalAngle(out.mesh);
  return out;
}

}  // namespace gestalt
