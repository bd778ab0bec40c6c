#include "kernel/mesh/internal/primitive_util.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
#include "kernel/mesh/primitives.h"

namespace gestalt::internal {

void CheckPositive(double value, const char* name, const char* where) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidInput(std::string(where) + ": " + name + " must be positive and finite, got " + std::to_string(value));
  }
}

void CheckRoundTolerance(const Tolerance& tol, double size, const char* where) {
  CheckTolerance(tol, where);
  if (tol.chordal >= size) {
    throw InvalidInput(std::string(where) + ": tolerance.chordal (" + std::to_string(tol.chordal) +
                       ") must be smaller than the radius it applies to (" + std::to_string(size) + ")");
  }
  if (tol.chordal < eps::kMinRelativeChordal * size) {
    throw InvalidInput(std::string(where) + ": tolerance.chordal is below eps::kMinRelativeChordal of the radius");
  }
}

double CircleSag(double r, int n) {
  const double s = std::sin(std::numbers::pi / (2.0 * n));
  return 2.0 * r * s * s;
}

namespace {
void CheckSegments(double n, const char* where, const char* why) {
  if (!(n <= double(eps::kMaxSegments))) {
    throw InvalidInput(std::string(where) + ": " + why + " needs more than eps::kMaxSegments (" +
                       std::to_string(eps::kMaxSegments) + ") segments");
  }
}
}  // namespace

int CircleSegments(double r, double chordal, const char* where) {
  // Invert 2 r sin^2(pi / 2n) <= chordal, then correct the rounding either way.
  const double x = std::sqrt(std::min(chordal / (2.0 * r), 1.0));
  const double estimate = std::ceil(std::numbers::pi / (2.0 * std::asin(x)));
  CheckSegments(estimate - 1.0, where, "the chordal tolerance");
  int n = std::max(3, int(estimate));
  while (n > 3 && CircleSag(r, n - 1) <= chordal) --n;
  while (CircleSag(r, n) > chordal) ++n;
  CheckSegments(n, where, "the chordal tolerance");
  return n;
}

int CircleSegmentsOrZero(double r, double chordal) {
  if (!(chordal > 0.0)) return 0;
  const double x = std::sqrt(std::min(chordal / (2.0 * r), 1.0));
  const double estimate = std::ceil(std::numbers::pi / (2.0 * std::asin(x)));
  if (!(estimate - 1.0 <= double(eps::kMaxSegments))) return 0;
  int n = std::max(3, int(estimate));
  while (n > 3 && CircleSag(r, n - 1) <= chordal) --n;
  while (CircleSag(r, n) > chordal) ++n;
  return n <= eps::kMaxSegments ? n : 0;
}

Vec2 UnitCircle(long i, long n) {
  i %= n;
  if (i < 0) i += n;
  // 2 pi i / n = quadrant * pi / 2 + (pi / 2) * rem / n, with 0 <= rem < n.
  const long quadrant = 4 * i / n;
  const long rem = 4 * i - quadrant * n;
  double c, s;
  if (2 * rem <= n) {
    const double t = 0.5 * std::numbers::pi * double(rem) / double(n);
    c = std::cos(t);
    s = std::sin(t);
  } else {  // past 45 degrees: use the complement, so the octants mirror exactly
    const double t = 0.5 * std::numbers::pi * double(n - rem) / double(n);
    c = std::sin(t);
    s = std::cos(t);
  }
  switch (quadrant) {
    case 0: return {c, s};
    case 1: return {-s, c};
    case 2: return {-c, -s};
    default: return {s, -c};
  }
}

int AngleSegments(double angle, const char* where) {
  if (angle <= 0.0) return 3;
  const double estimate = std::ceil(2.0 * std::numbers::pi / angle);
  CheckSegments(estimate - 1.0, where, "the angle tolerance");
  int n = std::max(3, int(estimate));
  while (n > 3 && 2.0 * std::numbers::pi / (n - 1) <= angle) --n;
  while (2.0 * std::numbers::pi / n > angle) ++n;
  CheckSegments(n, where, "the angle tolerance");
  return n;
}

double MaxNormalAngle(const Mesh& mesh, const std::vector<std::uint64_t>& featureEdges) {
  double worst = 0.0;
  ForEachNeighbourPair(mesh, featureEdges, [&](std::uint32_t, std::uint32_t, double a) { worst = std::max(worst, a); });
  return worst;
}

void ForEachNeighbourPair(const Mesh& mesh, const std::vector<std::uint64_t>& featureEdges,
                          const std::function<void(std::uint32_t, std::uint32_t, double)>& fn) {
  std::vector<Vec3> normals;
  normals.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    normals.push_back((mesh.positions[t[1]] - a).cross(mesh.positions[t[2]] - a));
  }
  // Each undirected edge as (lower, upper, triangle), sorted so that an edge's two triangles
  // are neighbours in the list (faster than a hash map at these sizes).
  struct Side {
    std::uint64_t edge;
    std::uint32_t face;
  };
  std::vector<Side> sides;
  sides.reserve(mesh.triangles.size() * 3);
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      sides.push_back({EdgeKey(t[k], t[(k + 1) % 3]), f});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) { return x.edge < y.edge; });
  Checkpoint();  // kernel/core/progress.h
  for (std::size_t k = 0; k + 1 < sides.size(); ++k) {
    if ((k & 0xffff) == 0) Checkpoint();
    if (sides[k].edge != sides[k + 1].edge) continue;
    const std::uint32_t f = sides[k].face, g = sides[k + 1].face;
    if (!mesh.faceIds.empty() && mesh.faceIds[f] != mesh.faceIds[g]) continue;
    if (std::binary_search(featureEdges.begin(), featureEdges.end(), sides[k].edge)) continue;
    fn(f, g, std::atan2(normals[f].cross(normals[g]).norm(), normals[f].dot(normals[g])));
  }
}

void CheckTriangleCount(double triangles, const char* where) {
  if (!(triangles <= double(kMaxPrimitiveTriangles))) {
    throw InvalidInput(std::string(where) + ": the tolerance asks for about " + std::to_string(triangles) +
                       " triangles, more than kMaxPrimitiveTriangles (" + std::to_string(kMaxPrimitiveTriangles) + ")");
  }
}

}  // namespace gestalt::internal
