#include "render/clip.h"

#include <algorithm>
#include <array>

namespace gestalt {
namespace {

// Outcode bits in the lecture's order O N W S (5.2.2): east, north, west, south.
constexpr unsigned kEast = 8, kNorth = 4, kWest = 2, kSouth = 1;

unsigned Outcode2(const Vec2& p, const ClipRect& w) {
  return (p.x() > w.xMax ? kEast : 0u) | (p.y() > w.yMax ? kNorth : 0u) | (p.x() < w.xMin ? kWest : 0u) |
         (p.y() < w.yMin ? kSouth : 0u);
}

// The point of a + t (b - a) on the boundary line of `bit`, with that coordinate set exactly.
double CrossParameter(const Vec2& a, const Vec2& b, unsigned bit, const ClipRect& w) {
  switch (bit) {
    case kEast: return (w.xMax - a.x()) / (b.x() - a.x());
    case kNorth: return (w.yMax - a.y()) / (b.y() - a.y());
    case kWest: return (w.xMin - a.x()) / (b.x() - a.x());
    default: return (w.yMin - a.y()) / (b.y() - a.y());
  }
}

Vec2 PointOnBoundary(const Vec2& a, const Vec2& b, double t, unsigned bit, const ClipRect& w) {
  Vec2 p = a + t * (b - a);
  if (bit == kEast) p.x() = w.xMax;
  if (bit == kWest) p.x() = w.xMin;
  if (bit == kNorth) p.y() = w.yMax;
  if (bit == kSouth) p.y() = w.yMin;
  return p;
}

// Signed distances (inside >= 0) of a clip point to the six planes of the view volume.
std::array<double, 6> PlaneDistances(const Vec4& p) {
  return {p.w() + p.x(), p.w() - p.x(), p.w() + p.y(), p.w() - p.y(), p.w() + p.z(), p.w() - p.z()};
}

double PlaneDistance(const Vec4& p, int plane) {
  switch (plane) {
    case 0: return p.w() + p.x();
    case 1: return p.w() - p.x();
    case 2: return p.w() + p.y();
    case 3: return p.w() - p.y();
    case 4: return p.w() + p.z();
    default: return p.w() - p.z();
  }
}

bool LexLess(const Vec4& a, const Vec4& b) {
  for (int i = 0; i < 4; ++i)
    if (a[i] != b[i]) return a[i] < b[i];
  return false;
}

}  // namespace

// Algorithm 5.5. Intersections are parameters on the original segment, so no error
// accumulates over repeated clips, and each endpoint is clipped at most once per boundary
// (the bit is cleared once the endpoint lies on that boundary): the loop ends after <= 8 steps.
std::optional<ClippedSegment2> ClipSegmentCohenSutherland(const Vec2& a, const Vec2& b, const ClipRect& window) {
  ClippedSegment2 s{a, b, 0, 1};
  unsigned done1 = 0, done2 = 0;
  for (;;) {
    const unsigned code1 = Outcode2(s.a, window) & ~done1;
    const unsigned code2 = Outcode2(s.b, window) & ~done2;
    if ((code1 & code2) != 0) return std::nullopt;  // both beyond the same boundary line
    const unsigned code = code1 | code2;
    if (code == 0) break;
    unsigned bit = kEast;
    while (!(code & bit)) bit >>= 1;  // the first 1-bit in O N W S order
    const double t = CrossParameter(a, b, bit, window);
    if (code1 & bit) {
      s.t0 = t;
      s.a = PointOnBoundary(a, b, t, bit, window);
      done1 |= bit;
    } else {
      s.t1 = t;
      s.b = PointOnBoundary(a, b, t, bit, window);
      done2 |= bit;
    }
  }
  if (s.t0 > s.t1) return std::nullopt;  // can only happen through rounding at a corner
  return s;
}

// Algorithms 5.7 / 5.8: numerator Z and denominator N per boundary; N > 0 enters, N < 0 leaves.
std::optional<ClippedSegment2> ClipSegmentLiangBarsky(const Vec2& a, const Vec2& b, const ClipRect& window) {
  const Vec2 d = b - a;
  double muIn = 0, muOut = 1;
  unsigned inBit = 0, outBit = 0;
  const auto somethingLeft = [&](double z, double n, unsigned bit) {
    if (n > 0) {
      const double mu = z / n;
      if (mu > muIn) muIn = mu, inBit = bit;
    } else if (n < 0) {
      const double mu = z / n;
      if (mu < muOut) muOut = mu, outBit = bit;
    } else {
      return z <= 0;  // parallel to the boundary: inside or outside its half plane
    }
    return muIn <= muOut;
  };
  if (!somethingLeft(a.x() - window.xMax, -d.x(), kEast) || !somethingLeft(a.y() - window.yMax, -d.y(), kNorth) ||
      !somethingLeft(window.xMin - a.x(), d.x(), kWest) || !somethingLeft(window.yMin - a.y(), d.y(), kSouth)) {
    return std::nullopt;
  }
  ClippedSegment2 s{a, b, muIn, muOut};
  if (muOut < 1) s.b = PointOnBoundary(a, b, muOut, outBit, window);
  if (muIn > 0) s.a = PointOnBoundary(a, b, muIn, inBit, window);
  return s;
}

// 5.2.4: one pass per half plane; per edge (p, q) the four cases of example 5.9 output q,
// the exit point, nothing, or the entry point and q.
std::vector<Vec2> ClipPolygon(const std::vector<Vec2>& polygon, const ClipRect& window) {
  std::vector<Vec2> in = polygon, out;
  for (unsigned bit : {kEast, kNorth, kWest, kSouth}) {
    if (in.empty()) break;
    out.clear();
    const auto distance = [&](const Vec2& p) {  // >= 0 inside the half plane
      switch (bit) {
        case kEast: return window.xMax - p.x();
        case kNorth: return window.yMax - p.y();
        case kWest: return p.x() - window.xMin;
        default: return p.y() - window.yMin;
      }
    };
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Vec2& p = in[i];
      const Vec2& q = in[(i + 1) % in.size()];
      const double dp = distance(p), dq = distance(q);
      if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) {
        out.push_back(PointOnBoundary(p, q, dp / (dp - dq), bit, window));
      }
      if (dq >= 0) out.push_back(q);
    }
    in.swap(out);
  }
  return in;
}

