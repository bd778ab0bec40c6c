#include "kernel/surface/internal/limit_tree.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt::internal {
namespace {

CellPt ToCell(const Vec2& p) {
  return {static_cast<std::int32_t>(std::lround(p.x() * kCellOne)), static_cast<std::int32_t>(std::lround(p.y() * kCellOne))};
}

LimitPoint FromDerivatives(const Vec3& x, const Vec3& du, const Vec3& dv, const Vec3& fallback) {
  const Vec3 nrm = du.cross(dv);
  return {x, nrm.norm() > 0.0 ? Vec3(nrm.normalized()) : fallback};
}

// Signed area test of uv against the cell's sides in doubles: the smallest of the cross products
// (>= 0 inside).
double Inside(const Cell& c, const Vec2& uv) {
  double worst = 1e300;
  for (int k = 0; k < c.n; ++k) {
    const Vec2 a = ToUnit(c.p[static_cast<std::size_t>(k)]), b = ToUnit(c.p[static_cast<std::size_t>((k + 1) % c.n)]);
    worst = std::min(worst, (b.x() - a.x()) * (uv.y() - a.y()) - (b.y() - a.y()) * (uv.x() - a.x()));
  }
  return worst;
}

}  // namespace

LimitTree::LimitTree(const PolygonMesh& cage, const SubdivisionOptions& options, std::size_t maxCells) : maxCells_(maxCells) {
  loop_ = options.scheme == SubdivisionScheme::kLoop;
  bool quads = true;
  for (const auto& f : cage.faces) quads = quads && f.size() == 4;
  base_ = loop_ || quads ? 0 : 1;
  global_ = BuildRefined(cage, base_, options);
  const std::vector<LimitPoint> limit = LimitOfLastLevel(global_);
  const Far::TopologyLevel& t = Base();
  for (int f = 0; f < t.GetNumFaces(); ++f) {
    const Far::ConstIndexArray fv = t.GetFaceVertices(f);
    Cell root;
    root.face = f;
    root.n = fv.size();
    root.p = root.n == 3 ? std::array<CellPt, 4>{CellPt{0, 0}, CellPt{kCellOne, 0}, CellPt{0, kCellOne}, CellPt{0, 0}}
                         : std::array<CellPt, 4>{CellPt{0, 0}, CellPt{kCellOne, 0}, CellPt{kCellOne, kCellOne}, CellPt{0, kCellOne}};
    for (int k = 0; k < root.n; ++k) root.c[static_cast<std::size_t>(k)] = limit[static_cast<std::size_t>(fv[k])];
    root.level = base_;
    root.g = f;
    Classify(root);
    cells_.push_back(std::move(root));
  }
}

LevelView LimitTree::View(const Cell& c) const {
  if (!c.ref) return {global_.refiner.get(), base_, &global_.levels[static_cast<std::size_t>(base_)]};
  return {c.ref->refiner.get(), c.level, &c.ref->levels[static_cast<std::size_t>(c.level)]};
}

void LimitTree::Classify(Cell& c) const {
  const LevelView v = View(c);
  if (loop_) {
    if (std::optional<std::array<Vec3, 15>> b = LoopPatch(v, c.g)) c.tri = TriangleBezier{4, std::vector<Vec3>(b->begin(), b->end())};
  } else {
    c.cc = CatmarkPatch(v, c.g);
  }
}

LimitPoint LimitTree::Polynomial(const Cell& c, const Vec2& uv) {
  const Vec2 o = ToUnit(c.p[0]), d = uv - o, e1 = ToUnit(c.p[1]) - o, e2 = ToUnit(c.p[c.n == 3 ? 2 : 3]) - o;
  const double det = e1.x() * e2.y() - e1.y() * e2.x();
  const Vec2 st((d.x() * e2.y() - d.y() * e2.x()) / det, (e1.x() * d.y() - e1.y() * d.x()) / det);
  Vec3 x, du, dv;
  if (c.cc) {
    c.cc->FirstDerivatives(st.x(), st.y(), x, du, dv);
  } else {
    c.tri->Evaluate(st, &x, &du, &dv);
  }
  return FromDerivatives(x, du, dv, c.c[0].normal);
}

