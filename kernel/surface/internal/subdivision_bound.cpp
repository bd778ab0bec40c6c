#include "kernel/surface/internal/subdivision_bound.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "kernel/core/error.h"
#include "kernel/surface/bezier_surface.h"
#include "kernel/surface/internal/cell_measure.h"

namespace gestalt::internal {
namespace {

using namespace OpenSubdiv;
using Coord = std::array<int, 2>;

constexpr int kMaxExtraDepth = 16;
constexpr int kNodeBudget = 4096;  // irregular pieces subdivided per level-L face

using Context = LevelView;

// The mesh's interpolant over the level-L face: bilinear (quad) or linear (triangle) in the
// face's parameters; corners at (0,0), (1,0), (1,1), (0,1) resp. (0,0), (1,0), (0,1).
struct Target {
  std::array<Vec3, 4> x;
  int n = 4;
  Vec3 At(const Vec2& p) const {
    const double u = p.x(), v = p.y();
    if (n == 3) return (1 - u - v) * x[0] + u * x[1] + v * x[2];
    return (1 - u) * (1 - v) * x[0] + u * (1 - v) * x[1] + u * v * x[2] + (1 - u) * v * x[3];
  }
};

bool IsCreaseEdge(const Far::TopologyLevel& t, int e) { return t.IsEdgeBoundary(e) || t.IsEdgeInfSharp(e); }

enum class Corner { kSmooth, kCrease, kIrregular };

// A corner is regular when it is smooth with the regular valence, or on a boundary or
// infinitely sharp crease with exactly two crease edges and the regular valence on either side;
// semi-sharp edges and vertex sharpness make it irregular.
Corner Classify(const Far::TopologyLevel& t, int v, bool loop, std::array<int, 2>* creaseEnds) {
  if (t.IsVertexNonManifold(v) || t.GetVertexSharpness(v) > 0.0f) return Corner::kIrregular;
  const Far::ConstIndexArray ve = t.GetVertexEdges(v);
  int creases = 0;
  for (int k = 0; k < ve.size(); ++k) {
    const bool c = IsCreaseEdge(t, ve[k]);
    if (!c && t.GetEdgeSharpness(ve[k]) > 0.0f) return Corner::kIrregular;
    if (!c) continue;
    if (creases < 2) {
      const Far::ConstIndexArray ev = t.GetEdgeVertices(ve[k]);
      (*creaseEnds)[static_cast<std::size_t>(creases)] = ev[0] == v ? ev[1] : ev[0];
    }
    ++creases;
  }
  const bool boundary = t.IsVertexBoundary(v);
  const Sdc::Crease::Rule rule = t.GetVertexRule(v);
  const int regular = loop ? 6 : 4;
  if (creases == 0) return !boundary && ve.size() == regular && rule == Sdc::Crease::RULE_SMOOTH ? Corner::kSmooth : Corner::kIrregular;
  if (creases != 2 || rule != Sdc::Crease::RULE_CREASE) return Corner::kIrregular;
  const int faces = t.GetVertexFaces(v).size();
  if (loop) return (boundary ? ve.size() == 4 && faces == 3 : ve.size() == 6 && faces == 6) ? Corner::kCrease : Corner::kIrregular;
  return (boundary ? ve.size() == 3 && faces == 2 : ve.size() == 4 && faces == 4) ? Corner::kCrease : Corner::kIrregular;
}

// The faces sharing a vertex with g (g first).
std::vector<int> RingFaces(const Far::TopologyLevel& t, int g) {
  std::vector<int> ring{g};
  const Far::ConstIndexArray fv = t.GetFaceVertices(g);
  for (int k = 0; k < fv.size(); ++k) {
    const Far::ConstIndexArray vf = t.GetVertexFaces(fv[k]);
    for (int i = 0; i < vf.size(); ++i)
      if (std::find(ring.begin(), ring.end(), vf[i]) == ring.end()) ring.push_back(vf[i]);
  }
  return ring;
}

// Lattice coordinates of the ring's vertices, spread from g across edges that are no creases
// (a quad's neighbour continues the grid, a triangle's is its reflection). False when the
// spread is inconsistent (not a regular lattice).
bool LatticeCoords(const Far::TopologyLevel& t, int g, const std::vector<int>& ring, std::vector<std::pair<int, Coord>>* coords) {
  static constexpr Coord kQuad[4] = {{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}};
  static constexpr Coord kTri[3] = {{{0, 0}}, {{1, 0}}, {{0, 1}}};
  coords->clear();
  auto find = [&](int v) -> const Coord* {
    for (const auto& [w, c] : *coords)
      if (w == v) return &c;
    return nullptr;
  };
  auto set = [&](int v, const Coord& c) {
    if (const Coord* have = find(v)) return *have == c;
    for (const auto& [w, d] : *coords)
      if (d == c) return false;
    coords->emplace_back(v, c);
    return true;
  };
  const Far::ConstIndexArray gv = t.GetFaceVertices(g);
  for (int k = 0; k < gv.size(); ++k) coords->emplace_back(gv[k], gv.size() == 3 ? kTri[k] : kQuad[k]);
  std::vector<int> done{g}, queue{g};
  while (!queue.empty()) {
    const int f = queue.back();
    queue.pop_back();
    const Far::ConstIndexArray w = t.GetFaceVertices(f);
    const int n = w.size();
    for (int i = 0; i < n; ++i) {
      const int a = w[i], b = w[(i + 1) % n];
      const int e = t.FindEdge(a, b);
      if (IsCreaseEdge(t, e)) continue;
      const Far::ConstIndexArray ef = t.GetEdgeFaces(e);
      if (ef.size() != 2) return false;
      const int h = ef[0] == f ? ef[1] : ef[0];
      if (std::find(ring.begin(), ring.end(), h) == ring.end() || std::find(done.begin(), done.end(), h) != done.end()) continue;
      const Far::ConstIndexArray hv = t.GetFaceVertices(h);
      if (hv.size() != n) return false;
      int pb = 0;
      while (pb < n && hv[pb] != b) ++pb;
      if (pb == n || hv[(pb + 1) % n] != a) return false;
      const Coord ca = *find(a), cb = *find(b);
      if (n == 3) {
        const Coord c = *find(w[(i + 2) % 3]);
        if (!set(hv[(pb + 2) % 3], {ca[0] + cb[0] - c[0], ca[1] + cb[1] - c[1]})) return false;
      } else {
        const Coord ap = *find(w[(i + n - 1) % n]), bp = *find(w[(i + 2) % n]);
        if (!set(hv[(pb + 2) % 4], {2 * ca[0] - ap[0], 2 * ca[1] - ap[1]})) return false;
        if (!set(hv[(pb + 3) % 4], {2 * cb[0] - bp[0], 2 * cb[1] - bp[1]})) return false;
      }
      done.push_back(h);
      queue.push_back(h);
    }
  }
  return true;
}

// Classifies g's corners; false if one is irregular. Crease corners' crease ends are returned.
bool RegularCorners(const Context& c, int g, std::vector<std::pair<int, std::array<int, 2>>>* creaseCorners) {
  const Far::ConstIndexArray gv = c.T().GetFaceVertices(g);
  for (int k = 0; k < gv.size(); ++k) {
    std::array<int, 2> ends{};
    const Corner kind = Classify(c.T(), gv[k], c.Loop(), &ends);
    if (kind == Corner::kIrregular) return false;
    if (kind == Corner::kCrease) creaseCorners->emplace_back(gv[k], ends);
  }
  return true;
}

// Whether the crease through each crease corner passes straight through it in the lattice.
bool CreasesStraight(const std::vector<std::pair<int, Coord>>& coords,
                     const std::vector<std::pair<int, std::array<int, 2>>>& creaseCorners) {
  auto coordOf = [&](int v) -> const Coord* {
    for (const auto& [w, x] : coords)
      if (w == v) return &x;
    return nullptr;
  };
  for (const auto& [v, ends] : creaseCorners) {
    const Coord *x = coordOf(v), *e0 = coordOf(ends[0]), *e1 = coordOf(ends[1]);
    if (!e0 || !e1 || (*e0)[0] + (*e1)[0] != 2 * (*x)[0] || (*e0)[1] + (*e1)[1] != 2 * (*x)[1]) return false;
  }
  return true;
}

// The 4 x 4 B-spline control points of a regular Catmull–Clark face (net[i][j] at lattice
// (i − 1, j − 1)), phantom rows / columns extrapolated across boundaries and sharp creases.
bool CatmarkNet(const Context& c, int g, const std::vector<int>& ring, std::array<std::array<Vec3, 4>, 4>* net) {
  std::vector<std::pair<int, std::array<int, 2>>> creaseCorners;
  if (!RegularCorners(c, g, &creaseCorners)) return false;
  std::vector<std::pair<int, Coord>> coords;
  if (!LatticeCoords(c.T(), g, ring, &coords)) return false;
  bool have[4][4] = {};
  for (const auto& [v, x] : coords) {
    if (x[0] < -1 || x[0] > 2 || x[1] < -1 || x[1] > 2) return false;
    have[x[0] + 1][x[1] + 1] = true;
    (*net)[static_cast<std::size_t>(x[0] + 1)][static_cast<std::size_t>(x[1] + 1)] = c.P(v);
  }
  if (!CreasesStraight(coords, creaseCorners)) return false;
  const bool row0 = !have[1][0] || !have[2][0], row3 = !have[1][3] || !have[2][3];
  const bool col0 = !have[0][1] || !have[0][2], col3 = !have[3][1] || !have[3][2];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const bool phantom = (j == 0 && row0) || (j == 3 && row3) || (i == 0 && col0) || (i == 3 && col3);
      if (!have[i][j] && !phantom) return false;
    }
  auto& n = *net;
  for (int j = row0 ? 1 : 0; j <= (row3 ? 2 : 3); ++j) {  // columns first, then rows (corners: both)
    if (col0) n[0][j] = 2 * n[1][j] - n[2][j];
    if (col3) n[3][j] = 2 * n[2][j] - n[1][j];
  }
  for (int i = 0; i < 4; ++i) {
    if (row0) n[i][0] = 2 * n[i][1] - n[i][2];
    if (row3) n[i][3] = 2 * n[i][2] - n[i][1];
  }
  return true;
}

// The 12 ring points of a regular Loop triangle in lattice order (kLoopRing).
constexpr Coord kLoopRing[12] = {{{-1, 0}}, {{-1, 1}}, {{-1, 2}}, {{0, -1}}, {{0, 0}}, {{0, 1}},
                                 {{0, 2}},  {{1, -1}}, {{1, 0}},  {{1, 1}},  {{2, -1}}, {{2, 0}}};

// The 12 points of a regular Loop triangle (kLoopRing order), and the mesh vertex of each (-1
// for a phantom). Across a boundary or infinitely sharp crease (straight through its corners)
// the missing lattice points are phantoms, the mirror P = A + B − C of the ring point C across
// the crease edge AB: the regular rules on the extended lattice then give the crease rules
// ((1, 6, 1) / 8 at a crease vertex, the midpoint on a crease edge), so the box spline of the
// extended ring is the limit on g's side of the crease.
bool LoopNet(const Context& c, int g, const std::vector<int>& ring, std::array<Vec3, 12>* pts, std::array<int, 12>* idx) {
  std::vector<std::pair<int, std::array<int, 2>>> creaseCorners;
  if (!RegularCorners(c, g, &creaseCorners)) return false;
  std::vector<std::pair<int, Coord>> coords;
  if (!LatticeCoords(c.T(), g, ring, &coords)) return false;
  idx->fill(-1);
  std::array<bool, 12> have{};
  auto slotOf = [](const Coord& x) {
    const Coord* slot = std::find(std::begin(kLoopRing), std::end(kLoopRing), x);
    return slot == std::end(kLoopRing) ? -1 : static_cast<int>(slot - kLoopRing);
  };
  for (const auto& [v, x] : coords) {
    const int k = slotOf(x);
    if (k < 0) return false;
    (*idx)[static_cast<std::size_t>(k)] = v;
    (*pts)[static_cast<std::size_t>(k)] = c.P(v);
    have[static_cast<std::size_t>(k)] = true;
  }
  if (!CreasesStraight(coords, creaseCorners)) return false;
  auto adjacent = [](const Coord& a, const Coord& b) {
    const int dx = b[0] - a[0], dy = b[1] - a[1];
    return (std::abs(dx) + std::abs(dy) == 1) || (dx == -dy && std::abs(dx) == 1);
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (int m = 0; m < 12; ++m) {
      if (have[static_cast<std::size_t>(m)]) continue;
      const Coord x = kLoopRing[m];
      for (int a = 0; a < 12 && !have[static_cast<std::size_t>(m)]; ++a)
        for (int b = a + 1; b < 12 && !have[static_cast<std::size_t>(m)]; ++b) {
          const int va = (*idx)[static_cast<std::size_t>(a)], vb = (*idx)[static_cast<std::size_t>(b)];
          const Coord pa = kLoopRing[a], pb = kLoopRing[b];
          if (va < 0 || vb < 0 || !adjacent(pa, pb) || !adjacent(pa, x) || !adjacent(pb, x)) continue;
          const int e = c.T().FindEdge(va, vb);
          if (e < 0 || !IsCreaseEdge(c.T(), e)) continue;
          const int mc = slotOf({pa[0] + pb[0] - x[0], pa[1] + pb[1] - x[1]});
          if (mc < 0 || !have[static_cast<std::size_t>(mc)]) continue;
          (*pts)[static_cast<std::size_t>(m)] = (*pts)[static_cast<std::size_t>(a)] + (*pts)[static_cast<std::size_t>(b)] - (*pts)[static_cast<std::size_t>(mc)];
          have[static_cast<std::size_t>(m)] = true;
          progress = true;
        }
    }
  }
  return std::all_of(have.begin(), have.end(), [](bool h) { return h; });
}

// Domain points (a/4, b/4) of the quartic triangular Bézier net, a along corner 0 -> 1, b
// along corner 0 -> 2.
std::vector<Coord> QuarticDomain() {
  std::vector<Coord> d;
  for (int a = 0; a <= 4; ++a)
    for (int b = 0; a + b <= 4; ++b) d.push_back({{a, b}});
  return d;
}

struct Ring12 {
  std::array<double, 12> w{};
  void Clear(void* = nullptr) { w.fill(0.0); }
  void AddWithWeight(const Ring12& s, float x) { AddWithWeight(s, static_cast<double>(x)); }
  void AddWithWeight(const Ring12& s, double x) {
    for (std::size_t k = 0; k < 12; ++k) w[k] += x * s.w[k];
  }
};

// The quartic Bézier coefficients of the regular Loop patch as combinations of its 12 ring
// points, from OpenSubdiv itself: on a periodic all-valence-6 lattice, the exact limit of the
// ring's unit primvars at the 15 domain points (vertices two levels finer), then the Bernstein
// interpolation solved (a quartic is determined by its values at the domain points).
const Eigen::Matrix<double, 15, 12>& LoopBezierMatrix() {
  static const Eigen::Matrix<double, 15, 12> matrix = [] {
    const int n = 8;
    PolygonMesh lattice;
    auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + n) % n) * n + (j + n) % n); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) lattice.positions.emplace_back(i, j, 0.0);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        lattice.faces.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        lattice.faces.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    const Refined r = BuildRefined(lattice, 2, {.scheme = SubdivisionScheme::kLoop});
    const Context c0{r.refiner.get(), 0, &r.levels[0]};
    std::array<int, 12> ring{};
    std::array<Vec3, 12> pts;
    if (!LoopNet(c0, 0, RingFaces(c0.T(), 0), &pts, &ring) || *std::min_element(ring.begin(), ring.end()) < 0) throw GeometryError("Subdivision: the regular Loop lattice is not regular");
    std::vector<std::vector<Ring12>> data(3);
    data[0].resize(lattice.positions.size());
    for (std::size_t k = 0; k < 12; ++k) data[0][static_cast<std::size_t>(ring[k])].w[k] = 1.0;
    Far::PrimvarRefinerReal<double> pr(*r.refiner);
    for (int l = 1; l <= 2; ++l) {
      data[static_cast<std::size_t>(l)].resize(static_cast<std::size_t>(r.refiner->GetLevel(l).GetNumVertices()));
      const Ring12* src = data[static_cast<std::size_t>(l - 1)].data();
      Ring12* dst = data[static_cast<std::size_t>(l)].data();
      pr.Interpolate(l, src, dst);
    }
    std::vector<Ring12> limit(data[2].size());
    const Ring12* last = data[2].data();
    Ring12* lim = limit.data();
    pr.Limit(last, lim);
    // Parameters of the level-2 vertices over face 0.
    std::vector<std::pair<int, Vec2>> p1, p2;
    ChildVertexParameters(*r.refiner, 0, 0, {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, &p1);
    const Far::ConstIndexArray kids = r.refiner->GetLevel(0).GetFaceChildFaces(0);
    for (int k = 0; k < kids.size(); ++k) {
      const Far::ConstIndexArray kv = r.refiner->GetLevel(1).GetFaceVertices(kids[k]);
      std::vector<Vec2> params;
      for (int i = 0; i < kv.size(); ++i)
        for (const auto& [v, p] : p1)
          if (v == kv[i]) params.push_back(p);
      ChildVertexParameters(*r.refiner, 1, kids[k], params, &p2);
    }
    const std::vector<Coord> dom = QuarticDomain();
    Eigen::Matrix<double, 15, 15> bern;
    Eigen::Matrix<double, 15, 12> values;
    for (std::size_t q = 0; q < dom.size(); ++q) {
      const Vec2 x(dom[q][0] / 4.0, dom[q][1] / 4.0);
      int vertex = -1;
      for (const auto& [v, p] : p2)
        if ((p - x).norm() < 1e-12) vertex = v;
      if (vertex < 0) throw GeometryError("Subdivision: a Loop domain point has no vertex two levels finer");
      for (std::size_t k = 0; k < 12; ++k) values(static_cast<int>(q), static_cast<int>(k)) = limit[static_cast<std::size_t>(vertex)].w[k];
      for (std::size_t l = 0; l < dom.size(); ++l) {
        const int a = dom[l][0], b = dom[l][1], rest = 4 - a - b;
        const double coef = 24.0 / (std::tgamma(a + 1) * std::tgamma(b + 1) * std::tgamma(rest + 1));
        bern(static_cast<int>(q), static_cast<int>(l)) = coef * std::pow(x.x(), a) * std::pow(x.y(), b) * std::pow(1 - x.x() - x.y(), rest);
      }
    }
    return Eigen::Matrix<double, 15, 12>(bern.fullPivLu().solve(values));
  }();
  return matrix;
}

