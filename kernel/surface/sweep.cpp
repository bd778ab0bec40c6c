#include "kernel/surface/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/draw.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/internal/caps.h"
#include "kernel/surface/internal/path_bounds.h"
#include "kernel/surface/internal/path_curvature.h"
#include "kernel/surface/internal/rmf_turn.h"

namespace gestalt {
namespace {

Vec3 AnyPerpendicular(const Vec3& t, const Vec3& hint) {
  Vec3 n = hint - hint.dot(t) * t;
  if (n.norm() < 1e-9 * (1.0 + hint.norm())) n = t.unitOrthogonal();
  return n.normalized();
}

// One double-reflection step (Wang et al. 2008, algorithm "double reflection").
Vec3 ReflectStep(const Vec3& x0, const Vec3& t0, const Vec3& r0, const Vec3& x1, const Vec3& t1) {
  const Vec3 v1 = x1 - x0;
  const double c1 = v1.dot(v1);
  if (c1 == 0.0) return r0;
  const Vec3 rL = r0 - (2.0 / c1) * v1.dot(r0) * v1;
  const Vec3 tL = t0 - (2.0 / c1) * v1.dot(t0) * v1;
  const Vec3 v2 = t1 - tL;
  const double c2 = v2.dot(v2);
  const Vec3 r1 = c2 == 0.0 ? rL : Vec3(rL - (2.0 / c2) * v2.dot(rL) * v2);
  return AnyPerpendicular(t1, r1);
}

Vec3 Tangent(const Nurbs<3>& path, double u) {
  Vec3 d = path.Derivative(u, 1);
  if (d.norm() == 0.0) d = path.Derivative(u, 2);
  if (d.norm() == 0.0) throw GeometryError("Sweep: the path has a zero tangent at parameter " + std::to_string(u));
  return d.normalized();
}

}  // namespace

std::vector<Frame> RotationMinimizingFrames(const Nurbs<3>& path, const std::vector<double>& params,
                                            const Vec3& initialNormal) {
  std::vector<Frame> out;
  for (std::size_t i = 0; i < params.size(); ++i) {
    Frame f;
    f.origin = path.Evaluate(params[i]);
    f.tangent = Tangent(path, params[i]);
    if (i == 0) {
      f.normal = AnyPerpendicular(f.tangent, initialNormal.norm() > 0.0 ? initialNormal : Vec3(f.tangent.unitOrthogonal()));
    } else {
      const Frame& p = out.back();
      f.normal = ReflectStep(p.origin, p.tangent, p.normal, f.origin, f.tangent);
    }
    f.binormal = f.tangent.cross(f.normal);
    out.push_back(f);
  }
  return out;
}

std::vector<Frame> FrenetFrames(const Nurbs<3>& path, const std::vector<double>& params) {
  std::vector<Frame> out;
  for (std::size_t i = 0; i < params.size(); ++i) {
    Frame f;
    f.origin = path.Evaluate(params[i]);
    const Vec3 d2 = path.Derivative(params[i], 2);
    f.tangent = Tangent(path, params[i]);
    const Vec3 k = d2 - d2.dot(f.tangent) * f.tangent;
    if (k.norm() > 1e-12 * (1.0 + d2.norm())) {
      f.normal = k.normalized();
    } else if (!out.empty()) {
      f.normal = AnyPerpendicular(f.tangent, out.back().normal);
    } else {
      throw GeometryError("FrenetFrames: the path is straight at its start; the Frenet normal is undefined");
    }
    f.binormal = f.tangent.cross(f.normal);
    out.push_back(f);
  }
  return out;
}

double MaxFrameTwist(const std::vector<Frame>& frames) {
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    const Frame& a = frames[i];
    const Frame& b = frames[i + 1];
    // The smallest rotation taking a.tangent to b.tangent, applied to a.normal.
    const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(a.tangent, b.tangent);
    const Vec3 n = q * a.normal;
    worst = std::max(worst, std::abs(std::atan2(n.cross(b.normal).dot(b.tangent), n.dot(b.normal))));
  }
  return worst;
}

