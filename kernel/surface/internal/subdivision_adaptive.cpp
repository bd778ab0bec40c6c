#include "kernel/surface/internal/subdivision_adaptive.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/surface/internal/cell_measure.h"
#include "kernel/surface/internal/subdivision_bound.h"
#include "kernel/surface/internal/limit_tree.h"

namespace gestalt::internal {
namespace {

namespace Sdc = OpenSubdiv::Sdc;

constexpr int kMaxDepth = 14;
constexpr std::size_t kMaxNodes = std::size_t{1} << 25;

using IPt = CellPt;
constexpr std::int32_t kOne = kCellOne;

// What the tessellation knows of a cell beyond its geometry.
struct State {
  bool split = false;       // children replace the cell in the mesh
  double bound = -1.0;      // proven bound of the standard triangulation (lazy)
  double floorBound = -1.0; // the same with pieces subdivided to the angle floor (lazy)
  double finalBound = 0.0;  // with the fan's term
  bool fan = false;
};

// Where a point of the surface lives: a base vertex, a base edge (parameter along it from its
// first vertex) or a base face (its parameter) — the same key from every face that holds it.
struct VKey {
  std::uint32_t kind = 0, id = 0;
  std::int32_t a = 0, b = 0;
  bool operator==(const VKey& o) const { return kind == o.kind && id == o.id && a == o.a && b == o.b; }
};
struct VKeyHash {
  std::size_t operator()(const VKey& k) const {
    std::uint64_t h = (std::uint64_t{k.kind} << 32 | k.id) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)) << 32 | static_cast<std::uint32_t>(k.b)) + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
    return static_cast<std::size_t>(h ^ (h >> 33));
  }
};

// A segment of a base face's domain (a cell's side, or its image in the face across a base edge).
struct Segment {
  int face;
  IPt a, b;
};

// A vertex strictly inside a cell's side: corner `corner` of leaf `node`, at fraction s from
// the side's first corner.
struct Extra {
  double s;
  int node, corner;
};

class Builder {
 public:
  Builder(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options)
      : tol_(tol), tree_(cage, options, kMaxNodes), loop_(tree_.Loop()) {}

  Tessellated Run() {
    std::vector<int> work(static_cast<std::size_t>(Base().GetNumFaces()));
    for (std::size_t f = 0; f < work.size(); ++f) work[f] = static_cast<int>(f);
    RefineAll(work);
    Leaves(&work);
    for (;;) {
      Settle(work);
      Tessellated out = Emit();
      if (tol_.angle <= 0.0 || out.angleError <= tol_.angle) return out;
      work.clear();
      if (!AngleSplits(out, &work)) return out;
    }
  }

 private:
  const Far::TopologyLevel& Base() const { return tree_.Base(); }
  const Cell& C(int i) const { return tree_[i]; }
  State& S(int i) {
    if (st_.size() < tree_.Size()) st_.resize(tree_.Size());
    return st_[static_cast<std::size_t>(i)];
  }
  const State& S(int i) const {
    static const State kFresh;  // a cell made since st_ last grew: not split, nothing known
    return static_cast<std::size_t>(i) < st_.size() ? st_[static_cast<std::size_t>(i)] : kFresh;
  }

  std::array<Vec3, 4> Corners(const Cell& n) const {
    std::array<Vec3, 4> x;
    for (int k = 0; k < 4; ++k) x[static_cast<std::size_t>(k)] = n.c[static_cast<std::size_t>(k < n.n ? k : 0)].position;
    return x;
  }

  double BoundAt(const Cell& n, double fine) const {
    const std::array<Vec3, 4> x = Corners(n);
    if (n.cc) {
      const Vec3 corner[2][2] = {{x[0], x[3]}, {x[1], x[2]}};
      return DeviationFromBilinear(*n.cc, corner) + (x[0] - x[1] + x[2] - x[3]).norm() / 4.0;
    }
    if (n.tri) {
      double worst = 0.0;
      for (int a = 0; a <= 4; ++a)
        for (int b = 0; a + b <= 4; ++b) {
          const Vec3 lin = (1.0 - (a + b) / 4.0) * x[0] + a / 4.0 * x[1] + b / 4.0 * x[2];
          worst = std::max(worst, (n.tri->coef[static_cast<std::size_t>(TriangleBezier::Index(4, a, b))] - lin).norm());
        }
      return worst;
    }
    return FaceBound(tree_.View(n), n.g, x, fine);
  }