// The bicubic Bézier form of a regular Catmull–Clark face's 4 x 4 B-spline points (uniform
// cubic B-spline to Bézier, per direction).
BezierSurface CatmarkBezier(const std::array<std::array<Vec3, 4>, 4>& net) {
  static constexpr double kM[4][4] = {{1 / 6.0, 4 / 6.0, 1 / 6.0, 0}, {0, 4 / 6.0, 2 / 6.0, 0},
                                      {0, 2 / 6.0, 4 / 6.0, 0},       {0, 1 / 6.0, 4 / 6.0, 1 / 6.0}};
  std::vector<Vec3> pts(16, Vec3::Zero());
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) pts[static_cast<std::size_t>(i * 4 + j)] += kM[i][a] * kM[j][b] * net[a][b];
  return BezierSurface(3, 3, std::move(pts));
}

std::array<Vec3, 15> LoopBezier(const std::array<Vec3, 12>& pts) {
  const Eigen::Matrix<double, 15, 12>& m = LoopBezierMatrix();
  std::array<Vec3, 15> out;
  for (int k = 0; k < 15; ++k) {
    Vec3 b = Vec3::Zero();
    for (int i = 0; i < 12; ++i) b += m(k, i) * pts[static_cast<std::size_t>(i)];
    out[static_cast<std::size_t>(k)] = b;
  }
  return out;
}

