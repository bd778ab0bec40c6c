#include "kernel/surface/patch_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <unordered_map>

#include "kernel/core/error.h"
#include "kernel/mesh/weld.h"
#include "kernel/surface/internal/bernstein.h"
#include "kernel/surface/internal/cell_measure.h"

namespace gestalt {
namespace {

using internal::AngleBetween;
using internal::CellMeasure;
using internal::Project;

// Union-find over patch directions (node 2p: u of patch p, 2p+1: v) with the parity of the
// orientation relative to the parent.
struct Classes {
  std::vector<int> parent;
  std::vector<int> parity;
  std::vector<char> conflict;  // per root: orientations disagree around a loop (symmetrised set)
  explicit Classes(int n) : parent(static_cast<std::size_t>(n)), parity(static_cast<std::size_t>(n), 0), conflict(static_cast<std::size_t>(n), 0) {
    for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  }
  std::pair<int, int> Find(int x) {
    int p = 0;
    int r = x;
    while (parent[static_cast<std::size_t>(r)] != r) {
      p ^= parity[static_cast<std::size_t>(r)];
      r = parent[static_cast<std::size_t>(r)];
    }
    // path compression
    int y = x, py = p;
    while (parent[static_cast<std::size_t>(y)] != y) {
      const int next = parent[static_cast<std::size_t>(y)];
      const int pn = py ^ parity[static_cast<std::size_t>(y)];
      parent[static_cast<std::size_t>(y)] = r;
      parity[static_cast<std::size_t>(y)] = py;
      y = next;
      py = pn;
    }
    return {r, p};
  }
  void Link(int a, int b, int rel) {
    auto [ra, pa] = Find(a);
    auto [rb, pb] = Find(b);
    if (ra == rb) {
      if ((pa ^ pb) != rel) conflict[static_cast<std::size_t>(ra)] = 1;
      return;
    }
    parent[static_cast<std::size_t>(rb)] = ra;
    parity[static_cast<std::size_t>(rb)] = pa ^ pb ^ rel;
    conflict[static_cast<std::size_t>(ra)] |= conflict[static_cast<std::size_t>(rb)];
  }
};

double Canon(double x) { return x + 0.0; }  // -0 -> +0

// An edge whose projected control points all lie within `slack` of the first is one point:
// rational edges (a pole of a surface of revolution) project equal points to within rounding.
bool Collapsed(const std::vector<Vec4>& e, double slack) {
  const Vec3 a = Project(e.front());
  for (const Vec4& q : e) {
    const Vec3 p = Project(q);
    if ((p - a).norm() > slack) return false;
  }
  return true;
}

struct EdgeRef {
  int patch;
  int edge;
  int rev;  // 1 if the key is the edge's control points reversed
};

Vec3 EvalEdge(const std::vector<Vec4>& e, bool reversed, double t, double slack) {
  // A collapsed edge is one point: de Casteljau of equal points is not exact ((1−t)p + tp ≠ p).
  if (Collapsed(e, slack)) return Project(e.front());
  std::vector<Vec4> c(e);
  if (reversed) std::reverse(c.begin(), c.end());
  return Project(internal::DeCasteljau(c.data(), static_cast<int>(c.size()), 1, t));
}

}  // namespace

double PatchFlatnessBound(const BezierSurface& patch) { return internal::MeasureCell(patch, false, 0.0).bound; }

PatchMeshResult TessellatePatches(const std::vector<BezierSurface>& patches, const Tolerance& tol,
                                  const PatchMeshOptions& options) {
  CheckTolerance(tol, "TessellatePatches");
  if (patches.empty()) throw InvalidInput("TessellatePatches: no patches");
  if (!options.faceIds.empty() && options.faceIds.size() != patches.size()) {
    throw InvalidInput("TessellatePatches: faceIds must be empty or one per patch");
  }
  double size = 0.0;
  for (const BezierSurface& p : patches) size = std::max(size, p.ControlDiameter());
  if (tol.chordal < eps::kMinRelativeChordal * size) {
    throw InvalidInput("TessellatePatches: chordal tolerance " + std::to_string(tol.chordal) +
                       " is below 1e-12 of the patches' size");
  }
  const int np = static_cast<int>(patches.size());
  Classes classes(2 * np);
  const double slack = 4e-15 * size;  // a few ulps of the model size
  std::vector<Vec3> poles;        // one exact representative per collapsed point
  auto snapPole = [&](const Vec3& x) {
    for (const Vec3& q : poles) {
      if ((q - x).norm() <= 4.0 * slack) return q;
    }
    return x;
  };
  // ---- shared edges: exact comparison of the boundary control points, either direction ----
  std::map<std::vector<double>, std::vector<EdgeRef>> edges;
  std::vector<std::array<int, 4>> edgeRev(patches.size(), {0, 0, 0, 0});
  std::vector<std::array<std::vector<Vec4>, 4>> edgeCtrl(patches.size());
  for (int p = 0; p < np; ++p) {
    for (int e = 0; e < 4; ++e) {
      std::vector<Vec4> c = patches[static_cast<std::size_t>(p)].EdgeHomogeneous(e);
      edgeCtrl[static_cast<std::size_t>(p)][static_cast<std::size_t>(e)] = c;
      if (Collapsed(c, slack)) {
        const Vec3 x = Project(c.front());
        if (snapPole(x) == x && std::find(poles.begin(), poles.end(), x) == poles.end()) poles.push_back(x);
        continue;
      }
      std::vector<double> fwd, bwd;
      for (const Vec4& q : c) for (int k = 0; k < 4; ++k) fwd.push_back(Canon(q[k]));
      for (auto it = c.rbegin(); it != c.rend(); ++it) for (int k = 0; k < 4; ++k) bwd.push_back(Canon((*it)[k]));
      const int rev = bwd < fwd ? 1 : 0;
      edgeRev[static_cast<std::size_t>(p)][static_cast<std::size_t>(e)] = rev;
      edges[rev ? bwd : fwd].push_back({p, e, rev});
    }
  }
  std::size_t shared = 0;
  for (const auto& [key, refs] : edges) {
    if (refs.size() < 2) continue;
    shared += refs.size();
    const EdgeRef& a = refs.front();
    for (std::size_t k = 1; k < refs.size(); ++k) {
      const EdgeRef& b = refs[k];
      const int na = 2 * a.patch + ((a.edge == 0 || a.edge == 2) ? 0 : 1);
      const int nb = 2 * b.patch + ((b.edge == 0 || b.edge == 2) ? 0 : 1);
      classes.Link(na, nb, a.rev ^ b.rev);
    }
  }
  // ---- breakpoints per class root, refined until every cell meets the tolerance ----
  std::vector<std::vector<double>> breaks(static_cast<std::size_t>(2 * np));
  for (int i = 0; i < 2 * np; ++i) {
    if (classes.Find(i).first == i) breaks[static_cast<std::size_t>(i)] = {0.0, 1.0};
  }
  auto params = [&](int node) {
    auto [r, par] = classes.Find(node);
    const std::vector<double>& b = breaks[static_cast<std::size_t>(r)];
    if (!par) return b;
    std::vector<double> out(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) out[i] = 1.0 - b[b.size() - 1 - i];
    return out;
  };
  const bool wantAngle = tol.angle > 0.0;
  // Cell measures by (patch, u0, u1, v0, v1): most cells survive an iteration unchanged.
  struct CellKey {
    int patch;
    double u0, u1, v0, v1;
    bool operator==(const CellKey& o) const {
      return patch == o.patch && u0 == o.u0 && u1 == o.u1 && v0 == o.v0 && v1 == o.v1;
    }
  };
  struct CellHash {
    std::size_t operator()(const CellKey& k) const {
      std::uint64_t h = static_cast<std::uint64_t>(k.patch) * 0x9E3779B97F4A7C15ull;
      for (double d : {k.u0, k.u1, k.v0, k.v1}) {
        std::uint64_t b;
        std::memcpy(&b, &d, sizeof b);
        h = (h ^ b) * 0xff51afd7ed558ccdull;
        h ^= h >> 33;
      }
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<CellKey, CellMeasure, CellHash> cache;
  auto measureCell = [&](int p, double u0, double u1, double v0, double v1) {
    const CellKey key{p, u0, u1, v0, v1};
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    const CellMeasure c = internal::MeasureCell(patches[static_cast<std::size_t>(p)].SubPatch(u0, u1, v0, v1), wantAngle, 16.0 * slack);
    cache.emplace(key, c);
    return c;
  };
  auto refine = [&]() -> double {
  for (;;) {
    std::vector<std::vector<char>> split(breaks.size());
    for (std::size_t r = 0; r < breaks.size(); ++r) {
      if (!breaks[r].empty()) split[r].assign(breaks[r].size() - 1, 0);
    }
    bool any = false;
    double worst = 0.0;
    std::size_t cells = 0;
    for (int p = 0; p < np; ++p) {
      const BezierSurface& s = patches[static_cast<std::size_t>(p)];
      const std::vector<double> u = params(2 * p), v = params(2 * p + 1);
      auto [ru, pu] = classes.Find(2 * p);
      auto [rv, pv] = classes.Find(2 * p + 1);
      cells += (u.size() - 1) * (v.size() - 1);
      for (std::size_t i = 0; i + 1 < u.size(); ++i) {
        for (std::size_t j = 0; j + 1 < v.size(); ++j) {
          const CellMeasure c = measureCell(p, u[i], u[i + 1], v[j], v[j + 1]);
          worst = std::max(worst, c.bound);
          const bool chordBad = c.bound > tol.chordal;
          // The angle limit: down to cells within eps::kAngleRefineFloor of the tolerance (a
          // normal that still turns more there is a singular point; see tolerance.h).
          const bool angleBad = wantAngle && std::max(c.angleU, c.angleV) > tol.angle &&
                                c.bound > eps::kAngleRefineFloor * tol.chordal;
          if (!chordBad && !angleBad) continue;
          // Parts per direction predicted from the error's share of each direction: the chordal
          // error shrinks like h² and the normal change like h when a direction is cut into k.
          int ku = 1, kv = 1;
          if (chordBad) {
            const double fsum = c.flatU + c.flatV;
            const double shareU = fsum > 0.0 ? c.flatU / fsum : 0.5;
            const double eu = c.bound * shareU, ev = c.bound - eu;
            if (ev < 0.5 * tol.chordal && eu >= ev) {
              ku = static_cast<int>(std::ceil(std::sqrt(eu / (tol.chordal - ev)) * 1.02));
            } else if (eu < 0.5 * tol.chordal && ev > eu) {
              kv = static_cast<int>(std::ceil(std::sqrt(ev / (tol.chordal - eu)) * 1.02));
            } else {
              ku = static_cast<int>(std::ceil(std::sqrt(2.0 * eu / tol.chordal)));
              kv = static_cast<int>(std::ceil(std::sqrt(2.0 * ev / tol.chordal)));
            }
            if (ku < 2 && kv < 2) (c.flatU >= c.flatV ? ku : kv) = 2;
          }
          if (angleBad) {
            if (c.angleU > tol.angle) ku = std::max(ku, static_cast<int>(std::ceil(c.angleU / tol.angle)));
            if (c.angleV > tol.angle) kv = std::max(kv, static_cast<int>(std::ceil(c.angleV / tol.angle)));
            if (ku < 2 && kv < 2) (c.angleU >= c.angleV ? ku : kv) = 2;
          }
          if (s.DegreeU() == 0) { kv = std::max(kv, ku); ku = 1; }
          if (s.DegreeV() == 0) { ku = std::max(ku, kv); kv = 1; }
          ku = std::min(ku, 64);
          kv = std::min(kv, 64);
          if (ku > 1) {
            const std::size_t n = u.size() - 1, canon = pu ? n - 1 - i : i;
            char& slot = split[static_cast<std::size_t>(ru)][canon];
            slot = static_cast<char>(std::max<int>(slot, ku));
          }
          if (kv > 1) {
            const std::size_t n = v.size() - 1, canon = pv ? n - 1 - j : j;
            char& slot = split[static_cast<std::size_t>(rv)][canon];
            slot = static_cast<char>(std::max<int>(slot, kv));
          }
          any = true;
        }
      }
    }
    if (2 * cells > options.maxTriangles) {
      throw GeometryError("TessellatePatches: tolerance " + std::to_string(tol.chordal) + " needs more than " +
                          std::to_string(options.maxTriangles) + " triangles");
    }
    if (!any) return worst;
    for (std::size_t r = 0; r < breaks.size(); ++r) {
      std::vector<double>& b = breaks[r];
      if (b.empty()) continue;
      std::vector<double> mids;
      for (std::size_t k = 0; k + 1 < b.size(); ++k) {
        const int parts = split[r][k];
        for (int q = 1; q < parts; ++q) {
          const double t = static_cast<double>(q) / parts;
          const double mid = (1.0 - t) * b[k] + t * b[k + 1];
          mids.push_back(mid);
          if (classes.conflict[r]) mids.push_back(1.0 - mid);
        }
      }
      if (mids.empty()) continue;
      b.insert(b.end(), mids.begin(), mids.end());
      std::sort(b.begin(), b.end());
      b.erase(std::unique(b.begin(), b.end()), b.end());
      if (b.size() > eps::kMaxSegments) {
        throw GeometryError("TessellatePatches: more than eps::kMaxSegments samples along one direction");
      }
    }
  }
  };
  auto totalCells = [&]() {
    std::size_t n = 0;
    for (int p = 0; p < np; ++p) n += (params(2 * p).size() - 1) * (params(2 * p + 1).size() - 1);
    return n;
  };
  // Equidistribution: each cell allows its spacing scaled by sqrt(tol / bound) in both
  // directions (the bound shrinks like h²); each class takes the smallest allowance over its
  // cells per interval and re-places its breakpoints at equal steps of the integrated density.
  // The refinement then repairs any cell the estimate got wrong; the result is kept only if it
  // has fewer cells. Either way every cell meets the tolerance (the bound is re-checked).
  auto equidistribute = [&]() {
    std::vector<std::vector<double>> allow(breaks.size());
    for (std::size_t r = 0; r < breaks.size(); ++r) {
      if (!breaks[r].empty()) allow[r].assign(breaks[r].size() - 1, 1e300);
    }
    for (int p = 0; p < np; ++p) {
      const std::vector<double> u = params(2 * p), v = params(2 * p + 1);
      auto [ru, pu] = classes.Find(2 * p);
      auto [rv, pv] = classes.Find(2 * p + 1);
      for (std::size_t i = 0; i + 1 < u.size(); ++i) {
        for (std::size_t j = 0; j + 1 < v.size(); ++j) {
          const CellMeasure c = measureCell(p, u[i], u[i + 1], v[j], v[j + 1]);
          double f = c.bound > 0.0 ? std::sqrt(tol.chordal / c.bound) : 64.0;
          if (wantAngle && c.bound > eps::kAngleRefineFloor * tol.chordal) {
            const double a = std::max(c.angleU, c.angleV);
            if (a > 0.0) f = std::min(f, tol.angle / a);
          }
          f = std::min(f * 0.97, 64.0);
          const std::size_t ci = pu ? u.size() - 2 - i : i, cj = pv ? v.size() - 2 - j : j;
          double& au = allow[static_cast<std::size_t>(ru)][ci];
          au = std::min(au, f * (u[i + 1] - u[i]));
          double& av = allow[static_cast<std::size_t>(rv)][cj];
          av = std::min(av, f * (v[j + 1] - v[j]));
        }
      }
    }
    for (std::size_t r = 0; r < breaks.size(); ++r) {
      std::vector<double>& b = breaks[r];
      if (b.empty() || classes.conflict[r]) continue;
      std::vector<double> cum(b.size(), 0.0);  // integrated density at each old breakpoint
      for (std::size_t k = 0; k + 1 < b.size(); ++k) cum[k + 1] = cum[k] + (b[k + 1] - b[k]) / allow[r][k];
      const int n = std::max(1, static_cast<int>(std::ceil(cum.back() - 1e-9)));
      std::vector<double> nb{0.0};
      std::size_t k = 0;
      for (int q = 1; q < n; ++q) {
        const double target = cum.back() * q / n;
        while (k + 2 < cum.size() && cum[k + 1] < target) ++k;
        const double t = (target - cum[k]) / (cum[k + 1] - cum[k]);
        const double x = b[k] + t * (b[k + 1] - b[k]);
        if (x > nb.back() && x < 1.0) nb.push_back(x);
      }
      nb.push_back(1.0);
      b = std::move(nb);
    }
  };
  double achieved = refine();
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<std::vector<double>> saved = breaks;
    const std::size_t before = totalCells();
    const double savedBound = achieved;
    equidistribute();
    achieved = refine();
    if (totalCells() >= before) {
      breaks = saved;
      achieved = savedBound;
      break;
    }
  }
  // ---- vertices (boundary ones from the edge control points, one orientation per class) ----
  PatchMeshResult out;
  out.sharedEdges = shared;
  Mesh& mesh = out.tessellated.mesh;
  PositionWelder welder;
  std::vector<Vec3> normals, pos;
  // Per boundary vertex, each patch's exact normal there (to tell creases from smooth seams).
  std::unordered_map<std::uint32_t, std::vector<std::pair<int, Vec3>>> seamNormals;
  std::vector<int> trianglePatch;
  for (int p = 0; p < np; ++p) {
    const BezierSurface& s = patches[static_cast<std::size_t>(p)];
    const std::vector<double> u = params(2 * p), v = params(2 * p + 1);
    out.grids.push_back({u, v});
    const std::size_t nu = u.size(), nv = v.size();
    auto [ru, pu] = classes.Find(2 * p);
    auto [rv, pv] = classes.Find(2 * p + 1);
    const std::vector<double>& bu = breaks[static_cast<std::size_t>(ru)];
    const std::vector<double>& bv = breaks[static_cast<std::size_t>(rv)];
    auto edgePoint = [&](int e, std::size_t idx) {
      const bool alongU = e == 0 || e == 2;
      const int par = alongU ? pu : pv;
      const std::vector<double>& b = alongU ? bu : bv;
      const std::size_t n = b.size();
      const std::size_t k = par ? n - 1 - idx : idx;
      const std::vector<Vec4>& c = edgeCtrl[static_cast<std::size_t>(p)][static_cast<std::size_t>(e)];
      if (classes.conflict[static_cast<std::size_t>(alongU ? ru : rv)]) {
        const int rev = edgeRev[static_cast<std::size_t>(p)][static_cast<std::size_t>(e)];
        const std::size_t key = (rev ^ par) ? n - 1 - k : k;
        return EvalEdge(c, rev != 0, b[key], slack);
      }
      return EvalEdge(c, par != 0, b[k], slack);
    };
    std::vector<std::uint32_t> ids(nu * nv);
    for (std::size_t i = 0; i < nu; ++i) {
      for (std::size_t j = 0; j < nv; ++j) {
        Vec3 x;
        if (j == 0) x = edgePoint(0, i);
        else if (j == nv - 1) x = edgePoint(2, i);
        else if (i == 0) x = edgePoint(3, j);
        else if (i == nu - 1) x = edgePoint(1, j);
        else x = s.Evaluate(u[i], v[j]);
        if (!poles.empty() && (i == 0 || j == 0 || i == nu - 1 || j == nv - 1)) x = snapPole(x);
        x = Vec3(Canon(x.x()), Canon(x.y()), Canon(x.z()));
        const std::uint32_t id = welder.Insert(x);
        const bool boundary = i == 0 || j == 0 || i == nu - 1 || j == nv - 1;
        if (id == pos.size()) {
          pos.push_back(x);
          if (options.normals) normals.push_back(s.Normal(u[i], v[j]));
        }
        if (boundary) seamNormals[id].push_back({p, s.Normal(u[i], v[j])});
        ids[i * nv + j] = id;
      }
    }
    out.gridVertices.push_back(ids);
    const std::uint32_t faceId = options.faceIds.empty() ? static_cast<std::uint32_t>(p) : options.faceIds[static_cast<std::size_t>(p)];
    for (std::size_t i = 0; i + 1 < nu; ++i) {
      for (std::size_t j = 0; j + 1 < nv; ++j) {
        const std::uint32_t a = ids[i * nv + j], b = ids[(i + 1) * nv + j], c = ids[(i + 1) * nv + j + 1],
                            d = ids[i * nv + j + 1];
        const std::vector<Vec3>& P = pos;
        Triangle t1, t2;
        if ((P[a] - P[c]).squaredNorm() <= (P[b] - P[d]).squaredNorm()) {
          t1 = {a, b, c};
          t2 = {a, c, d};
        } else {
          t1 = {a, b, d};
          t2 = {b, c, d};
        }
        for (const Triangle& t : {t1, t2}) {
          if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
          mesh.triangles.push_back(t);
          mesh.faceIds.push_back(faceId);
          trianglePatch.push_back(p);
        }
      }
    }
  }
  mesh.positions = std::move(pos);
  if (options.normals) mesh.normals = std::move(normals);
  out.tessellated.chordalError = achieved;
  // ---- measured angle between neighbouring facets, creases between patches excepted ----
  // An edge between two patches whose exact normals differ at one of its ends by more than
  // eps::kCreaseAngle lies on a crease (a feature of the shape, as where a cap meets a wall):
  // no refinement brings its facets closer than the crease itself, so it is not measured.
  auto patchNormal = [&](std::uint32_t vertex, int patch) {
    for (const auto& [q, n] : seamNormals[vertex]) {
      if (q == patch) return n;
    }
    return Vec3(Vec3::Zero());
  };
  auto onCrease = [&](std::uint32_t a, std::uint32_t b, int p, int q) {
    if (p == q) return false;
    return std::max(AngleBetween(patchNormal(a, p), patchNormal(a, q)), AngleBetween(patchNormal(b, p), patchNormal(b, q))) >
           eps::kCreaseAngle;
  };
  std::unordered_map<std::uint64_t, std::uint32_t> firstFace;
  double maxAngle = 0.0;
  auto facetNormal = [&](std::uint32_t f) {
    const Triangle& t = mesh.triangles[f];
    return Vec3((mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]));
  };
  for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      auto [it, inserted] = firstFace.emplace(key, f);
      if (inserted) continue;
      const std::uint32_t g = it->second;
      if (!options.faceIds.empty() && mesh.faceIds[g] != mesh.faceIds[f]) continue;
      if (onCrease(a, b, trianglePatch[g], trianglePatch[f])) {
        ++out.creaseEdges;
        continue;
      }
      maxAngle = std::max(maxAngle, AngleBetween(facetNormal(g), facetNormal(f)));
    }
  }
  out.tessellated.angleError = maxAngle;
  return out;
}

}  // namespace gestalt