  double Bound(int i) {
    if (S(i).bound < 0.0) S(i).bound = BoundAt(C(i), tol_.chordal / 8.0);
    return S(i).bound;
  }

  bool Split(int i) {
    if (C(i).depth >= kMaxDepth || !tree_.MakeChildren(i)) return false;
    S(i).split = true;
    splitLog_.push_back(i);
    tree_.DropPolynomial(i);  // only leaves evaluate their polynomial
    return true;
  }

  // Splits every cell reachable from `work` while its bound exceeds the tolerance.
  void RefineAll(std::vector<int> work) {
    while (!work.empty()) {
      const int i = work.back();
      work.pop_back();
      if (S(i).split) {
        for (int k = 0; k < 4; ++k) work.push_back(C(i).child + k);
        continue;
      }
      if (Bound(i) > tol_.chordal && Split(i)) {
        for (int k = 0; k < 4; ++k) work.push_back(C(i).child + k);
      }
    }
  }

  void Leaves(std::vector<int>* out) const {
    out->clear();
    std::vector<int> stack;
    for (int f = Base().GetNumFaces() - 1; f >= 0; --f) stack.push_back(f);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      if (!S(i).split) {
        out->push_back(i);
        continue;
      }
      for (int k = 3; k >= 0; --k) stack.push_back(C(i).child + k);
    }
  }

  // The base edge of side s of base face f, and whether it runs along the side.
  std::pair<int, bool> BaseEdge(int f, int s) const {
    const Far::ConstIndexArray fv = Base().GetFaceVertices(f);
    const int a = fv[s], b = fv[(s + 1) % fv.size()];
    const int e = Base().FindEdge(a, b);
    return {e, Base().GetEdgeVertices(e)[0] == a};
  }

  VKey EdgeKey(int f, int s, std::int32_t alongSide) const {
    const auto [e, forward] = BaseEdge(f, s);
    return {0, static_cast<std::uint32_t>(e), forward ? alongSide : kOne - alongSide, 0};
  }

  // The first base side a point of base face f lies on and its parameter along it, or -1.
  int BaseSide(const IPt& z, std::int32_t* along) const {
    for (int s = 0; s < (loop_ ? 3 : 4); ++s)
      if (OnBaseSide(z, s, along)) return s;
    return -1;
  }

  VKey PointKey(int f, const IPt& z) const {
    const Far::ConstIndexArray fv = Base().GetFaceVertices(f);
    std::int32_t along = 0;
    const int s = BaseSide(z, &along);
    if (s < 0) return {2, static_cast<std::uint32_t>(f), z[0], z[1]};
    if (along == 0) return {1, static_cast<std::uint32_t>(fv[s]), 0, 0};
    if (along == kOne) return {1, static_cast<std::uint32_t>(fv[(s + 1) % fv.size()]), 0, 0};
    return EdgeKey(f, s, along);
  }

  bool OnBaseSide(const IPt& z, int s, std::int32_t* along) const {
    if (loop_) {
      switch (s) {
        case 0: return z[1] == 0 && (*along = z[0], true);
        case 1: return z[0] + z[1] == kOne && (*along = z[1], true);
        default: return z[0] == 0 && (*along = kOne - z[1], true);
      }
    }
    switch (s) {
      case 0: return z[1] == 0 && (*along = z[0], true);
      case 1: return z[0] == kOne && (*along = z[1], true);
      case 2: return z[1] == kOne && (*along = kOne - z[0], true);
      default: return z[0] == 0 && (*along = kOne - z[1], true);
    }
  }

  static IPt FanPoint(const Cell& n) {
    if (n.n == 4) return {(n.p[0][0] + n.p[2][0]) / 2, (n.p[0][1] + n.p[2][1]) / 2};
    // Loop: the domain point (1/4, 1/4), a vertex two levels finer.
    return {n.p[0][0] + (n.p[1][0] - n.p[0][0] + n.p[2][0] - n.p[0][0]) / 4, n.p[0][1] + (n.p[1][1] - n.p[0][1] + n.p[2][1] - n.p[0][1]) / 4};
  }

  // The point of base side s at parameter `along` (from corner s).
  IPt OnSidePoint(int s, std::int32_t along) const {
    if (loop_) {
      switch (s) {
        case 0: return {along, 0};
        case 1: return {kOne - along, along};
        default: return {0, kOne - along};
      }
    }
    switch (s) {
      case 0: return {along, 0};
      case 1: return {kOne, along};
      case 2: return {kOne - along, kOne};
      default: return {0, kOne - along};
    }
  }

  // Side k of cell n as segments of the domains it borders on the other side: its own face's
  // (an interior side), or each other base face sharing the base edge it lies on.
  std::vector<Segment> Across(const Cell& n, int k) const {
    const IPt& a = n.p[static_cast<std::size_t>(k)];
    const IPt& b = n.p[static_cast<std::size_t>((k + 1) % n.n)];
    for (int s = 0; s < n.n; ++s) {
      std::int32_t u = 0, v = 0;
      if (!OnBaseSide(a, s, &u) || !OnBaseSide(b, s, &v)) continue;
      const auto [e, forward] = BaseEdge(n.face, s);
      std::vector<Segment> out;
      const Far::ConstIndexArray ef = Base().GetEdgeFaces(e);
      for (int i = 0; i < ef.size(); ++i) {
        if (ef[i] == n.face) continue;
        const Far::ConstIndexArray fe = Base().GetFaceEdges(ef[i]);
        for (int s2 = 0; s2 < fe.size(); ++s2) {
          if (BaseEdge(ef[i], s2).first != e) continue;
          const bool forward2 = BaseEdge(ef[i], s2).second;
          auto map = [&](std::int32_t w) {
            const std::int32_t t = forward ? w : kOne - w;
            return OnSidePoint(s2, forward2 ? t : kOne - t);
          };
          out.push_back({ef[i], map(u), map(v)});
        }
      }
      return out;
    }
    return {{n.face, a, b}};
  }

  // A point just to the right of the segment's midpoint (outside the cell whose side it is;
  // inside the face across a base edge): strictly inside a cell of every depth up to 14.
  static IPt Probe(const Segment& g) {
    const std::int32_t dx = g.b[0] - g.a[0], dy = g.b[1] - g.a[1];
    auto sgn = [](std::int32_t x) { return (x > 0) - (x < 0); };
    return {(g.a[0] + g.b[0]) / 2 + sgn(dy), (g.a[1] + g.b[1]) / 2 - sgn(dx)};
  }

  // The cell of base face f holding point z, at most `depth` deep (a leaf if shallower).
  int Locate(int f, const IPt& z, int depth) const {
    int i = f;
    while (S(i).split && C(i).depth < depth) {
      const int first = C(i).child;
      int next = first;
      for (int k = 0; k < 4; ++k)
        if (LimitTree::Contains(C(first + k), z)) next = first + k;
      i = next;
    }
    return i;
  }

  // Where z lies on segment g: -1 off it, else its fraction along it.
  static double Along(const Segment& g, const IPt& z) {
    const std::int64_t dx = g.b[0] - g.a[0], dy = g.b[1] - g.a[1], zx = z[0] - g.a[0], zy = z[1] - g.a[1];
    if (dx * zy - dy * zx != 0) return -1.0;
    const std::int64_t dot = dx * zx + dy * zy, len = dx * dx + dy * dy;
    if (dot < 0 || dot > len) return -1.0;
    return static_cast<double>(dot) / static_cast<double>(len);
  }

  // The vertices strictly inside side k of leaf i (leaf corners of finer cells across it),
  // ordered from corner k to corner k + 1.
  std::vector<Extra> Extras(int i, int k) const {
    const Cell& n = C(i);
    std::vector<Extra> out;
    for (const Segment& g : Across(n, k)) {
      const int across = Locate(g.face, Probe(g), n.depth);
      std::vector<int> stack;
      if (S(across).split) stack.push_back(across);
      while (!stack.empty()) {
        const int mi = stack.back();
        const Cell& m = C(mi);
        const bool split = S(mi).split;
        stack.pop_back();
        bool touches = false;
        for (int c = 0; c < m.n; ++c) {
          const double s = Along(g, m.p[static_cast<std::size_t>(c)]);
          if (s < 0.0) continue;
          touches = true;
          if (!split && s > 0.0 && s < 1.0) out.push_back({s, mi, c});
        }
        if (touches && split)
          for (int c = 0; c < 4; ++c) stack.push_back(m.child + c);
      }
    }
    std::sort(out.begin(), out.end(), [](const Extra& x, const Extra& y) { return x.s < y.s || (x.s == y.s && x.node < y.node); });
    out.erase(std::unique(out.begin(), out.end(), [](const Extra& x, const Extra& y) { return x.s == y.s; }), out.end());
    return out;
  }

  // The leaves whose sides a split of cell i may have given new vertices: its children (and
  // their descendants) and the leaves across its sides that are not finer than it.
  void Affected(int i, std::vector<int>* work) const {
    const Cell& n = C(i);
    for (int c = 0; c < 4; ++c) work->push_back(n.child + c);
    for (int k = 0; k < n.n; ++k)
      for (const Segment& g : Across(n, k)) {
        const int j = Locate(g.face, Probe(g), n.depth);
        if (!S(j).split) work->push_back(j);
      }
  }

  // Gives every leaf in `work` (and every leaf a split affects, transitively) its fan and its
  // bound; a leaf whose fan misses the tolerance splits.
  void Settle(std::vector<int> work) {
    while (!work.empty()) {
      const int i = work.back();
      work.pop_back();
      if (S(i).split) {
        for (int c = 0; c < 4; ++c) work.push_back(C(i).child + c);
        continue;
      }
      const double beta = Bound(i);
      double delta = 0.0;
      bool extra = false;
      {
        const Cell& n = C(i);
        for (int k = 0; k < n.n; ++k) {
          const Vec3& a = n.c[static_cast<std::size_t>(k)].position;
          const Vec3& b = n.c[static_cast<std::size_t>((k + 1) % n.n)].position;
          for (const Extra& e : Extras(i, k)) {
            extra = true;
            const Vec3& x = C(e.node).c[static_cast<std::size_t>(e.corner)].position;
            delta = std::max(delta, (x - ((1 - e.s) * a + e.s * b)).norm());
          }
        }
      }
      S(i).fan = extra;
      S(i).finalBound = beta;
      if (!extra) continue;
      const Vec3 sz = tree_.At(i, FanPoint(C(i))).position;
      const Cell& n = C(i);
      const std::array<Vec3, 4> x = Corners(n);
      if (n.n == 4) {
        const double d02 = (sz - 0.5 * (x[0] + x[2])).norm(), d13 = (sz - 0.5 * (x[1] + x[3])).norm();
        delta = std::max(delta, std::min(d02, d13));
      } else {
        delta = std::max(delta, (sz - (0.5 * x[0] + 0.25 * x[1] + 0.25 * x[2])).norm());
      }
      S(i).finalBound = beta + delta;
      if (S(i).finalBound <= tol_.chordal || !Split(i)) continue;
      splitLog_.clear();
      RefineAll({i});
      Affected(i, &work);
      for (int j : splitLog_) Affected(j, &work);
    }
  }

  bool AngleSplits(const Tessellated& t, std::vector<int>* work) {
    const double floor = eps::kAngleRefineFloor * tol_.chordal;
    std::vector<std::uint64_t> feature = SharpMeshEdges(t.mesh);
    std::vector<int> cells;
    ForEachNeighbourPair(t.mesh, feature, [&](std::uint32_t f, std::uint32_t g, double angle) {
      if (angle <= tol_.angle) return;
      cells.push_back(triangleCell_[f]);
      cells.push_back(triangleCell_[g]);
    });
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    bool any = false;
    for (int i : cells) {
      if (S(i).floorBound < 0.0) S(i).floorBound = C(i).cc || C(i).tri ? Bound(i) : BoundAt(C(i), floor / 8.0);
      if (S(i).floorBound <= floor) continue;
      splitLog_.clear();
      if (!Split(i)) continue;
      any = true;
      RefineAll({i});
      Affected(i, work);
      for (int j : splitLog_) Affected(j, work);
    }
    return any;
  }

  // Mesh edges on an infinitely sharp crease of the base level (both ends on it), sorted.
  std::vector<std::uint64_t> SharpMeshEdges(const Mesh& m) const {
    auto onEdge = [&](const VKey& k, int e) {
      if (k.kind == 0) return static_cast<int>(k.id) == e;
      if (k.kind != 1) return false;
      const Far::ConstIndexArray ev = Base().GetEdgeVertices(e);
      return static_cast<int>(k.id) == ev[0] || static_cast<int>(k.id) == ev[1];
    };
    auto sharp = [&](int e) { return Base().GetEdgeSharpness(e) >= Sdc::Crease::SHARPNESS_INFINITE; };
    std::vector<std::uint64_t> out;
    for (const Triangle& tr : m.triangles)
      for (int k = 0; k < 3; ++k) {
        const VKey& a = vertexKeys_[tr[k]];
        const VKey& b = vertexKeys_[tr[(k + 1) % 3]];
        int e = -1;
        if (a.kind == 0) e = static_cast<int>(a.id);
        else if (b.kind == 0) e = static_cast<int>(b.id);
        else if (a.kind == 1 && b.kind == 1) e = Base().FindEdge(static_cast<int>(a.id), static_cast<int>(b.id));
        if (e >= 0 && sharp(e) && onEdge(a, e) && onEdge(b, e)) out.push_back(internal::EdgeKey(tr[k], tr[(k + 1) % 3]));
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  std::uint32_t Vertex(const VKey& key, const LimitPoint& x, Mesh* m) {
    auto [it, fresh] = vertices_.emplace(key, static_cast<std::uint32_t>(m->positions.size()));
    if (fresh) {
      m->positions.push_back(x.position);
      m->normals.push_back(x.normal);
      vertexKeys_.push_back(key);
    } else {
      weldSlack_ = std::max(weldSlack_, (m->positions[it->second] - x.position).norm());
    }
    return it->second;
  }

  Tessellated Emit() {
    std::vector<int> leaves;
    Leaves(&leaves);
    Tessellated out;
    Mesh& m = out.mesh;
    vertices_.clear();
    vertexKeys_.clear();
    triangleCell_.clear();
    weldSlack_ = 0.0;
    double bound = 0.0;
    for (int i : leaves) {
      // The fan's centre first: PointLimit may grow the pool.
      const LimitPoint centre = S(i).fan ? tree_.At(i, FanPoint(C(i))) : LimitPoint{};
      const Cell& n = C(i);
      const State& st = S(i);
      bound = std::max(bound, st.finalBound);
      std::array<std::uint32_t, 4> v{};
      for (int k = 0; k < n.n; ++k) v[static_cast<std::size_t>(k)] = Vertex(PointKey(n.face, n.p[static_cast<std::size_t>(k)]), n.c[static_cast<std::size_t>(k)], &m);
      auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        m.triangles.push_back({a, b, c});
        triangleCell_.push_back(i);
      };
      if (!st.fan) {
        if (n.n == 3) {
          tri(v[0], v[1], v[2]);
        } else if ((m.positions[v[0]] - m.positions[v[2]]).squaredNorm() <= (m.positions[v[1]] - m.positions[v[3]]).squaredNorm()) {
          tri(v[0], v[1], v[2]);
          tri(v[0], v[2], v[3]);
        } else {
          tri(v[0], v[1], v[3]);
          tri(v[1], v[2], v[3]);
        }
        continue;
      }
      std::vector<std::uint32_t> ring;
      for (int k = 0; k < n.n; ++k) {
        ring.push_back(v[static_cast<std::size_t>(k)]);
        for (const Extra& e : Extras(i, k)) {
          const Cell& o = C(e.node);
          ring.push_back(Vertex(PointKey(o.face, o.p[static_cast<std::size_t>(e.corner)]), o.c[static_cast<std::size_t>(e.corner)], &m));
        }
      }
      const std::uint32_t z = Vertex(PointKey(n.face, FanPoint(n)), centre, &m);
      for (std::size_t k = 0; k < ring.size(); ++k) tri(z, ring[k], ring[(k + 1) % ring.size()]);
    }
    out.chordalError = bound + weldSlack_;
    out.angleError = MaxNormalAngle(m, SharpMeshEdges(m));
    return out;
  }

  Tolerance tol_;
  LimitTree tree_;
  bool loop_ = false;
  std::vector<State> st_;  // per cell of tree_
  std::unordered_map<VKey, std::uint32_t, VKeyHash> vertices_;
  std::vector<VKey> vertexKeys_;
  std::vector<int> triangleCell_;
  double weldSlack_ = 0.0;
  std::vector<int> splitLog_;  // cells split since it was cleared
};

}  // namespace

Tessellated AdaptiveLimit(const PolygonMesh& cage, const Tolerance& tol, const SubdivisionOptions& options) {
  return Builder(cage, tol, options).Run();
}

}  // namespace gestalt::internal
