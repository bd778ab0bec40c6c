#include "kernel/surface/sweep.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/core/error.h"
#include "kernel/curve/draw.h"
#include "kernel/mesh/measures.h"
#include "kernel/mesh/validate.h"
#include "kernel/surface/internal/caps.h"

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
    const Vec3 d1 = path.Derivative(params[i], 1), d2 = path.Derivative(params[i], 2);
    f.tangent = Tangent(path, params[i]);
    const Vec3 k = d2 - d2.dot(f.tangent) * f.tangent;
    if (k.norm() > 1e-12 * (1.0 + d2.norm())) {
      f.normal = k.normalized();
    } else if (!out.empty()) {
      f.normal = AnyPerpendicular(f.tangent, out.back().normal);
    } else {
      throw GeometryError("FrenetFrames: the path is straight at its start; the Frenet normal is undefined");
    }
    (void)d1;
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
  // Local self-intersection: the profile must stay inside the path's radius of curvature.
  std::vector<double> up = Tessellate(path, Tolerance{half, o.tolerance.angle}).parameters;
  for (int k = 0; k <= 512; ++k) {
    const double u = pa + (pb - pa) * k / 512.0;
    const Vec3 d1 = path.Derivative(u, 1), d2 = path.Derivative(u, 2);
    const double kappa = d1.cross(d2).norm() / std::pow(d1.norm(), 3);
    if (kappa * reach >= 1.0) {
      throw GeometryError("Sweep: the result would self-intersect: the profile reaches " + std::to_string(reach) +
                          " from the path, but the path bends with radius " + std::to_string(1.0 / kappa) +
                          " at parameter " + std::to_string(u));
    }
  }
  // Refine the path samples until each profile point's trajectory is within tol/2 of its chords.
  auto frameFrom = [&](const Frame& f, double u) {
    Frame g;
    g.origin = path.Evaluate(u);
    g.tangent = Tangent(path, u);
    g.normal = ReflectStep(f.origin, f.tangent, f.normal, g.origin, g.tangent);
    g.binormal = g.tangent.cross(g.normal);
    return g;
  };
  auto place = [&](const Frame& f, double u, std::size_t k) {
    const Vec2 p = profileAt(k, u) * scaleAt(u);
    return Vec3(f.origin + p.x() * f.normal + p.y() * f.binormal);
  };
  double pathSag = 0.0;
  for (int pass = 0; pass < 30; ++pass) {
    const std::vector<Frame> fr = RotationMinimizingFrames(path, up, o.initialNormal);
    std::vector<double> next{up.front()};
    bool split = false;
    pathSag = 0.0;
    for (std::size_t i = 0; i + 1 < up.size(); ++i) {
      double worst = 0.0;
      for (double t : {0.25, 0.5, 0.75}) {
        const double um = up[i] + t * (up[i + 1] - up[i]);
        const Frame fm = frameFrom(fr[i], um);
        for (std::size_t k = 0; k < tp.size(); ++k) {
          const Vec3 chord = (1 - t) * place(fr[i], up[i], k) + t * place(fr[i + 1], up[i + 1], k);
          worst = std::max(worst, (place(fm, um, k) - chord).norm());
        }
      }
      pathSag = std::max(pathSag, worst);
      if (worst > half) {
        next.push_back(0.5 * (up[i] + up[i + 1]));
        split = true;
      }
      next.push_back(up[i + 1]);
    }
    up = next;
    if (!split) break;
    if (up.size() > static_cast<std::size_t>(eps::kMaxSegments)) throw GeometryError("Sweep: too many path samples");
  }
  std::vector<Frame> frames = o.frames == FrameMethod::kFrenet ? FrenetFrames(path, up)
                                                               : RotationMinimizingFrames(path, up, o.initialNormal);
  const bool closedPath = isClosed(path);
  if (closedPath && o.frames == FrameMethod::kRotationMinimizing) {
    // Spread the closing mismatch of the RMF evenly (rotation about the tangent).
    const Frame& a = frames.front();
    const Frame& b = frames.back();
    const double mismatch = std::atan2(b.normal.cross(a.normal).dot(b.tangent), b.normal.dot(a.normal));
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const double ang = mismatch * (up[i] - pa) / (pb - pa);
      Frame& f = frames[i];
      f.normal = std::cos(ang) * f.normal + std::sin(ang) * f.binormal;
      f.binormal = f.tangent.cross(f.normal);
    }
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
  out.chordalError = profileBound * maxScale + pathSag;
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
