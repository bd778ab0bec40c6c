// Upper bounds of max_{p in T} d(p, B) for a sub-triangle T of A with corners v_0, v_1, v_2,
// each corner's distance d_i = d(v_i, B) and a closest triangle t_i of B known exactly.
//
// All bounds rest on one fact: for a single triangle t of B, d(., t) is convex, so over any
// polygon P its maximum is at a vertex of P (of P's convex hull, which holds P's vertices).
// And d(., B) <= d(., t) for every t. So if T is covered by pieces P_j, each given some
// triangle t_j of B, then max_T d(., B) <= max_j max_{vertices of P_j} d(., t_j).
//
// 1. Single triangle (one piece, T itself): min over candidate triangles t of
//    max_i d(v_i, t). Candidates: the t_i and the parent's best triangle. Exact when all t_i
//    are the same triangle, loose when T straddles an edge or a vertex of B: beyond t's
//    boundary d(., t) grows like sqrt(h^2 + s^2) instead of staying near h.
// 2. Lipschitz: d(., B) is 1-Lipschitz, so max_T d(., B) <= max_i d_i + R(T), R(T) the
//    covering radius of T by its corners (CoverRadius). Cheap; tight only for tiny T.
// 3. Split (where the t_i differ): walk the boundary of T and cut it into arcs, one per
//    triangle of B that owns that stretch. On an edge from v_a (owner t_a) to v_b (owner
//    t_b), the cut point x is placed where d(., t_a) = d(., t_b) (regula falsi); if a third
//    triangle t_c is closer than both at x (the edge crosses t_c's region, e.g. around a
//    vertex of B), the edge is cut twice, around t_c, recursively. Then a centre point y is
//    chosen and each piece is the fan from y over one arc; the fans cover T for any y, in T
//    or not (each p of T lies between y and the far end of the ray from y through p, on the
//    boundary). Each cut point x counts with max(d(x, t), d(x, t')) for its two owners,
//    each corner with its own d_i, and y with its largest distance to all owners (y is a
//    vertex of every piece). y is the best of: the mean of the cut points (on the
//    bisector when two triangles share T), the centroid, and the projection of a vertex of
//    B common to all owners (where the regions of a fan of triangles meet: every owner is at
//    distance |y - V| from there). Once T is small against the curvature of B, the pieces
//    follow the regions of B's triangles and the bound is tight to second order.
// Any choice of cut points and centre is valid (the pieces cover T); the choices only make
// the bound tighter. Rounding is covered by the allowance the caller adds.
#include "kernel/mesh/internal/hausdorff_cells.h"

#include <cmath>

namespace gestalt::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kCutSteps = 2;   // regula falsi steps per cut point
constexpr int kCutDepth = 2;   // nested cuts per edge (at most 2^kCutDepth cut points per edge)
constexpr int kMaxOwners = 3 + 3 * ((1 << kCutDepth) - 1);
constexpr int kMaxCuts = 3 << kCutDepth;

}  // namespace

double CoverRadius(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const double e0 = (p1 - p2).squaredNorm(), e1 = (p2 - p0).squaredNorm(), e2 = (p0 - p1).squaredNorm();
  const double longest = std::max({e0, e1, e2});
  if (longest >= e0 + e1 + e2 - longest) return 0.5 * std::sqrt(longest);
  const double twiceArea = (p1 - p0).cross(p2 - p0).norm();
  if (!(twiceArea > 0.0)) return std::sqrt(longest);  // unreachable for an acute triangle; safe
  return std::sqrt(e0) * std::sqrt(e1) * std::sqrt(e2) / (2.0 * twiceArea);
}

HausdorffCell CellBounds::Make(const std::vector<DistanceSample>& samples, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2,
                      std::uint32_t inherited, double target) const {
  const DistanceSample* s[3] = {&samples[i0], &samples[i1], &samples[i2]};
  const double lowD2 = std::max({s[0]->d2, s[1]->d2, s[2]->d2});
  HausdorffCell cell;
  cell.corner[0] = i0;
  cell.corner[1] = i1;
  cell.corner[2] = i2;
  cell.best = s[0]->tri;
  const double lipschitz = std::sqrt(lowD2) + CoverRadius(s[0]->p, s[1]->p, s[2]->p);
  if (s[0]->tri == s[1]->tri && s[1]->tri == s[2]->tri) {  // one triangle: exact
    cell.upper = std::min(std::sqrt(lowD2), lipschitz);
    return cell;
  }
  cell.upper = lipschitz;
  if (lipschitz <= target) return cell;
  // 1. Single triangle over the candidates (each at most once).
  std::uint32_t cand[4];
  int count = 0;
  for (std::uint32_t t : {inherited, s[0]->tri, s[1]->tri, s[2]->tri}) {
    if (std::find(cand, cand + count, t) == cand + count) cand[count++] = t;
  }
  double bestD2 = kInf;
  for (int c = 0; c < count; ++c) {
    double worst = 0.0;
    for (int k = 0; k < 3 && worst < bestD2; ++k) {
      worst = std::max(worst, s[k]->tri == cand[c] ? s[k]->d2 : to_.SquaredDistance(s[k]->p, cand[c]));
    }
    if (worst < bestD2) {
      bestD2 = worst;
      cell.best = cand[c];
    }
  }
  cell.upper = std::min(cell.upper, std::sqrt(bestD2));
  if (cell.upper <= target || bestD2 <= lowD2) return cell;
  // 3. Split.
  const double cap = cell.upper;
  const double split = SplitBound(s, cap * cap, target > 0.0 ? target * target : -1.0);
  cell.upper = std::min(cell.upper, std::sqrt(split));
  return cell;
}

