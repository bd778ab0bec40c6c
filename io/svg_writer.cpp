#include "io/svg_writer.h"

#include "io/internal/byte_stream.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <tuple>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

// Fixed-point with at most `decimals` digits, trailing zeros and a lone "-0" removed.
void AppendNumber(std::string& out, double v, int decimals) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  char* end = r.ptr;
  if (std::find(buf, end, '.') != end) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  if (end - buf == 2 && buf[0] == '-' && buf[1] == '0') {
    out += '0';
    return;
  }
  out.append(buf, end);
}

std::string Hex(const Color& c) {
  auto channel = [](float v) { return static_cast<int>(std::lround(std::clamp(static_cast<double>(v), 0.0, 1.0) * 255.0)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
  return buf;
}

// Escapes the five XML special characters.
std::string Xml(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace

std::string SvgString(const Drawing& d, const SvgOptions& opt) {
  if (d.width <= 0 || d.height <= 0) throw InvalidInput("SvgString: the drawing has no positive width and height");
  const int dec = std::clamp(opt.decimals, 0, 12);
  std::string out;
  out.reserve(256 + 24 * d.lines.size() + 64 * d.polygons.size());
  auto num = [&](double v) { AppendNumber(out, v, dec); };
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"";
  out += std::to_string(d.width) + "\" height=\"" + std::to_string(d.height) + "\" viewBox=\"0 0 " +
         std::to_string(d.width) + " " + std::to_string(d.height) + "\">\n";
  if (!opt.background.empty())
    out += "<rect class=\"background\" width=\"100%\" height=\"100%\" fill=\"" + Xml(opt.background) + "\"/>\n";

  if (!d.polygons.empty()) {
    out += "<g class=\"faces\" stroke-linejoin=\"round\"";
    if (opt.polygonSeamWidth > 0) {
      out += " stroke-width=\"";
      num(opt.polygonSeamWidth);
      out += "\"";
    }
    out += ">\n";
    for (const FilledPolygon& p : d.polygons) {
      const std::string fill = Hex(p.fill);
      out += "<polygon class=\"object-" + std::to_string(p.object) + "\" fill=\"" + fill + "\"";
      if (p.fill.a < 1.0f) {
        out += " fill-opacity=\"";
        num(std::max(0.0f, p.fill.a));
        out += "\"";
      }
      if (opt.polygonSeamWidth > 0) {
        out += " stroke=\"" + fill + "\"";
        if (p.fill.a < 1.0f) {  // the seam as transparent as the fill
          out += " stroke-opacity=\"";
          num(std::max(0.0f, p.fill.a));
          out += "\"";
        }
      }
      out += " points=\"";
      for (std::size_t i = 0; i < p.points.size(); ++i) {
        if (i) out += ' ';
        num(p.points[i].x());
        out += ',';
        num(p.points[i].y());
      }
      out += "\"/>\n";
    }
    out += "</g>\n";
  }

  // Lines by object, then kind (hidden below visible), then class: PaintOrder.
  std::map<std::tuple<std::uint32_t, int, int>, std::vector<const Polyline*>> groups;
  for (const Polyline& l : d.lines) {
    if (l.points.size() < 2 || (l.kind == LineKind::kHidden && !opt.drawHidden)) continue;
    groups[PaintOrder(l)].push_back(&l);
  }
  std::uint32_t openObject = 0xffffffffu;
  int openKind = -1;
  auto closeKind = [&] {
    if (openKind >= 0) out += "</g>\n";
    openKind = -1;
  };
  for (const auto& [key, lines] : groups) {
    const auto [object, kindIndex, classIndex] = key;
    if (object != openObject) {
      closeKind();
      if (openObject != 0xffffffffu) out += "</g>\n";
      const std::string name = object < d.objects.size() && !d.objects[object].empty()
                                   ? d.objects[object] : "object-" + std::to_string(object);
      out += "<g class=\"object\" id=\"" + Xml(name) +
             "\" fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
      openObject = object;
    }
    const LineKind kind = kindIndex == 0 ? LineKind::kHidden : LineKind::kVisible;
    if (kindIndex != openKind) {
      closeKind();
      // The group carries the stroke of its kind's plain lines (creases for visible ones).
      const Stroke group = LineStroke(opt, kind, EdgeClass::kCrease);
      out += std::string("<g class=\"") + Name(kind) + "\" stroke=\"" + Xml(group.color) + "\" stroke-width=\"";
      num(group.width);
      out += "\"";
      if (!group.dash.empty()) out += " stroke-dasharray=\"" + Xml(group.dash) + "\"";
      out += ">\n";
      openKind = kindIndex;
    }
    const EdgeClass edgeClass = static_cast<EdgeClass>(classIndex);
    out += std::string("<path class=\"") + Name(kind) + " " + Name(edgeClass) + "\"";
    const double width = LineStroke(opt, kind, edgeClass).width;
    if (width != LineStroke(opt, kind, EdgeClass::kCrease).width) {
      out += " stroke-width=\"";
      num(width);
      out += "\"";
    }
    out += " d=\"";
    for (const Polyline* l : lines) {
      for (std::size_t i = 0; i < l->points.size(); ++i) {
        out += i == 0 ? 'M' : (i == 1 ? 'L' : ' ');
        num(l->points[i].x());
        out += ' ';
        num(l->points[i].y());
      }
    }
    out += "\"/>\n";
  }
  closeKind();
  if (openObject != 0xffffffffu) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

void WriteSvg(const std::string& path, const Drawing& drawing, const SvgOptions& options) {
  internal::ByteSink::WriteFile(path, SvgString(drawing, options));
}

}  // namespace gestalt
