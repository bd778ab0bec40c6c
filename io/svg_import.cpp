// import() of .svg with OpenSCAD 2021.01's rules (svg_import.h).
#include "io/svg_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include "io/internal/whole_file.h"
#include "io/internal/xml_scanner.h"
#include "kernel/core/bbox.h"

namespace gestalt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInchMm = 25.4;
using Path = std::vector<Vec2>;

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

// The number at the start of `s` (after spaces), 0 when there is none; `rest` gets what follows.
double LeadingNumber(std::string_view s, std::string_view* rest = nullptr) {
  const std::string copy(s);
  const char* begin = copy.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (rest) *rest = s.substr(std::size_t(end - begin));
  if (end == begin || !std::isfinite(v)) return 0.0;
  return v;
}

struct Length {
  enum class Unit { kUndefined, kNone, kPx, kPt, kPc, kIn, kCm, kMm, kOther };
  double number = 0.0;
  Unit unit = Unit::kUndefined;
};

Length ParseLength(std::string_view s) {
  while (!s.empty() && IsSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && IsSpace(s.back())) s.remove_suffix(1);
  if (s.empty()) return {};
  std::string_view unit;
  const double n = LeadingNumber(s, &unit);
  if (unit.size() == s.size()) return {};
  using U = Length::Unit;
  const U u = unit.empty() ? U::kNone : unit == "px" ? U::kPx : unit == "pt" ? U::kPt : unit == "pc" ? U::kPc : unit == "in" ? U::kIn
            : unit == "cm" ? U::kCm : unit == "mm" ? U::kMm : unit == "em" || unit == "ex" || unit == "%" ? U::kOther : U::kUndefined;
  return {u == U::kUndefined ? 0.0 : n, u};
}

// The numbers of a list ("10,20 30-5e2"), in SVG's number syntax.
std::vector<double> Numbers(std::string_view s) {
  std::vector<double> out;
  while (true) {
    while (!s.empty() && (IsSpace(s.front()) || s.front() == ',')) s.remove_prefix(1);
    if (s.empty()) return out;
    std::string_view rest;
    const double v = LeadingNumber(s, &rest);
    if (rest.size() == s.size()) return out;  // not a number: the list ends
    out.push_back(v);
    s = rest;
  }
}

Vec2 Apply(const Affine2d& t, const Vec2& v) { return t.linear * v + t.translation; }
Affine2d Compose(const Affine2d& a, const Affine2d& b) { return {a.linear * b.linear, a.linear * b.translation + a.translation}; }

// transform="..." as one affine map (the leftmost applied last).
Affine2d ParseTransform(std::string_view s) {
  Affine2d total;
  while (true) {
    while (!s.empty() && (IsSpace(s.front()) || s.front() == ',')) s.remove_prefix(1);
    const std::size_t open = s.find('(');
    const std::size_t close = s.find(')');
    if (open == std::string_view::npos || close == std::string_view::npos || close < open) return total;
    std::string_view name = s.substr(0, open);
    while (!name.empty() && IsSpace(name.back())) name.remove_suffix(1);
    const std::vector<double> a = Numbers(s.substr(open + 1, close - open - 1));
    s.remove_prefix(close + 1);
    auto arg = [&a](std::size_t i, double fallback) { return i < a.size() ? a[i] : fallback; };
    Affine2d t;
    if (name == "matrix") {
      t.linear << arg(0, 1), arg(2, 0), arg(1, 0), arg(3, 1);
      t.translation = Vec2(arg(4, 0), arg(5, 0));
    } else if (name == "translate") {
      t.translation = Vec2(arg(0, 0), arg(1, 0));
    } else if (name == "scale") {
      t.linear << arg(0, 1), 0, 0, arg(1, arg(0, 1));
    } else if (name == "rotate") {
      const double r = arg(0, 0) * kPi / 180.0, c = std::cos(r), sn = std::sin(r);
      const Vec2 center(arg(1, 0), arg(2, 0));
      t.linear << c, -sn, sn, c;
      t.translation = center - t.linear * center;
    } else if (name == "skewX") {
      t.linear << 1, std::tan(arg(0, 0) * kPi / 180.0), 0, 1;
    } else if (name == "skewY") {
      t.linear << 1, 0, std::tan(arg(0, 0) * kPi / 180.0), 1;
    } else {
      continue;  // unknown transform: ignored, as libsvg
    }
    total = Compose(total, t);
  }
}