unsigned ClipOutcode(const Vec4& clip) {
  const std::array<double, 6> d = PlaneDistances(clip);
  unsigned code = 0;
  for (int i = 0; i < 6; ++i)
    if (!(d[i] >= 0)) code |= 1u << i;  // NaN counts as outside
  return code;
}

// 5.3 with Liang–Barsky's parameters: each plane's distance is linear along the segment, so
// t = da / (da - db) is where it crosses, computed before any divide by w.
std::optional<ClippedSegment4> ClipSegmentHomogeneous(const Vec4& a, const Vec4& b) {
  const std::array<double, 6> da = PlaneDistances(a), db = PlaneDistances(b);
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 6; ++i) {
    if (da[i] < 0 && db[i] < 0) return std::nullopt;
    if (da[i] < 0) t0 = std::max(t0, da[i] / (da[i] - db[i]));
    if (db[i] < 0) t1 = std::min(t1, da[i] / (da[i] - db[i]));
    if (t0 > t1) return std::nullopt;
  }
  ClippedSegment4 s{t0 > 0 ? Vec4(a + t0 * (b - a)) : a, t1 < 1 ? Vec4(a + t1 * (b - a)) : b, t0, t1};
  if (!(s.a.w() > 0) || !(s.b.w() > 0)) return std::nullopt;  // only the eye point w = 0 is left
  return s;
}

std::vector<ClipVertex> ClipPolygonHomogeneous(std::vector<ClipVertex> polygon) {
  unsigned all = 0;
  for (const ClipVertex& v : polygon) all |= ClipOutcode(v.position);
  std::vector<ClipVertex> out;
  for (int plane = 0; plane < 6 && !polygon.empty(); ++plane) {
    if (!(all & (1u << plane))) continue;  // every vertex inside this plane
    out.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const ClipVertex& p = polygon[i];
      const ClipVertex& q = polygon[(i + 1) % polygon.size()];
      const double dp = PlaneDistance(p.position, plane), dq = PlaneDistance(q.position, plane);
      if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) {
        // Canonical order: the same edge seen from either side is cut at the same point.
        const bool pFirst = LexLess(p.position, q.position);
        const ClipVertex& u = pFirst ? p : q;
        const ClipVertex& v = pFirst ? q : p;
        const double du = pFirst ? dp : dq, dv = pFirst ? dq : dp;
        const double t = du / (du - dv);
        out.push_back({u.position + t * (v.position - u.position), u.weights + t * (v.weights - u.weights)});
      }
      if (dq >= 0) out.push_back(q);
    }
    polygon.swap(out);
  }
  return polygon;
}

}  // namespace gestalt
