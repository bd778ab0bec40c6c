#include "render/raster_lines.h"

#include <algorithm>
#include <cmath>

namespace gestalt {
namespace {

// Fraction of [c - a/2, c + a/2] inside [lo, hi]: a pixel seen across a direction at angle has
// the extent a = |cos| + |sin|, so this box of width a gives the pixel's mean coverage (and
// the ink of a line is length x width at every slope).
double Overlap(double c, double lo, double hi, double a) {
  return std::clamp(std::min(c + 0.5 * a, hi) - std::max(c - 0.5 * a, lo), 0.0, a) / a;
}

// Coverage of the pixel centred at p by the stroke of segment a-b.
double Coverage(const Vec2& p, const Vec2& a, const Vec2& b, const LineStyle& style) {
  const Vec2 d = b - a;
  const double len = d.norm();
  const double half = 0.5 * style.width;
  const double extent = len > 0 ? (std::abs(d.x()) + std::abs(d.y())) / len : 1.0;
  if (style.roundCaps) {
    const double s = len > 0 ? std::clamp((p - a).dot(d) / (len * len), 0.0, 1.0) : 0.0;
    const double dist = (p - (a + s * d)).norm();
    if (!style.antialias) return dist <= std::max(half, 0.5) ? 1.0 : 0.0;
    return Overlap(dist, -half, half, extent);
  }
  if (!(len > 0)) return 0.0;
  const Vec2 u = d / len;
  const Vec2 n(-u.y(), u.x());
  const double along = (p - a).dot(u), across = (p - a).dot(n);
  if (!style.antialias) {
    return (std::abs(across) <= std::max(half, 0.5) && along >= 0 && along <= len) ? 1.0 : 0.0;
  }
  return Overlap(across, -half, half, extent) * Overlap(along, 0.0, len, extent);
}

// The largest coverage per pixel over a set of strokes, within a clamped pixel box.
class CoverageMask {
 public:
  CoverageMask(const Image& image, const std::vector<Vec2>& points, double reach) {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    for (const Vec2& p : points) {
      if (!p.allFinite()) continue;
      x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y()), x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
    }
    ix0_ = std::max(0, static_cast<int>(std::floor(std::max(x0 - reach, -1.0))));
    iy0_ = std::max(0, static_cast<int>(std::floor(std::max(y0 - reach, -1.0))));
    ix1_ = std::min(image.Width() - 1, static_cast<int>(std::floor(std::min(x1 + reach, double(image.Width())))));
    iy1_ = std::min(image.Height() - 1, static_cast<int>(std::floor(std::min(y1 + reach, double(image.Height())))));
    if (ix0_ <= ix1_ && iy0_ <= iy1_) mask_.assign(std::size_t(ix1_ - ix0_ + 1) * (iy1_ - iy0_ + 1), 0.0f);
  }