bool LimitTree::MakeChildren(int i) {
  if (cells_[static_cast<std::size_t>(i)].child >= 0) return true;
  if (cells_[static_cast<std::size_t>(i)].stuck) return false;
  if (cells_.size() + 4 > maxCells_) {
    throw GeometryError("SubdivisionLimit: more than " + std::to_string(maxCells_) + " cells would be needed");
  }
  std::vector<Cell> kids;
  const Cell& n = cells_[static_cast<std::size_t>(i)];
  auto kid = [&](const std::vector<std::array<int, 2>>& half) {  // corners in halves of the local parameters
    Cell k;
    k.face = n.face;
    k.n = n.n;
    k.depth = n.depth + 1;
    const CellPt o = n.p[0], e1 = {n.p[1][0] - o[0], n.p[1][1] - o[1]};
    const CellPt& q = n.p[n.n == 3 ? 2 : 3];
    const CellPt e2 = {q[0] - o[0], q[1] - o[1]};
    for (int c = 0; c < n.n; ++c) {
      const int s = half[static_cast<std::size_t>(c)][0], t = half[static_cast<std::size_t>(c)][1];
      k.p[static_cast<std::size_t>(c)] = {o[0] + (s * e1[0] + t * e2[0]) / 2, o[1] + (s * e1[1] + t * e2[1]) / 2};
      int same = -1;
      for (int m = 0; m < n.n; ++m)
        if (n.p[static_cast<std::size_t>(m)] == k.p[static_cast<std::size_t>(c)]) same = m;
      k.c[static_cast<std::size_t>(c)] =
          same >= 0 ? n.c[static_cast<std::size_t>(same)] : Polynomial(n, ToUnit(k.p[static_cast<std::size_t>(c)]));
    }
    const Vec2 q0(half[0][0] / 2.0, half[0][1] / 2.0), q1(half[1][0] / 2.0, half[1][1] / 2.0);
    if (n.cc) {
      const Vec2 q2(half[2][0] / 2.0, half[2][1] / 2.0);
      k.cc = n.cc->SubPatch(std::min(q0.x(), q2.x()), std::max(q0.x(), q2.x()), std::min(q0.y(), q2.y()), std::max(q0.y(), q2.y()));
    } else {
      k.tri = n.tri->Sub(q0, q1, Vec2(half[2][0] / 2.0, half[2][1] / 2.0));
    }
    kids.push_back(std::move(k));
  };
  if (n.cc) {
    static constexpr int kLower[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const auto& [s, t] : kLower) kid({{s, t}, {s + 1, t}, {s + 1, t + 1}, {s, t + 1}});
  } else if (n.tri) {
    kid({{0, 0}, {1, 0}, {0, 1}});
    kid({{1, 0}, {2, 0}, {1, 1}});
    kid({{0, 1}, {1, 1}, {0, 2}});
    kid({{1, 0}, {1, 1}, {0, 1}});
  } else {
    std::shared_ptr<const Refined> ring;
    try {
      ring = std::make_shared<const Refined>(RefineRing(View(n), n.g));
    } catch (const InvalidInput&) {
      cells_[static_cast<std::size_t>(i)].stuck = true;
      return false;
    }
    const std::vector<LimitPoint> limit = LimitOfLastLevel(*ring);
    std::vector<Vec2> corners;
    for (int c = 0; c < n.n; ++c) corners.push_back(ToUnit(n.p[static_cast<std::size_t>(c)]));
    std::vector<std::pair<int, Vec2>> vp;
    ChildVertexParameters(*ring->refiner, 0, 0, corners, &vp);
    const Far::ConstIndexArray faces = ring->refiner->GetLevel(0).GetFaceChildFaces(0);
    for (int f = 0; f < faces.size(); ++f) {
      const Far::ConstIndexArray kv = ring->refiner->GetLevel(1).GetFaceVertices(faces[f]);
      Cell k;
      k.face = n.face;
      k.n = n.n;
      k.depth = n.depth + 1;
      k.ref = ring;
      k.level = 1;
      k.g = faces[f];
      for (int c = 0; c < kv.size(); ++c) {
        for (const auto& [v, x] : vp)
          if (v == kv[c]) k.p[static_cast<std::size_t>(c)] = ToCell(x);
        k.c[static_cast<std::size_t>(c)] = limit[static_cast<std::size_t>(kv[c])];
      }
      Classify(k);
      kids.push_back(std::move(k));
    }
  }
  cells_[static_cast<std::size_t>(i)].child = static_cast<int>(cells_.size());
  for (Cell& k : kids) cells_.push_back(std::move(k));
  return true;
}