// One shape's outlines in its user units, before its transform.
struct ShapeBuilder {
  std::vector<Path> paths;
  double strokeWidth = 1.0;
  LineCap cap = LineCap::kSquare;

  void Stroke(const Path& line) {
    const Shape2d outline = StrokePolyline(line, strokeWidth, cap);
    for (const Contour2d& c : outline.Contours()) {
      paths.push_back(c);
      if (!c.empty()) paths.back().push_back(c.front());
    }
  }
  static bool Open(const Path& p) { return (p.front() - p.back()).norm() > 0.1; }

  void Ellipse(double cx, double cy, double rx, double ry) {
    Path p;
    for (int i = 1; i <= 40; ++i) {
      const double a = i * (2 * kPi / 40.0);
      p.emplace_back(rx * std::sin(a) + cx, ry * std::cos(a) + cy);
    }
    paths.push_back(std::move(p));
  }

  // SVG's elliptical arc (implementation notes F.6.5) from `from` to `to` as libsvg samples it:
  // floor(|sweep| * 10 / pi) + 4 steps, the start point included.
  static void Arc(Path& out, Vec2 from, double rx, double ry, double angle, bool large, bool sweep, Vec2 to) {
    if (rx == 0.0 || ry == 0.0) {
      out.push_back(to);
      return;
    }
    const double c = std::cos(kPi * angle / 180.0), s = std::sin(kPi * angle / 180.0);
    const double dx = (from.x() - to.x()) / 2, dy = (from.y() - to.y()) / 2;
    const double x1 = c * dx + s * dy, y1 = -s * dx + c * dy;
    const double d = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry);
    if (d > 1) {
      rx = std::fabs(std::sqrt(d) * rx);
      ry = std::fabs(std::sqrt(d) * ry);
    }
    double t1 = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double t2 = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    if (t1 < 0) t1 = 0;
    double t3 = t2 > 0 ? std::sqrt(t1 / t2) : 0.0;
    if (large == sweep) t3 = -t3;
    const double cx1 = t3 * rx * y1 / ry, cy1 = t3 * -ry * x1 / rx;
    const double cx = c * cx1 - s * cy1 + (from.x() + to.x()) / 2.0, cy = s * cx1 + c * cy1 + (from.y() + to.y()) / 2.0;
    auto angleBetween = [](double ux, double uy, double vx, double vy) {
      double a = std::atan2(vy, vx) - std::atan2(uy, ux);
      return a < 0 ? a + 2 * kPi : a;
    };
    const double ux = (x1 - cx1) / rx, uy = (y1 - cy1) / ry, vx = (-x1 - cx1) / rx, vy = (-y1 - cy1) / ry;
    const double theta = angleBetween(1, 0, ux, uy);
    double delta = angleBetween(ux, uy, vx, vy);
    if (!sweep) delta -= 2 * kPi;
    const int steps = int(std::fabs(delta) * 10.0 / kPi + 4);
    for (int i = 0; i <= steps; ++i) {
      const double phi = theta + delta * i / steps;
      out.emplace_back(c * std::cos(phi) * rx - s * std::sin(phi) * ry + cx, s * std::cos(phi) * rx + c * std::sin(phi) * ry + cy);
    }
  }

  static void Quadratic(Path& out, Vec2 p0, Vec2 c, Vec2 p1) {
    for (int i = 1; i <= 20; ++i) {
      const double a = i * (1.0 / 20);
      out.push_back(p0 * std::pow(1 - a, 2) + c * 2 * std::pow(1 - a, 1) * a + p1 * a * a);
    }
  }
  static void Cubic(Path& out, Vec2 p0, Vec2 c1, Vec2 c2, Vec2 p1) {
    for (int i = 1; i <= 20; ++i) {
      const double a = i * (1.0 / 20);
      out.push_back(p0 * std::pow(1 - a, 3) + c1 * 3 * std::pow(1 - a, 2) * a + c2 * 3 * std::pow(1 - a, 1) * a * a + p1 * a * a * a);
    }
  }

  // path d="...": libsvg's reading (a moveto after an open subpath strokes it; a path with
  // any closepath leaves its last subpath unstroked).
  void PathData(std::string_view d) {
    paths.emplace_back();
    Vec2 cur = Vec2::Zero(), c1 = Vec2::Zero(), c2 = Vec2::Zero();
    bool lastCubic = false, lastQuadratic = false, closed = false;
    char cmd = ' ';
    std::vector<double> args;
    auto need = [](char k) {
      switch (k | 0x20) {
        case 'a': return 7;
        case 'c': return 6;
        case 's': case 'q': return 4;
        case 'm': case 'l': case 't': return 2;
        case 'h': case 'v': return 1;
        default: return 0;
      }
    };
    auto run = [&]() {
      const bool rel = cmd >= 'a';
      const Vec2 base = rel ? cur : Vec2::Zero();
      const char k = char(cmd | 0x20);
      Path& p = paths.back();
      bool cubic = false, quadratic = false;
      if (k == 'm') {
        const Vec2 to = base + Vec2(args[0], args[1]);
        cmd = rel ? 'l' : 'L';
        if (!p.empty()) {
          if (Open(p)) {
            const Path line = p;
            paths.pop_back();
            Stroke(line);
          }
          paths.emplace_back();
        }
        paths.back().push_back(to);
        cur = to;
      } else if (k == 'l') {
        cur = base + Vec2(args[0], args[1]);
        p.push_back(cur);
      } else if (k == 'h') {
        cur.x() = (rel ? cur.x() : 0.0) + args[0];
        p.push_back(cur);
      } else if (k == 'v') {
        cur.y() = (rel ? cur.y() : 0.0) + args[0];
        p.push_back(cur);
      } else if (k == 'c' || k == 's') {
        if (k == 's') {
          c1 = lastCubic ? Vec2(2 * cur - c2) : cur;
          c2 = base + Vec2(args[0], args[1]);
        } else {
          c1 = base + Vec2(args[0], args[1]);
          c2 = base + Vec2(args[2], args[3]);
        }
        const Vec2 to = base + Vec2(args[k == 's' ? 2 : 4], args[k == 's' ? 3 : 5]);
        Cubic(p, cur, c1, c2, to);
        cur = to;
        cubic = true;
      } else if (k == 'q' || k == 't') {
        if (k == 't') {
          c1 = lastQuadratic ? Vec2(2 * cur - c1) : cur;
        } else {
          c1 = base + Vec2(args[0], args[1]);
        }
        const Vec2 to = base + Vec2(args[k == 't' ? 0 : 2], args[k == 't' ? 1 : 3]);
        Quadratic(p, cur, c1, to);
        cur = to;
        quadratic = true;
      } else if (k == 'a') {
        const Vec2 to = base + Vec2(args[5], args[6]);
        Arc(p, cur, std::fabs(args[0]), std::fabs(args[1]), args[2], args[3] > 0.5, args[4] > 0.5, to);
        cur = to;
      }
      lastCubic = cubic;
      lastQuadratic = quadratic;
      args.clear();
    };
    auto close = [&]() {
      if (!paths.back().empty()) {
        const Vec2 first = paths.back().front();
        paths.back().push_back(first);
        cur = first;
      }
      paths.emplace_back();
      closed = true;
      lastCubic = lastQuadratic = false;
    };
    std::string_view s = d;
    while (true) {
      while (!s.empty() && (IsSpace(s.front()) || s.front() == ',')) s.remove_prefix(1);
      if (s.empty()) break;
      const char ch = s.front();
      if (std::string_view("MmLlHhVvCcSsQqTtAaZz").find(ch) != std::string_view::npos) {
        s.remove_prefix(1);
        cmd = ch;
        args.clear();
        if ((ch | 0x20) == 'z') close();
        continue;
      }
      std::string_view rest;
      const double v = LeadingNumber(s, &rest);
      if (rest.size() == s.size()) break;  // neither a command nor a number: the data ends
      s = rest;
      if ((cmd | 0x20) == 'z' || need(cmd) == 0) continue;
      args.push_back(v);
      if (int(args.size()) == need(cmd)) run();
    }
    while (!paths.empty() && paths.back().empty()) paths.pop_back();
    if (!closed && !paths.empty() && Open(paths.back())) {
      const Path line = paths.back();
      paths.pop_back();
      Stroke(line);
    }
  }
};