  void AddSegment(const Vec2& a, const Vec2& b, const LineStyle& style, double reach) {
    if (mask_.empty() || !a.allFinite() || !b.allFinite()) return;
    const int x0 = std::max(ix0_, static_cast<int>(std::floor(std::min(a.x(), b.x()) - reach)));
    const int x1 = std::min(ix1_, static_cast<int>(std::floor(std::max(a.x(), b.x()) + reach)));
    const int y0 = std::max(iy0_, static_cast<int>(std::floor(std::min(a.y(), b.y()) - reach)));
    const int y1 = std::min(iy1_, static_cast<int>(std::floor(std::max(a.y(), b.y()) + reach)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float c = static_cast<float>(Coverage({x + 0.5, y + 0.5}, a, b, style));
        float& m = mask_[std::size_t(y - iy0_) * (ix1_ - ix0_ + 1) + (x - ix0_)];
        m = std::max(m, c);
      }
  }

  void BlendInto(Image& image, const Color& color) const {
    if (mask_.empty()) return;
    for (int y = iy0_; y <= iy1_; ++y)
      for (int x = ix0_; x <= ix1_; ++x) {
        const float m = mask_[std::size_t(y - iy0_) * (ix1_ - ix0_ + 1) + (x - ix0_)];
        if (m > 0) image.Blend(x, y, color, m);
      }
  }

 private:
  int ix0_ = 0, iy0_ = 0, ix1_ = -1, iy1_ = -1;
  std::vector<float> mask_;
};

}  // namespace

void DrawLine(Image& image, const Vec2& a, const Vec2& b, const LineStyle& style) {
  DrawPolyline(image, {a, b}, style, false);
}

void DrawPolyline(Image& image, const std::vector<Vec2>& points, const LineStyle& style, bool closed) {
  if (points.empty() || !(style.width > 0)) return;
  std::vector<Vec2> path = points;
  if (closed && points.size() > 2) path.push_back(points.front());
  const double reach = 0.5 * std::max(style.width, 1.0) + 1.0;
  CoverageMask mask(image, path, reach);
  for (const std::vector<Vec2>& dash : SplitDashes(path, style.dashes, style.dashOffset)) {
    if (dash.size() == 1) mask.AddSegment(dash[0], dash[0], style, reach);
    for (std::size_t i = 0; i + 1 < dash.size(); ++i) mask.AddSegment(dash[i], dash[i + 1], style, reach);
  }
  mask.BlendInto(image, style.color);
}

// 3.4.2, approach 2: walk the pattern along the arc length.
std::vector<std::vector<Vec2>> SplitDashes(const std::vector<Vec2>& points, const std::vector<double>& dashes,
                                           double offset) {
  double period = 0;
  for (double d : dashes) period += std::max(d, 0.0);
  if (dashes.empty() || !(period > 0) || !std::isfinite(period)) return {points};
  const std::size_t n = dashes.size();
  std::size_t index = 0;
  double remaining = std::max(dashes[0], 0.0);
  double phase = std::fmod(offset, period);
  if (phase < 0) phase += period;
  while (phase > 0) {
    if (phase >= remaining) {
      phase -= remaining;
      index = (index + 1) % n;
      remaining = std::max(dashes[index], 0.0);
    } else {
      remaining -= phase;
      phase = 0;
    }
  }
  bool on = index % 2 == 0;
  std::vector<std::vector<Vec2>> out;
  std::vector<Vec2> current;
  if (on && !points.empty()) current.push_back(points[0]);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 &p = points[i], &q = points[i + 1];
    const double length = (q - p).norm();
    double pos = 0;
    while (length - pos > remaining) {
      pos += remaining;
      const Vec2 cut = p + (q - p) * (pos / length);
      if (on) {
        current.push_back(cut);
        out.push_back(std::move(current));
        current.clear();
      } else {
        current = {cut};
      }
      on = !on;
      index = (index + 1) % n;
      remaining = std::max(dashes[index], 0.0);
    }
    remaining -= length - pos;
    if (on) current.push_back(q);
  }
  if (on && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

// 3.3.2: per scan line through the pixel centres, the sorted crossings pair up into spans.
void FillPolygon(Image& image, const std::vector<std::vector<Vec2>>& rings, const Color& color) {
  double yMin = INFINITY, yMax = -INFINITY;
  for (const auto& ring : rings)
    for (const Vec2& p : ring) yMin = std::min(yMin, p.y()), yMax = std::max(yMax, p.y());
  if (!(yMin <= yMax)) return;
  const int j0 = std::max(0, static_cast<int>(std::ceil(yMin - 0.5)));
  const int j1 = std::min(image.Height() - 1, static_cast<int>(std::ceil(yMax - 0.5)) - 1);
  std::vector<double> xs;
  for (int j = j0; j <= j1; ++j) {
    const double yc = j + 0.5;
    xs.clear();
    for (const auto& ring : rings)
      for (std::size_t i = 0; i < ring.size(); ++i) {
        Vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
        if (q.y() < p.y() || (q.y() == p.y() && q.x() < p.x())) std::swap(p, q);  // canonical order
        if (!(p.y() <= yc && yc < q.y())) continue;                                 // half-open in y
        xs.push_back(p.x() + (yc - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int i0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int i1 = std::min(image.Width() - 1, static_cast<int>(std::ceil(xs[k + 1] - 0.5)) - 1);
      for (int i = i0; i <= i1; ++i) image.Blend(i, j, color);
    }
  }
}

}  // namespace gestalt