// Whether a parameter lies on a side of the level-L face's domain (exact: parameters are dyadic).
bool OnSide(const Vec2& p, bool triangle) {
  if (triangle) return p.x() == 0.0 || p.y() == 0.0 || p.x() + p.y() == 1.0;
  return p.x() == 0.0 || p.x() == 1.0 || p.y() == 0.0 || p.y() == 1.0;
}

struct Bounder {
  const Target& target;
  double fine;
  int budget = kNodeBudget;

  // The reparametrisation's value for a surface point X: its closest point on the side of the
  // domain through the side parameters a, b (a segment: L_f is linear there), or (sides ==
  // false, quads) on L_f by Gauss–Newton from `start`, kept in the square.
  Vec2 OnSideNearest(const Vec2& a, const Vec2& b, const Vec3& x) const {
    const Vec3 la = target.At(a), lb = target.At(b);
    const double len = (lb - la).squaredNorm();
    const double t = len > 0.0 ? std::clamp((x - la).dot(lb - la) / len, 0.0, 1.0) : 0.5;
    return a + t * (b - a);
  }
  Vec2 Nearest(Vec2 q, const Vec3& x) const {
    const auto& c = target.x;
    for (int it = 0; it < 4; ++it) {
      const double u = q.x(), v = q.y();
      Eigen::Matrix<double, 3, 2> j;
      j.col(0) = (1 - v) * (c[1] - c[0]) + v * (c[2] - c[3]);
      j.col(1) = (1 - u) * (c[3] - c[0]) + u * (c[2] - c[1]);
      const Eigen::Matrix2d jtj = j.transpose() * j;
      if (std::abs(jtj.determinant()) <= 1e-300) break;
      q += jtj.inverse() * (j.transpose() * (x - target.At(q)));
      q = q.cwiseMax(0.0).cwiseMin(1.0);
    }
    return q;
  }