std::string FormatG(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The value of `name` in a style="a:b;c:d" attribute (libsvg's exact split: no trimming).
std::string StyleValue(const std::string& style, std::string_view name) {
  std::size_t start = 0;
  while (start <= style.size()) {
    const std::size_t end = std::min(style.find(';', start), style.size());
    const std::string_view item(style.data() + start, end - start);
    const std::size_t colon = item.find(':');
    if (colon != std::string_view::npos && item.find(':', colon + 1) == std::string_view::npos && item.substr(0, colon) == name) {
      return std::string(item.substr(colon + 1));
    }
    start = end + 1;
  }
  return {};
}

struct Page {
  Length width, height;
  bool viewBoxValid = false;
  double vbX = 0, vbY = 0, vbWidth = 0, vbHeight = 0;
  enum class Align { kNone, kMin, kMid, kMax };
  Align alignX = Align::kMid, alignY = Align::kMid;
  bool meet = true;
};

Page ReadPage(const internal::XmlScanner& x) {
  Page p;
  p.width = ParseLength(x.AttributeText("width").value_or(""));
  p.height = ParseLength(x.AttributeText("height").value_or(""));
  const std::vector<double> vb = Numbers(x.AttributeText("viewBox").value_or(""));
  if (vb.size() == 4 && vb[2] > 0 && vb[3] > 0) {
    p.viewBoxValid = true;
    p.vbX = vb[0], p.vbY = vb[1], p.vbWidth = vb[2], p.vbHeight = vb[3];
  }
  const std::string par = x.AttributeText("preserveAspectRatio").value_or("");
  if (par.find("none") != std::string::npos) {
    p.alignX = p.alignY = Page::Align::kNone;
  } else {
    auto axis = [&par](const char* min, const char* mid, const char* max) {
      if (par.find(min) != std::string::npos) return Page::Align::kMin;
      if (par.find(max) != std::string::npos) return Page::Align::kMax;
      (void)mid;
      return Page::Align::kMid;
    };
    p.alignX = axis("xMin", "xMid", "xMax");
    p.alignY = axis("YMin", "YMid", "YMax");
    p.meet = par.find("slice") == std::string::npos;
  }
  return p;
}

double ToMm(const Length& l, double viewBox, bool viewBoxValid, double dpi) {
  using U = Length::Unit;
  switch (l.unit) {
    case U::kNone: return kInchMm * l.number / dpi;
    case U::kPx: return kInchMm * l.number / 96.0;
    case U::kPt: return kInchMm * l.number / 72.0;
    case U::kPc: return kInchMm * l.number / 6.0;
    case U::kIn: return kInchMm * l.number;
    case U::kCm: return 10 * l.number;
    case U::kMm: return l.number;
    case U::kUndefined: return viewBoxValid ? kInchMm * viewBox / dpi : 0.0;
    default: return viewBoxValid ? viewBox : 0.0;
  }
}

double Alignment(Page::Align a, double pageMm, double scale, double viewBox) {
  if (a == Page::Align::kMid) return pageMm / 2.0 - scale * viewBox / 2.0;
  if (a == Page::Align::kMax) return pageMm - scale * viewBox;
  return 0.0;
}

// One shape element's outlines, transformed by `transform` (still in user units, y down).
std::vector<Path> ShapeOf(const std::string& name, const internal::XmlScanner& x, const Affine2d& transform) {
  auto attr = [&x](const char* n) { return x.AttributeText(n).value_or(""); };
  auto number = [&attr](const char* n) { return LeadingNumber(attr(n)); };
  ShapeBuilder b;
  const std::string style = attr("style");
  const std::string width = attr("stroke-width");
  b.strokeWidth = LeadingNumber(width.empty() ? StyleValue(style, "stroke-width") : width);
  if (b.strokeWidth < 0.01) b.strokeWidth = 1.0;
  const std::string capText = x.AttributeText("stroke-linecap").has_value() && !attr("stroke-linecap").empty()
                                  ? attr("stroke-linecap") : StyleValue(style, "stroke-linecap");
  b.cap = capText == "butt" ? LineCap::kButt : capText == "round" ? LineCap::kRound : LineCap::kSquare;
  if (name == "path") {
    b.PathData(attr("d"));
  } else if (name == "rect") {
    const double rx0 = number("x"), ry0 = number("y"), w = number("width"), h = number("height");
    double rx = number("rx"), ry = number("ry");
    const bool hasRx = !(std::fabs(rx) < 1e-8), hasRy = !(std::fabs(ry) < 1e-8);
    if (hasRx || hasRy) {
      if (!hasRx) rx = ry;
      if (!hasRy) ry = rx;
      rx = std::min(rx, w / 2);
      ry = std::min(ry, h / 2);
      // libsvg writes the rounded rectangle as path data with 6 significant digits
      auto g = FormatG;
      const std::string r = g(rx) + "," + g(ry) + " 0 0,1 ";
      b.PathData("M " + g(rx0 + rx) + "," + g(ry0) + " H " + g(rx0 + w - rx) + " A " + r + g(rx0 + w) + "," + g(ry0 + ry) +
                 " V " + g(ry0 + h - ry) + " A " + r + g(rx0 + w - rx) + "," + g(ry0 + h) + " H " + g(rx0 + rx) + " A " + r +
                 g(rx0) + "," + g(ry0 + h - ry) + " V " + g(ry0 + ry) + " A " + r + g(rx0 + rx) + "," + g(ry0) + " z");
    } else {
      b.paths.push_back({{rx0, ry0}, {rx0 + w, ry0}, {rx0 + w, ry0 + h}, {rx0, ry0 + h}, {rx0, ry0}});
    }
  } else if (name == "circle") {
    b.Ellipse(number("cx"), number("cy"), number("r"), number("r"));
  } else if (name == "ellipse") {
    b.Ellipse(number("cx"), number("cy"), number("rx"), number("ry"));
  } else if (name == "line") {
    b.Stroke({{number("x1"), number("y1")}, {number("x2"), number("y2")}});
  } else if (name == "polyline" || name == "polygon") {
    const std::vector<double> v = Numbers(attr("points"));
    Path p;
    for (std::size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
    if (name == "polyline") {
      b.Stroke(p);
    } else {
      b.paths.push_back(std::move(p));
    }
  }
  for (Path& p : b.paths)
    for (Vec2& v : p) v = Apply(transform, v);
  return b.paths;
}

bool IsShape(const std::string& n) {
  return n == "path" || n == "rect" || n == "circle" || n == "ellipse" || n == "line" || n == "polyline" || n == "polygon";
}
bool IsContainer(const std::string& n) { return n == "svg" || n == "g" || n == "text" || n == "tspan"; }

}  // namespace

Shape2d ReadSvg(const std::string& path, const SvgImportOptions& options, const std::function<void(const std::string&)>& warn) {
  const std::string text = internal::ReadWholeFile(path);
  internal::XmlScanner x(text, path, true);
  // The transform each open element passes to a shape inside it: libsvg composes the
  // transforms of the shape and of its enclosing svg / g / text elements below the root (the
  // root's own and other elements' are not applied).
  std::vector<Affine2d> open;
  std::vector<std::vector<Path>> shapes;
  std::optional<Page> page;
  int defs = 0;
  std::vector<std::string> skipped;
  using Event = internal::XmlScanner::Event;
  for (Event e = x.Next(); e != Event::kDone; e = x.Next()) {
    const std::string name(x.LocalName());
    if (e == Event::kEnd) {
      if (name == "defs") --defs;
      open.pop_back();
      continue;
    }
    if (name == "defs") ++defs;
    const Affine2d parent = open.empty() ? Affine2d{} : open.back();
    Affine2d mine = parent;
    if (defs == 0 && (IsShape(name) || IsContainer(name))) {
      if (!open.empty()) mine = Compose(parent, ParseTransform(x.AttributeText("transform").value_or("")));
      if (name == "svg") page = ReadPage(x);
      if (IsShape(name)) shapes.push_back(ShapeOf(name, x, mine));
      if (name == "text" && std::find(skipped.begin(), skipped.end(), name) == skipped.end()) skipped.push_back(name);
    } else if (defs == 0 && (name == "use" || name == "image") && std::find(skipped.begin(), skipped.end(), name) == skipped.end()) {
      skipped.push_back(name);
    }
    open.push_back(IsContainer(name) ? mine : parent);
  }
  for (const std::string& n : skipped) warn("import(): SVG <" + n + "> elements are not read (as OpenSCAD 2021.01): skipped");

  // The page: millimetres per user unit, alignment, and the y flip (import_svg of 2021.01).
  double heightMm = 0.0;
  Vec2 scale(1.0, 1.0), align(0.0, 0.0), viewBox(0.0, 0.0);
  if (page) {
    const Page& p = *page;
    const double widthMm = ToMm(p.width, p.vbWidth, p.viewBoxValid, options.dpi);
    heightMm = ToMm(p.height, p.vbHeight, p.viewBoxValid, options.dpi);
    if (p.viewBoxValid) {
      viewBox = Vec2(p.vbX, p.vbY);
      scale = Vec2(widthMm / p.vbWidth, heightMm / p.vbHeight);
      if (p.alignX != Page::Align::kNone) {
        const double s = p.meet ? std::min(scale.x(), scale.y()) : std::max(scale.x(), scale.y());
        scale = Vec2(s, s);
        align = Vec2(Alignment(p.alignX, widthMm, s, p.vbWidth), Alignment(p.alignY, heightMm, s, p.vbHeight));
      }
    }
  }
  BBox box;
  for (const auto& s : shapes)
    for (const Path& p : s)
      for (const Vec2& v : p) box.Add(Vec3(scale.x() * v.x(), scale.y() * v.y(), 0.0));
  if (box.Empty()) return {};
  const Vec3 mid = box.Center();
  const double cx = options.center ? mid.x() : -align.x();
  const double cy = options.center ? mid.y() : heightMm - align.y();
  std::vector<Shape2d> parts;
  for (const auto& s : shapes) {
    std::vector<Vec2> points;
    std::vector<std::vector<int>> paths;
    for (const Path& p : s) {
      if (p.size() < 3) continue;
      paths.emplace_back();
      for (const Vec2& v : p) {
        paths.back().push_back(int(points.size()));
        points.emplace_back(scale.x() * (-viewBox.x() + v.x()) - cx, scale.y() * (-viewBox.y() - v.y()) + cy);
      }
    }
    if (!paths.empty()) parts.push_back(Polygon(points, paths));
  }
  return UnionAll(parts);
}

}  // namespace gestalt