void LimitTree::DropPolynomial(int i) {
  cells_[static_cast<std::size_t>(i)].cc.reset();
  cells_[static_cast<std::size_t>(i)].tri.reset();
}

bool LimitTree::Contains(const Cell& c, const CellPt& z) {
  for (int k = 0; k < c.n; ++k) {
    const CellPt& a = c.p[static_cast<std::size_t>(k)];
    const CellPt& b = c.p[static_cast<std::size_t>((k + 1) % c.n)];
    const std::int64_t cross = std::int64_t{b[0] - a[0]} * (z[1] - a[1]) - std::int64_t{b[1] - a[1]} * (z[0] - a[0]);
    if (cross < 0) return false;
  }
  return true;
}

LimitPoint LimitTree::At(int i, const CellPt& z) {
  for (;;) {
    const Cell& c = cells_[static_cast<std::size_t>(i)];
    for (int k = 0; k < c.n; ++k)
      if (c.p[static_cast<std::size_t>(k)] == z) return c.c[static_cast<std::size_t>(k)];
    if (c.cc || c.tri) return Polynomial(c, ToUnit(z));
    if (!MakeChildren(i)) throw GeometryError("SubdivisionLimit: the limit near a non-manifold vertex cannot be evaluated");
    const int first = cells_[static_cast<std::size_t>(i)].child;
    int next = -1;
    for (int k = 0; k < 4 && next < 0; ++k)
      if (Contains(cells_[static_cast<std::size_t>(first + k)], z)) next = first + k;
    if (next < 0) throw GeometryError("SubdivisionLimit: a parameter lies in no child cell");
    i = next;
  }
}

LimitPoint LimitTree::Evaluate(int f, const Vec2& uv) {
  int i = f;
  for (;;) {
    const Cell& c = cells_[static_cast<std::size_t>(i)];
    for (int k = 0; k < c.n; ++k)
      if (ToUnit(c.p[static_cast<std::size_t>(k)]) == uv) return c.c[static_cast<std::size_t>(k)];
    if (c.cc || c.tri) return Polynomial(c, uv);
    if (c.depth >= kMaxEvalDepth || !MakeChildren(i)) {
      // The nearest corner (the limit over the cell lies in the hull of its tiny ring).
      const Cell& d = cells_[static_cast<std::size_t>(i)];
      int best = 0;
      for (int k = 1; k < d.n; ++k)
        if ((ToUnit(d.p[static_cast<std::size_t>(k)]) - uv).squaredNorm() < (ToUnit(d.p[static_cast<std::size_t>(best)]) - uv).squaredNorm()) best = k;
      return d.c[static_cast<std::size_t>(best)];
    }
    const int first = cells_[static_cast<std::size_t>(i)].child;
    int next = first;
    double inside = -1e300;
    for (int k = 0; k < 4; ++k) {
      const double s = Inside(cells_[static_cast<std::size_t>(first + k)], uv);
      if (s > inside) inside = s, next = first + k;
    }
    i = next;
  }
}

}  // namespace gestalt::internal
