// Property: the hidden-line drawing does not depend on how a planar facet is split into
// triangles. Each mesh is re-triangulated inside its planar facets (random edge flips across
// coplanar neighbours, then random triangles split at their centroid; fixed seeds) and drawn
// again from several views; the visible and hidden lines must be the same: equal lengths
// within 1e-9 and every sample of one drawing's lines within 1e-6 px of the other's.
//
// Coplanar, as this test decides it independently of render/: two triangles sharing an edge
// whose far corners lie within 1e-10 of the bounding-box diagonal of the larger one's plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <vector>

#include "kernel/csg/solid.h"
#include "kernel/mesh/openscad_primitives.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"
#include "render/hidden_line.h"
#include "render/internal/predicates.h"

namespace gestalt {
namespace {

double Diagonal(const Mesh& m) {
  BBox box;
  for (const Vec3& p : m.positions) box.Add(p);
  return (box.max - box.min).norm();
}

Vec3 Normal(const Mesh& m, const Triangle& t) {
  return (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
}

// The exact orientation of t projected along the coordinate axis nearest to n (dropping a
// coordinate is exact): triangles of one plane with the same sign do not fold over.
int ProjectedOrientation(const Mesh& m, const Triangle& t, const Vec3& n) {
  int axis = 0;
  n.cwiseAbs().maxCoeff(&axis);
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  auto at = [&](std::uint32_t i) { return Vec2(m.positions[i][u], m.positions[i][v]); };
  return internal::Orient2d(at(t[0]), at(t[1]), at(t[2]));
}

// One round of random flips of edges between coplanar triangles (same face id), each
// triangle flipped at most once per round; a flip is made only when both new triangles keep
// the orientation (the quad is convex) and the new diagonal is not an edge already.
int FlipRound(Mesh& m, std::mt19937& rng) {
  const double eps = 1e-10 * Diagonal(m);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::pair<std::uint32_t, int>>> edges;
  for (std::uint32_t f = 0; f < m.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back({f, k});
    }
  std::set<std::pair<std::uint32_t, std::uint32_t>> present;  // the edges as flips change them
  for (const auto& entry : edges) present.insert(entry.first);
  std::vector<char> touched(m.triangles.size(), 0);
  std::bernoulli_distribution coin(0.5);
  int flips = 0;
  for (const auto& [key, uses] : edges) {
    if (uses.size() != 2 || !coin(rng)) continue;
    const auto [f, kf] = uses[0];
    const auto [g, kg] = uses[1];
    if (touched[f] || touched[g]) continue;
    if (!m.faceIds.empty() && m.faceIds[f] != m.faceIds[g]) continue;
    const Triangle tf = m.triangles[f], tg = m.triangles[g];
    const std::uint32_t a = tf[kf], b = tf[(kf + 1) % 3], c = tf[(kf + 2) % 3], d = tg[(kg + 2) % 3];
    if (tg[kg] != b || tg[(kg + 1) % 3] != a) continue;  // not consistently oriented
    const Vec3 nf = Normal(m, tf), ng = Normal(m, tg);
    const Vec3 n = (nf.squaredNorm() >= ng.squaredNorm() ? nf : ng).normalized();
    const Vec3& pa = m.positions[a];
    if (std::abs(n.dot(m.positions[c] - pa)) > eps || std::abs(n.dot(m.positions[d] - pa)) > eps) continue;
    if (present.count({std::min(c, d), std::max(c, d)})) continue;
    const Triangle t1{a, d, c}, t2{d, b, c};
    const int side = ProjectedOrientation(m, tf, n);
    if (side == 0 || ProjectedOrientation(m, tg, n) != side || ProjectedOrientation(m, t1, n) != side ||
        ProjectedOrientation(m, t2, n) != side)
      continue;
    m.triangles[f] = t1;
    m.triangles[g] = t2;
    touched[f] = touched[g] = 1;
    present.erase(key);
    present.insert({std::min(c, d), std::max(c, d)});
    ++flips;
  }
  return flips;
}

// Splits about a quarter of the triangles at their centroid (three triangles, same face id).
int SplitSome(Mesh& m, std::mt19937& rng) {
  std::bernoulli_distribution coin(0.25);
  const std::size_t n = m.triangles.size();
  int splits = 0;
  for (std::size_t f = 0; f < n; ++f) {
    if (!coin(rng)) continue;
    const Triangle t = m.triangles[f];
    const auto c = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back((m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0);
    const Vec3 n = Normal(m, t);
    const int side = ProjectedOrientation(m, t, n);
    if (side == 0 || ProjectedOrientation(m, {t[0], t[1], c}, n) != side ||
        ProjectedOrientation(m, {t[1], t[2], c}, n) != side || ProjectedOrientation(m, {t[2], t[0], c}, n) != side) {
      m.positions.pop_back();  // the rounded centroid of a sliver may fall outside it
      continue;
    }
    m.triangles[f] = {t[0], t[1], c};
    m.triangles.push_back({t[1], t[2], c});
    m.triangles.push_back({t[2], t[0], c});
    if (!m.faceIds.empty()) m.faceIds.insert(m.faceIds.end(), 2, m.faceIds[f]);
    ++splits;
  }
  return splits;
}

Mesh Retriangulated(Mesh m, unsigned seed) {
  m.normals.clear();
  std::mt19937 rng(seed);
  int flips = 0;
  for (int round = 0; round < 4; ++round) flips += FlipRound(m, rng);
  const int splits = SplitSome(m, rng);
  flips += FlipRound(m, rng);
  std::printf("  re-triangulated: %d flips, %d centroid splits, %zu -> %zu triangles\n", flips, splits,
              m.triangles.size() - 2 * splits, m.triangles.size());
  EXPECT_GT(flips, 0);
  const ValidationReport report = Validate(m);
  EXPECT_TRUE(report.ValidSolid()) << "the re-triangulation broke the mesh: "
                                   << (report.defects.empty() ? std::string() : report.defects[0].Describe(m));
  return m;
}

// Samples every `step` px along the segments of one kind longer than 1e-6 px (shorter ones
// are points at the tolerance: zero-length edges of the boolean, 1e-17 long, appear or go
// with the triangulation around them).
std::vector<Vec2> Samples(const std::vector<ScreenSegment>& segs, LineKind kind, double step) {
  std::vector<Vec2> out;
  for (const ScreenSegment& s : segs) {
    if (s.kind != kind || (s.b - s.a).head<2>().norm() <= 1e-6) continue;
    const Vec2 a = s.a.head<2>(), b = s.b.head<2>();
    const int n = std::max(1, static_cast<int>((b - a).norm() / step));
    for (int i = 0; i <= n; ++i) out.push_back(a + (double(i) / n) * (b - a));
  }
  return out;
}

// The largest distance from a sample of `from` to the segments of `to` of the same kind.
double FarthestSample(const std::vector<ScreenSegment>& from, const std::vector<ScreenSegment>& to, LineKind kind) {
  constexpr double kCell = 8.0;
  std::map<std::pair<int, int>, std::vector<const ScreenSegment*>> grid;
  for (const ScreenSegment& s : to) {
    if (s.kind != kind) continue;
    const Vec2 lo = s.a.head<2>().cwiseMin(s.b.head<2>()), hi = s.a.head<2>().cwiseMax(s.b.head<2>());
    for (int i = int(std::floor(lo.x() / kCell)); i <= int(std::floor(hi.x() / kCell)); ++i)
      for (int j = int(std::floor(lo.y() / kCell)); j <= int(std::floor(hi.y() / kCell)); ++j) grid[{i, j}].push_back(&s);
  }
  double worst = 0;
  for (const Vec2& q : Samples(from, kind, 2.0)) {
    double best = INFINITY;
    const int ci = int(std::floor(q.x() / kCell)), cj = int(std::floor(q.y() / kCell));
    for (int i = ci - 1; i <= ci + 1; ++i)
      for (int j = cj - 1; j <= cj + 1; ++j) {
        const auto it = grid.find({i, j});
        if (it == grid.end()) continue;
        for (const ScreenSegment* s : it->second) {
          const Vec2 a = s->a.head<2>(), d = s->b.head<2>() - a;
          const double t = d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
          best = std::min(best, (a + t * d - q).norm());
        }
      }
    worst = std::max(worst, best);
  }
  return worst;
}

double Length(const std::vector<ScreenSegment>& segs, LineKind kind) {
  double sum = 0;
  for (const ScreenSegment& s : segs)
    if (s.kind == kind) sum += (s.b - s.a).head<2>().norm();
  return sum;
}

Camera ViewOf(const Mesh& m, const Vec3& towardEye) {
  BBox box;
  for (const Vec3& p : m.positions) box.Add(p);
  const Vec3 centre = 0.5 * (box.min + box.max);
  const double r = 0.5 * (box.max - box.min).norm();
  const Vec3 dir = towardEye.normalized();
  Camera c = Camera::LookAt(centre + 4 * r * dir, centre, std::abs(dir.z()) > 0.9 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  c.Orthographic(1.1 * r, 1.1 * r, r, 7 * r).Viewport(700, 700);
  return c;
}

void ExpectSameDrawing(const Mesh& original, unsigned seed) {
  const Mesh other = Retriangulated(original, seed);
  for (const Vec3& d : {Vec3(1, -1, 1), Vec3(1, -0.4, 0.25), Vec3(-0.2, 0.7, 1), Vec3(0.6, -1, 0.3)}) {
    const Camera cam = ViewOf(original, d);
    const std::vector<ScreenSegment> a = HiddenLineSegments({&original}, cam);
    const std::vector<ScreenSegment> b = HiddenLineSegments({&other}, cam);
    for (LineKind kind : {LineKind::kVisible, LineKind::kHidden}) {
      const double la = Length(a, kind), lb = Length(b, kind);
      std::printf("  view (%g, %g, %g) %s: %.6f px vs %.6f px\n", d.x(), d.y(), d.z(), Name(kind), la, lb);
      EXPECT_NEAR(la, lb, 1e-9 * la) << Name(kind) << " view " << d.transpose();
      EXPECT_LE(FarthestSample(a, b, kind), 1e-6) << Name(kind) << " view " << d.transpose();
      if (std::getenv("DBG")) {
      }
      EXPECT_LE(FarthestSample(b, a, kind), 1e-6) << Name(kind) << " view " << d.transpose();
    }
  }
}

TEST(FacetRetriangulation, SphereMinusCylindersDrawsTheSame) {
  // Given the boolean's output at $fn 32 and 128 (slivers along the cylinder walls), when every
  // planar facet is re-triangulated, then the drawing is unchanged.
  for (int fn : {32, 128}) {
    const OpenScadFragments f{.fn = double(fn)};
    const Solid sphere(OpenScadSphere(10, f));
    const Solid cylinder(OpenScadCylinder(30, 4, 4, true, f));
    Mat4 toY, toX;  // the axis z turned onto -y and onto x, exactly
    toY << 1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1;
    toX << 0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 0, 1;
    // On the exact engine: the test's own flips treat facets planar within 1e-9 as planar, and
    // on the fast engine's doubles (points off their plane by ulps) a flip can fold a facet.
    constexpr BooleanOptions kExact{BooleanEngine::kExact};
    const Solid part = Difference(Difference(Difference(sphere, cylinder, kExact), cylinder.Transformed(Transform::FromMatrix(toY)), kExact),
                                  cylinder.Transformed(Transform::FromMatrix(toX)), kExact);
    std::printf("fn %d\n", fn);
    ExpectSameDrawing(part.ToMesh(), 7u + fn);
  }
}

TEST(FacetRetriangulation, PrimitivesDrawTheSame) {
  // Given meshes whose facets are quads and polygons (a box, an OpenSCAD cylinder and sphere),
  // when re-triangulated, then the drawing is unchanged.
  const OpenScadFragments f{.fn = 48};
  std::printf("box\n");
  ExpectSameDrawing(Box(Vec3(2, 1, 0.5)), 1u);
  std::printf("cylinder\n");
  ExpectSameDrawing(OpenScadCylinder(3, 1, 0.6, false, f), 2u);
  std::printf("sphere\n");
  ExpectSameDrawing(OpenScadSphere(1, f), 3u);
}

}  // namespace
}  // namespace gestalt