// The state of one boundary walk: the owners met so far, the cut points, the running bound.
struct CellBounds::Walk {
  std::uint32_t owners[kMaxOwners];
  int ownerCount = 0;
  Vec3 cuts[kMaxCuts];
  int cutCount = 0;
  double result2 = 0.0;  // squared bound so far
  double target2 = -1.0;
  bool AddOwner(std::uint32_t t) {
    if (std::find(owners, owners + ownerCount, t) != owners + ownerCount) return true;
    if (ownerCount == kMaxOwners) return false;
    owners[ownerCount++] = t;
    return true;
  }
};

double CellBounds::SplitBound(const DistanceSample* const s[3], double cap2, double target2) const {
  Walk w;
  w.target2 = target2;
  w.result2 = std::max({s[0]->d2, s[1]->d2, s[2]->d2});
  for (int k = 0; k < 3; ++k) w.AddOwner(s[k]->tri);
  for (int k = 0; k < 3 && w.result2 < cap2; ++k) {
    const int l = (k + 1) % 3;
    EdgeCuts(w, s[k]->p, s[k]->tri, s[l]->p, s[l]->tri, 0);
  }
  if (w.result2 >= cap2) return kInf;  // no better than the bounds already known
  // The centre y: the candidate with the smallest largest distance to all owners.
  const auto centreD2 = [&](const Vec3& y, double stopAt) {
    double worst = 0.0;
    for (int o = 0; o < w.ownerCount && worst < stopAt; ++o) worst = std::max(worst, to_.SquaredDistance(y, w.owners[o]));
    return worst;
  };
  Vec3 mean = Vec3::Zero();
  for (int c = 0; c < w.cutCount; ++c) mean += w.cuts[c];
  double centre = w.cutCount > 0 ? centreD2(mean / w.cutCount, cap2) : kInf;
  if (centre > w.result2) centre = std::min(centre, centreD2((s[0]->p + s[1]->p + s[2]->p) / 3.0, centre));
  Vec3 y;
  if (centre > w.result2 && CommonVertexPoint(w, s, y)) centre = std::min(centre, centreD2(y, centre));
  return std::max(w.result2, centre);
}

// Cut points on the edge from p (owner ta) to q (owner tb), appended to w.
void CellBounds::EdgeCuts(Walk& w, const Vec3& p, std::uint32_t ta, const Vec3& q, std::uint32_t tb, int depth) const {
  if (ta == tb) return;
  // Regula falsi on g = d(., ta) - d(., tb), negative at p and positive at q when each end
  // is nearest to its own owner. Keeps the tried point with the smallest max(d_a, d_b).
  double g0 = std::sqrt(to_.SquaredDistance(p, ta)) - std::sqrt(to_.SquaredDistance(p, tb));
  double g1 = std::sqrt(to_.SquaredDistance(q, ta)) - std::sqrt(to_.SquaredDistance(q, tb));
  double lo = 0.0, hi = 1.0;
  Vec3 bestX = 0.5 * (p + q);
  double bestF2 = kInf, bestA2 = kInf, bestB2 = kInf;
  for (int step = 0; step < kCutSteps; ++step) {
    const double denom = g0 - g1;
    const double t = denom < 0.0 ? std::clamp(lo + (hi - lo) * g0 / denom, lo, hi) : 0.5 * (lo + hi);
    const Vec3 x = p + t * (q - p);
    const double a2 = to_.SquaredDistance(x, ta), b2 = to_.SquaredDistance(x, tb);
    if (std::max(a2, b2) < bestF2) {
      bestF2 = std::max(a2, b2);
      bestX = x;
      bestA2 = a2;
      bestB2 = b2;
    }
    const double g = std::sqrt(a2) - std::sqrt(b2);
    if (g <= 0.0) {
      lo = t;
      g0 = g;
    } else {
      hi = t;
      g1 = g;
    }
  }
  // A third triangle closer than both at the cut: its region crosses the edge, cut around it.
  if (bestF2 > w.target2 && depth < kCutDepth) {
    const ClosestHit hit = to_.Closest(bestX, bestA2 <= bestB2 ? ClosestHit{bestA2, ta} : ClosestHit{bestB2, tb});
    if (hit.tri != ta && hit.tri != tb && w.AddOwner(hit.tri)) {
      EdgeCuts(w, p, ta, bestX, hit.tri, depth + 1);
      EdgeCuts(w, bestX, hit.tri, q, tb, depth + 1);
      return;
    }
  }
  w.result2 = std::max(w.result2, bestF2);
  if (w.cutCount < kMaxCuts) {
    w.cuts[w.cutCount++] = bestX;
  } else {
    w.result2 = kInf;  // unreachable with the depth limit; refuse rather than mis-count
  }
}

// The projection onto T's plane of a vertex of B shared by all owners (inside T or not).
bool CellBounds::CommonVertexPoint(const Walk& w, const DistanceSample* const s[3], Vec3& y) const {
  const TriangleRecord& first = to_.Record(w.owners[0]);
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t v = first.v[k];
    bool shared = true;
    for (int o = 1; o < w.ownerCount && shared; ++o) {
      const TriangleRecord& r = to_.Record(w.owners[o]);
      shared = r.v[0] == v || r.v[1] == v || r.v[2] == v;
    }
    if (!shared) continue;
    const Vec3 vp = k == 0 ? first.a : k == 1 ? first.b : first.c;
    const Vec3 n = (s[1]->p - s[0]->p).cross(s[2]->p - s[0]->p);
    const double nn = n.squaredNorm();
    if (!(nn > 0.0)) return false;
    y = vp - (n.dot(vp - s[0]->p) / nn) * n;
    return true;
  }
  return false;
}

}  // namespace gestalt::internal