Tessellated Sweep(const Nurbs<2>& profile, const Nurbs<3>& path, const SweepOptions& o) {
  CheckTolerance(o.tolerance, "Sweep");
  if (!(o.startScale > 0.0) || !(o.endScale > 0.0) || !std::isfinite(o.startScale) || !std::isfinite(o.endScale)) {
    throw InvalidInput("Sweep: scales must be positive and finite");
  }
  auto isClosed = [](const auto& c) {
    const auto [a, b] = c.Domain();
    return (c.Evaluate(a) - c.Evaluate(b)).norm() <= 1e-12 * (1.0 + c.ControlBounds().Diagonal());
  };
  if (!isClosed(profile)) throw InvalidInput("Sweep: the profile must be a closed curve");
  if (o.endProfile && !isClosed(*o.endProfile)) throw InvalidInput("Sweep: the end profile must be a closed curve");
  if (o.endProfile && o.endProfile->Domain() != profile.Domain()) {
    throw InvalidInput("Sweep: the end profile must have the same parameter domain as the profile");
  }
  const double half = 0.5 * o.tolerance.chordal;
  const double maxScale = std::max(o.startScale, o.endScale);
  // Profile samples: the union of both profiles' adaptive parameters (each within tol/2/scale).
  const Tolerance ptol{half / maxScale, o.tolerance.angle};
  std::vector<double> tp = Tessellate(profile, ptol).parameters;
  double profileBound = Tessellate(profile, ptol).chordalBound;
  if (o.endProfile) {
    const CurvePolyline<2> e = Tessellate(*o.endProfile, ptol);
    tp.insert(tp.end(), e.parameters.begin(), e.parameters.end());
    std::sort(tp.begin(), tp.end());
    tp.erase(std::unique(tp.begin(), tp.end()), tp.end());
    profileBound = std::max(profileBound, e.chordalBound);  // (a morph mixes two bounded polylines)
  }
  tp.pop_back();  // closed: the last equals the first
  const auto [pa, pb] = path.Domain();
  auto scaleAt = [&](double u) { const double l = (u - pa) / (pb - pa); return (1 - l) * o.startScale + l * o.endScale; };
  auto profileAt = [&](std::size_t k, double u) {
    const Vec2 p = profile.Evaluate(tp[k]);
    if (!o.endProfile) return p;
    const double l = (u - pa) / (pb - pa);
    return Vec2((1 - l) * p + l * o.endProfile->Evaluate(tp[k]));
  };
  double reach = 0.0;
  for (std::size_t k = 0; k < tp.size(); ++k) reach = std::max({reach, profile.Evaluate(tp[k]).norm(),
                                                                 o.endProfile ? o.endProfile->Evaluate(tp[k]).norm() : 0.0});
  reach *= maxScale;
  // Local self-intersection: the profile must stay inside the path's radius of curvature
  // (proven per interval, internal/path_curvature.h).
  std::vector<double> up = Tessellate(path, Tolerance{half, o.tolerance.angle}).parameters;
  const std::vector<Nurbs<3>::Piece> pieces = path.BezierPieces();
  const bool closedPath = isClosed(path);
  auto num = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", x);
    return std::string(b);
  };
  std::optional<internal::CurvatureExcess> bend;
  try {
    bend = internal::FindCurvatureAtLeast(path, pieces, 1.0 / reach, closedPath);
  } catch (const GeometryError& e) {
    throw GeometryError("Sweep: refused: whether the profile (reaching " + num(reach) +
                        " from the path) stays inside the path's radius of curvature is undecided: " + e.what());
  }
  if (bend && bend->corner > 0.0) {
    throw GeometryError("Sweep: the result would self-intersect: the path has a corner at parameter " + num(bend->parameter) +
                        " (its tangent turns by " + num(bend->corner) + " rad there)");
  }
  if (bend) {
    throw GeometryError("Sweep: the result would self-intersect: the profile reaches " + num(reach) +
                        " from the path, but the path bends with radius " + num(1.0 / bend->curvature) + " at parameter " +
                        num(bend->parameter));
  }
  // The output frames at the path samples: Frenet, or rotation-minimizing (double reflection)
  // with a closed path's mismatch spread linearly in u; `rmf` keeps them before the spread.
  double mismatch = 0.0;
  std::vector<Frame> rmf;
  auto outputFrames = [&](const std::vector<double>& params) {
    if (o.frames == FrameMethod::kFrenet) return FrenetFrames(path, params);
    rmf = RotationMinimizingFrames(path, params, o.initialNormal);
    std::vector<Frame> frames = rmf;
    mismatch = 0.0;
    if (closedPath) {
      const Frame& a = frames.front();
      const Frame& b = frames.back();
      mismatch = std::atan2(b.normal.cross(a.normal).dot(b.tangent), b.normal.dot(a.normal));
      for (std::size_t i = 0; i < frames.size(); ++i) {
        const double ang = mismatch * (params[i] - pa) / (pb - pa);
        Frame& f = frames[i];
        f.normal = std::cos(ang) * f.normal + std::sin(ang) * f.binormal;
        f.binormal = f.tangent.cross(f.normal);
      }
    }
    return frames;
  };
  auto place = [&](const Frame& f, double u, std::size_t k) {
    const Vec2 p = profileAt(k, u) * scaleAt(u);
    return Vec3(f.origin + p.x() * f.normal + p.y() * f.binormal);
  };
  // The proven bound of the mesh's side cells over [up[i], up[i+1]] (the argument is in
  // sweep.h): the trajectories' sag h²/8 max|Q''| plus the cells' twist / 4.
  const double dScale = (o.endScale - o.startScale) / (pb - pa);
  auto intervalBound = [&](const std::vector<double>& u, const std::vector<Frame>& fr, std::size_t i) {
    const double h = u[i + 1] - u[i];
    const internal::PathBounds d = internal::BoundPath(path, pieces, u[i], u[i + 1]);
    const double inf = std::numeric_limits<double>::infinity();
    if (!(d.speedMin > 0.0)) return inf;
    const double k1 = d.d[2] / d.speedMin;                                                      // |T'|
    const double k2 = (2 * k1 * d.d[2] + d.d[3]) / d.speedMin + d.d[2] * d.d[2] / (d.speedMin * d.speedMin);  // |T''|
    double omega = 0.0, omega1 = 0.0;  // the frame's turn about T relative to an RMF: rate and its derivative
    if (o.frames == FrameMethod::kFrenet) {
      if (!(d.crossMin > 0.0)) return inf;  // the Frenet frame is undefined where the curvature vanishes
      const double tau = d.d[3] / d.crossMin;
      const double dTau = d.d[4] / d.crossMin + 2 * d.d[1] * d.d[3] * d.d[3] / (d.crossMin * d.crossMin);
      omega = tau * d.d[1];
      omega1 = dTau * d.d[1] + tau * d.d[2];
    } else {
      // The RMF transported from the frame at u[i] misses the next output frame by gamma
      // (computed within the proven turn.error, internal/rmf_turn.h); the exact frame turns by
      // gamma linearly over the interval (so omega' = 0).
      const internal::RmfTurn turn = internal::TransportedTurn([&](double s) { return Tangent(path, s); }, u[i], u[i + 1],
                                                               rmf[i].normal, rmf[i + 1].normal, k1, k2);
      omega = (std::abs(turn.gamma) + turn.error) / h + std::abs(mismatch) / (pb - pa);
    }
    const double rot = k1 + omega;                                           // |N'|, |B'|
    const double bend = k2 + k1 * k1 + 2 * omega * k1 + omega * omega + omega1;  // |N''|, |B''|
    double worst = 0.0;
    for (std::size_t k = 0; k < tp.size(); ++k) {
      // Q(u) = O + P.x N + P.y B with P = scale(u) · morph(u), both linear in u.
      const Vec2 ma = profileAt(k, u[i]), mb = profileAt(k, u[i + 1]);
      const double dm = (mb - ma).norm() / h;
      const double cmax = std::max(scaleAt(u[i]), scaleAt(u[i + 1]));
      const double p1 = std::abs(dScale) * std::max(ma.norm(), mb.norm()) + cmax * dm;
      const double pSum = cmax * std::max(ma.lpNorm<1>(), mb.lpNorm<1>());
      const double q2 = d.d[2] + 2 * std::abs(dScale) * dm + 2 * p1 * rot + pSum * bend;
      const std::size_t k1n = (k + 1) % tp.size();
      const Vec3 twist = place(fr[i], u[i], k) - place(fr[i + 1], u[i + 1], k) - place(fr[i], u[i], k1n) + place(fr[i + 1], u[i + 1], k1n);
      worst = std::max(worst, h * h / 8.0 * q2 + twist.norm() / 4.0);
    }
    return worst;
  };
  // Every knot is a sample (no interval crosses one); intervals above tol/2 are halved.
  for (double b : path.Breakpoints()) up.push_back(b);
  std::sort(up.begin(), up.end());
  up.erase(std::unique(up.begin(), up.end()), up.end());
  double pathBound = 0.0;
  std::vector<Frame> frames;
  for (int pass = 0;; ++pass) {
    frames = outputFrames(up);
    std::vector<double> next{up.front()};
    bool split = false;
    pathBound = 0.0;
    for (std::size_t i = 0; i + 1 < up.size(); ++i) {
      const double b = intervalBound(up, frames, i);
      pathBound = std::max(pathBound, b);
      if (b > half && pass < 30) {
        next.push_back(0.5 * (up[i] + up[i + 1]));
        split = true;
      }
      next.push_back(up[i + 1]);
    }
    if (!split) break;
    up = next;
    if (up.size() > static_cast<std::size_t>(eps::kMaxSegments)) throw GeometryError("Sweep: too many path samples");
  }
  // Rings of vertices, side quads split into triangles.
  Tessellated out;
  Mesh& m = out.mesh;
  const std::size_t n = tp.size(), rings = closedPath ? up.size() - 1 : up.size();
  for (std::size_t i = 0; i < rings; ++i)
    for (std::size_t k = 0; k < n; ++k) m.positions.push_back(place(frames[i], up[i], k));
  auto id = [&](std::size_t i, std::size_t k) { return static_cast<std::uint32_t>((i % rings) * n + (k % n)); };
  const std::size_t segs = closedPath ? rings : rings - 1;
  for (std::size_t i = 0; i < segs; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      m.triangles.push_back({id(i, k), id(i + 1, k), id(i + 1, k + 1)});
      m.triangles.push_back({id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    }
  m.faceIds.assign(m.triangles.size(), 0);
  if (o.caps && !closedPath) {
    const auto chains = internal::ReversedBoundaryChains(internal::BoundaryEdges(m));
    std::uint32_t face = 1;
    for (const auto& c : chains) internal::EarClip(m, c, face++);
  }
  if (internal::BoundaryEdges(m).empty() && SignedVolume(m) < 0.0) m = m.Flipped();
  out.chordalError = profileBound * maxScale + pathBound;
  if (o.checkSelfIntersection) {
    ValidateOptions vo;
    vo.maxDefectsPerKind = 1;
    const ValidationReport r = Validate(m, vo);
    if (r.Count(DefectKind::kSelfIntersection) > 0) {
      throw GeometryError("Sweep: the result self-intersects (" + std::to_string(r.Count(DefectKind::kSelfIntersection)) +
                          " intersecting triangle pairs)");
    }
  }
  return out;
}

}  // namespace gestalt