  // sup over the piece g of |S(u, v) − L_f(φ(u, v))|: p are its corners' parameters in the
  // level-L face, q = φ(p) their reparametrised values (φ bilinear resp. affine on the piece).
  double Piece(const Context& c, int g, const std::vector<Vec2>& p, const std::vector<Vec2>& q, int depth) {
    const std::vector<int> ring = RingFaces(c.T(), g);
    if (c.Loop()) {
      std::array<int, 12> idx{};
      std::array<Vec3, 12> pts;
      if (LoopNet(c, g, ring, &pts, &idx)) {
        const std::array<Vec3, 15> bez = LoopBezier(pts);
        const std::vector<Coord> dom = QuarticDomain();
        double worst = 0.0;
        for (int k = 0; k < 15; ++k) {
          const Vec3& b = bez[static_cast<std::size_t>(k)];
          const double s = dom[static_cast<std::size_t>(k)][0] / 4.0, t = dom[static_cast<std::size_t>(k)][1] / 4.0;
          worst = std::max(worst, (b - target.At(q[0] + s * (q[1] - q[0]) + t * (q[2] - q[0]))).norm());
        }
        return worst;
      }
    } else {
      std::array<std::array<Vec3, 4>, 4> net;
      if (CatmarkNet(c, g, ring, &net)) {
        const Vec3 corner[2][2] = {{target.At(q[0]), target.At(q[3])}, {target.At(q[1]), target.At(q[2])}};
        // L_f∘φ is biquadratic; it differs from the bilinear interpolant of its corner values
        // only by twist·(φu φv − its interpolant), at most |twist|/4 (|∂sφu|·|∂sφv| +
        // |∂tφu|·|∂tφv|) (the second-difference bound of bilinear interpolation).
        auto span = [](double a, double b) { return std::max(std::abs(a), std::abs(b)); };
        const Vec2 ds0 = q[1] - q[0], ds1 = q[2] - q[3], dt0 = q[3] - q[0], dt1 = q[2] - q[1];
        const double distortion = (target.x[0] - target.x[1] + target.x[2] - target.x[3]).norm() / 4.0 *
                                  (span(ds0.x(), ds1.x()) * span(ds0.y(), ds1.y()) + span(dt0.x(), dt1.x()) * span(dt0.y(), dt1.y()));
        return DeviationFromBilinear(CatmarkBezier(net), corner) + distortion;
      }
    }
    // Irregular: S over g is in the hull of the ring; L_f∘φ over g is in L_f of the box of q
    // (quads; L_f is bilinear, so the farthest point of L_f(box) from P is at a box corner) or
    // of the triangle of q (L_f linear).
    std::vector<Vec2> far = q;
    if (!c.Loop()) {
      Vec2 lo = q[0], hi = q[0];
      for (const Vec2& x : q) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      far = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
    }
    double hull = 0.0;
    for (int f : ring) {
      const Far::ConstIndexArray fv = c.T().GetFaceVertices(f);
      for (int i = 0; i < fv.size(); ++i)
        for (const Vec2& x : far) hull = std::max(hull, (c.P(fv[i]) - target.At(x)).norm());
    }
    if (hull <= fine || depth >= kMaxExtraDepth || --budget <= 0) return hull;
    Refined r;
    try {
      r = RefineRing(c, g);
    } catch (const InvalidInput&) {
      return hull;  // OpenSubdiv refused the ring (non-manifold): the hull figure stands
    }
    const std::vector<LimitPoint> limit = LimitOfLastLevel(r);
    // Child vertices: corners, edge points, centre (ChildVertexParameters' order). φ keeps the
    // corners, moves a point on a side of the domain to the nearest point of L_f on that side
    // and a quad's centre to its nearest point on L_f (so φ maps each side into itself and the
    // square onto itself), and interpolates the other edge points linearly (so φ stays
    // continuous across the edge to a neighbouring piece that is not subdivided).
    std::vector<std::pair<int, Vec2>> vp, vq;
    ChildVertexParameters(*r.refiner, 0, 0, p, &vp);  // g is the ring's face 0
    ChildVertexParameters(*r.refiner, 0, 0, q, &vq);
    const std::size_t n = p.size();
    const bool triangle = n == 3;
    for (std::size_t k = n; k < vq.size(); ++k) {
      const Vec3& x = limit[static_cast<std::size_t>(vq[k].first)].position;
      if (k == 2 * n) {
        vq[k].second = Nearest(vq[k].second, x);
      } else if (OnSide(vp[k].second, triangle)) {
        // The side through this edge: the two domain corners on the line of the edge's ends.
        const std::vector<Vec2> dc = triangle ? std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}
                                              : std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
        const Vec2 m = vp[k].second;
        for (std::size_t i = 0; i < dc.size(); ++i) {
          const Vec2 a = dc[i], b = dc[(i + 1) % dc.size()];
          const Vec2 d = b - a;
          if (std::abs(d.x() * (m.y() - a.y()) - d.y() * (m.x() - a.x())) == 0.0) {
            vq[k].second = OnSideNearest(a, b, x);
            break;
          }
        }
      }
    }
    const Context child{r.refiner.get(), 1, &r.levels[1]};
    const Far::ConstIndexArray kids = r.refiner->GetLevel(0).GetFaceChildFaces(0);
    double worst = 0.0;
    for (int k = 0; k < kids.size(); ++k) {
      const Far::ConstIndexArray kv = child.T().GetFaceVertices(kids[k]);
      std::vector<Vec2> kp, kq;
      for (int i = 0; i < kv.size(); ++i)
        for (std::size_t j = 0; j < vp.size(); ++j)
          if (vp[j].first == kv[i]) kp.push_back(vp[j].second), kq.push_back(vq[j].second);
      worst = std::max(worst, Piece(child, kids[k], kp, kq, depth + 1));
    }
    return worst;
  }
};

}  // namespace

