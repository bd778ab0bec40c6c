#include "render/line_strokes.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

#include "kernel/core/error.h"
#include "render/raster_lines.h"

namespace gestalt {
namespace {

bool IsOutline(EdgeClass c) { return c == EdgeClass::kSilhouette || c == EdgeClass::kBoundary || c == EdgeClass::kIntersection; }

// "#rrggbb" as the Image's colour (byte / 255 per channel, as WritePng stores it).
Color HexColor(const std::string& hex) {
  const bool ok = hex.size() == 7 && hex[0] == '#' &&
                  std::all_of(hex.begin() + 1, hex.end(), [](unsigned char c) { return std::isxdigit(c); });
  if (!ok) throw InvalidInput("render: stroke colour '" + hex + "' is not #rrggbb");
  const auto v = static_cast<unsigned>(std::stoul(hex.substr(1), nullptr, 16));
  return {((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1.0f};
}

std::vector<double> DashArray(const std::string& text) {
  std::vector<double> dashes;
  std::istringstream in(text);
  for (double v; in >> v;) dashes.push_back(v);
  return dashes;
}

}  // namespace

Stroke LineStroke(const LineStrokes& strokes, LineKind kind, EdgeClass edgeClass) {
  if (kind == LineKind::kHidden) return {strokes.hiddenWidth, strokes.hiddenStroke, strokes.hiddenDash};
  return {IsOutline(edgeClass) ? strokes.outlineWidth : strokes.visibleWidth, strokes.stroke, ""};
}

void RasteriseDrawing(const Drawing& d, Image& image, const LineStrokes& strokes) {
  for (const FilledPolygon& p : d.polygons) FillPolygon(image, {p.points}, p.fill);
  std::vector<const Polyline*> lines;
  for (const Polyline& line : d.lines)
    if (line.points.size() >= 2 && (line.kind == LineKind::kVisible || strokes.drawHidden)) lines.push_back(&line);
  std::stable_sort(lines.begin(), lines.end(), [](const Polyline* a, const Polyline* b) { return PaintOrder(*a) < PaintOrder(*b); });
  for (const Polyline* line : lines) {
    const Stroke stroke = LineStroke(strokes, line->kind, line->edgeClass);
    LineStyle style;
    style.color = HexColor(stroke.color);
    style.width = stroke.width;
    style.dashes = DashArray(stroke.dash);
    style.roundCaps = true;
    DrawPolyline(image, line->points, style);
  }
}

}  // namespace gestalt