Refined RefineRing(const LevelView& c, int g) {
  const std::vector<int> ring = RingFaces(c.T(), g);
  PolygonMesh local;
  SubdivisionOptions opts{.scheme = c.Loop() ? SubdivisionScheme::kLoop : SubdivisionScheme::kCatmullClark};
  std::vector<int> vmap;
  auto localIndex = [&](int v) {
    auto it = std::find(vmap.begin(), vmap.end(), v);
    if (it != vmap.end()) return static_cast<std::uint32_t>(it - vmap.begin());
    vmap.push_back(v);
    local.positions.push_back(c.P(v));
    return static_cast<std::uint32_t>(vmap.size() - 1);
  };
  for (int f : ring) {
    const Far::ConstIndexArray fv = c.T().GetFaceVertices(f);
    const Far::ConstIndexArray fe = c.T().GetFaceEdges(f);
    std::vector<std::uint32_t> face;
    for (int i = 0; i < fv.size(); ++i) face.push_back(localIndex(fv[i]));
    local.faces.push_back(face);
    for (int i = 0; i < fe.size(); ++i) {
      const float sharp = c.T().GetEdgeSharpness(fe[i]);
      if (sharp <= 0.0f || c.T().IsEdgeBoundary(fe[i])) continue;
      const Far::ConstIndexArray ev = c.T().GetEdgeVertices(fe[i]);
      const Crease cr{localIndex(ev[0]), localIndex(ev[1]), static_cast<double>(sharp)};
      const bool seen = std::any_of(opts.creases.begin(), opts.creases.end(), [&](const Crease& o) {
        return std::minmax(o.a, o.b) == std::minmax(cr.a, cr.b);
      });
      if (!seen) opts.creases.push_back(cr);
    }
  }
  return BuildRefined(local, 1, opts);
}

std::optional<BezierSurface> CatmarkPatch(const LevelView& c, int g) {
  std::array<std::array<Vec3, 4>, 4> net;
  if (!CatmarkNet(c, g, RingFaces(c.T(), g), &net)) return std::nullopt;
  return CatmarkBezier(net);
}

std::optional<std::array<Vec3, 15>> LoopPatch(const LevelView& c, int g) {
  std::array<int, 12> idx{};
  std::array<Vec3, 12> pts;
  if (!LoopNet(c, g, RingFaces(c.T(), g), &pts, &idx)) return std::nullopt;
  return LoopBezier(pts);
}

double FaceBound(const LevelView& c, int g, const std::array<Vec3, 4>& corners, double fine) {
  Target target;
  target.n = c.T().GetFaceVertices(g).size();
  target.x = corners;
  const std::vector<Vec2> params = target.n == 3 ? std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}
                                                 : std::vector<Vec2>{Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  Bounder b{target, fine};
  double bound = b.Piece(c, g, params, params, 0);
  if (target.n == 4) bound += (corners[0] - corners[1] + corners[2] - corners[3]).norm() / 4.0;
  return bound;
}

}  // namespace gestalt::internal
