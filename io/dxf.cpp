#include "io/dxf.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "kernel/core/error.h"
#include "kernel/core/tolerance.h"

namespace gestalt {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Line {
  Vec2 a, b;
};

// One entity's group values as read.
struct Entity {
  std::string type, layer, block;
  std::vector<double> x, y, x2, y2;
  double radius = 0, angle0 = 0, angle1 = 0, scaleX = 1, scaleY = 1, rotation = 0;
  int flags = 0;
};

// OpenSCAD's Grid2d::align at resolution 0.001: the point moved to its cell's grid point, or
// to the nearest occupied neighbouring cell's when its own is empty.
class Grid {
 public:
  Vec2 Align(const Vec2& p) {
    std::int64_t ix = std::llround(p.x() / kRes), iy = std::llround(p.y() / kRes);
    if (!cells_.count({ix, iy})) {
      int best = 10;
      std::int64_t bx = ix, by = iy;
      for (std::int64_t jx = ix - 1; jx <= ix + 1; ++jx)
        for (std::int64_t jy = iy - 1; jy <= iy + 1; ++jy) {
          if (!cells_.count({jx, jy})) continue;
          const int d = int(std::llabs(ix - jx) + std::llabs(iy - jy));
          if (d < best) best = d, bx = jx, by = jy;
        }
      ix = bx, iy = by;
    }
    cells_.insert({ix, iy});
    return Vec2(double(ix) * kRes, double(iy) * kRes);
  }

 private:
  static constexpr double kRes = 1.0 / 1024;  // OpenSCAD's GRID_COARSE
  std::set<std::pair<std::int64_t, std::int64_t>> cells_;
};

class Reader {
 public:
  Reader(const std::string& path, const DxfOptions& o, const std::function<void(const std::string&)>& warn)
      : path_(path), o_(o), warn_(warn) {}

  Shape2d Read() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw Error("import(): cannot open DXF file '" + path_ + "'");
    std::string codeText, value;
    std::uint64_t line = 0;
    Entity e;
    while (std::getline(in, codeText) && std::getline(in, value)) {
      line += 2;
      const int code = Code(codeText, line - 1);
      Trim(value);
      if (code == 0) {
        Finish(e);
        e = Entity{};
        e.type = value;
        if (value == "SECTION") section_.clear();
        if (value == "ENDSEC") section_.clear();
        continue;
      }
      if (e.type == "SECTION" && code == 2) section_ = value;
      if (code == 2 && e.type == "BLOCK") block_ = value;
      if (code == 2 && e.type == "INSERT") e.block = value;
      if (code == 8) e.layer = value;
      if (code == 10) e.x.push_back(Number(value, line));
      if (code == 20) e.y.push_back(Number(value, line));
      if (code == 11) e.x2.push_back(Number(value, line));
      if (code == 21) e.y2.push_back(Number(value, line));
      if (code == 40) e.radius = Number(value, line);
      if (code == 41) e.scaleX = Number(value, line);
      if (code == 42) e.scaleY = Number(value, line);
      if (code == 50) e.angle0 = e.rotation = Number(value, line);
      if (code == 51) e.angle1 = Number(value, line);
      if (code == 70) e.flags = int(std::clamp(Number(value, line), -1e9, 1e9));  // a bit field; int() of 1e20 is undefined
    }
    Finish(e);
    return Loops();
  }

 private:
  static void Trim(std::string& s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    std::size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    s.erase(0, i);
  }
  int Code(std::string text, std::uint64_t line) const {
    Trim(text);
    std::size_t used = 0;
    int c = 0;
    try {
      c = std::stoi(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size()) throw ParseError(FileLocation{.file = path_, .line = line}, "expected a DXF group code, found '" + text + "'");
    return c;
  }
  double Number(const std::string& text, std::uint64_t line) const {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(v)) {
      throw ParseError(FileLocation{.file = path_, .line = line}, "expected a number, found '" + text + "'");
    }
    return v;
  }

  // A line in drawing units: into the current block (as read) or, in ENTITIES, the result.
  void Add(const Vec2& a, const Vec2& b, bool inBlock) {
    if (inBlock) {
      blocks_[block_].push_back({a, b});
    } else {
      lines_.push_back({(a - o_.origin) * o_.scale, (b - o_.origin) * o_.scale});
    }
  }
  void Arc(const Vec2& c, double r, double start, double stop, bool inBlock) {
    // OpenSCAD adds 360 to the stop angle until it passes the start: the same span in O(1)
    // (a loop never ends at 1e300, where adding 360 changes nothing).
    if (start > stop) stop = start + (360.0 - std::fmod(start - stop, 360.0));
    const double count = std::ceil(OpenScadFragmentCount(r * (inBlock ? 1.0 : o_.scale), o_.fragments) * (stop - start) / 360);
    if (!(count <= double(eps::kMaxSegments))) {
      throw InvalidInput("an ARC from " + std::to_string(start) + " to " + std::to_string(stop) + " degrees needs more than eps::kMaxSegments segments");
    }
    const int n = int(count);
    for (int i = 0; i < n; ++i) {
      const double a1 = (start + (stop - start) * i / n) * kPi / 180.0, a2 = (start + (stop - start) * (i + 1) / n) * kPi / 180.0;
      Add(c + r * Vec2(std::cos(a1), std::sin(a1)), c + r * Vec2(std::cos(a2), std::sin(a2)), inBlock);
    }
  }

  void Finish(const Entity& e) {
    if (e.type.empty() || e.type == "SECTION" || e.type == "ENDSEC" || e.type == "EOF") return;
    if (e.type == "VERTEX" && polyline_) {
      if (!e.x.empty() && !e.y.empty()) polyline_->push_back(Vec2(e.x[0], e.y[0]));
      return;
    }
    if (e.type == "SEQEND" && polyline_) {
      Polyline(*polyline_, polylineClosed_, polylineInBlock_);
      polyline_.reset();
      return;
    }
    const bool inBlock = section_ == "BLOCKS";
    if (section_ != "ENTITIES" && !inBlock) return;
    if (!inBlock && !o_.layer.empty() && e.layer != o_.layer) return;
    auto at = [&](std::size_t i) { return Vec2(i < e.x.size() ? e.x[i] : 0.0, i < e.y.size() ? e.y[i] : 0.0); };
    if (e.type == "LINE") {
      Add(at(0), Vec2(e.x2.empty() ? 0.0 : e.x2[0], e.y2.empty() ? 0.0 : e.y2[0]), inBlock);
    } else if (e.type == "LWPOLYLINE") {
      std::vector<Vec2> pts;
      for (std::size_t i = 0; i < std::min(e.x.size(), e.y.size()); ++i) pts.push_back(at(i));
      Polyline(pts, (e.flags & 1) != 0, inBlock);
    } else if (e.type == "POLYLINE") {
      polyline_ = std::vector<Vec2>{};
      polylineClosed_ = (e.flags & 1) != 0;
      polylineInBlock_ = inBlock;
    } else if (e.type == "CIRCLE") {
      Arc(at(0), e.radius, 0.0, 360.0, inBlock);
    } else if (e.type == "ARC") {
      Arc(at(0), e.radius, e.angle0, e.angle1, inBlock);
    } else if (e.type == "INSERT" && !inBlock) {
      const double a = e.rotation * kPi / 180.0;
      for (const Line& l : blocks_[e.block]) {
        auto place = [&](const Vec2& p) -> Vec2 {
          const Vec2 q(p.x() * e.scaleX, p.y() * e.scaleY);
          return Vec2(std::cos(a) * q.x() - std::sin(a) * q.y(), std::sin(a) * q.x() + std::cos(a) * q.y()) + at(0);
        };
        Add(place(l.a), place(l.b), false);
      }
    } else if (e.type != "BLOCK" && e.type != "ENDBLK" && !inBlock) {
      if (skipped_.insert(e.type).second) warn_(path_ + ": DXF entity " + e.type + " is not supported: ignored");
    }
  }
  void Polyline(const std::vector<Vec2>& pts, bool closed, bool inBlock) {
    for (std::size_t i = 1; i < pts.size(); ++i) Add(pts[i - 1], pts[i], inBlock);
    if (closed && pts.size() > 2) Add(pts.back(), pts.front(), inBlock);
  }

  // The lines' paths as contours.
  Shape2d Loops() {
    Grid grid;
    std::map<std::pair<double, double>, int> index;
    std::vector<Vec2> points;
    std::vector<std::array<int, 2>> edges;
    auto id = [&](const Vec2& p) {
      auto [it, added] = index.emplace(std::make_pair(p.x(), p.y()), int(points.size()));
      if (added) points.push_back(p);
      return it->second;
    };
    for (const Line& l : lines_) {
      const int a = id(grid.Align(l.a)), b = id(grid.Align(l.b));
      if (a != b) edges.push_back({a, b});
    }
    std::vector<std::vector<int>> at(points.size());  // the lines at each point, in file order
    for (int i = 0; i < int(edges.size()); ++i) {
      at[std::size_t(edges[std::size_t(i)][0])].push_back(i);
      at[std::size_t(edges[std::size_t(i)][1])].push_back(i);
    }
    // OpenSCAD's DxfData: first the open paths, each from an end no other line meets, walking
    // on while a line continues it; then closed paths from what is left. Open paths are closed
    // by their last point joining their first, as OpenSCAD closes them.
    std::vector<bool> gone(edges.size(), false);
    auto walk = [&](int e, int from) {
      std::vector<int> path{from};
      int v = from;
      for (;;) {
        gone[std::size_t(e)] = true;
        v = edges[std::size_t(e)][0] == v ? edges[std::size_t(e)][1] : edges[std::size_t(e)][0];
        path.push_back(v);
        e = -1;
        for (int f : at[std::size_t(v)])
          if (!gone[std::size_t(f)]) {
            e = f;
            break;
          }
        if (e < 0) break;
      }
      if (path.size() > 1 && path.back() == path.front()) path.pop_back();
      return path;
    };
    auto alone = [&](int v, int e) {
      for (int f : at[std::size_t(v)])
        if (f != e && !gone[std::size_t(f)]) return false;
      return true;
    };
    std::vector<std::vector<int>> paths;
    std::size_t open = 0;
    for (bool found = true; found;) {
      found = false;
      for (int e = 0; e < int(edges.size()) && !found; ++e) {
        if (gone[std::size_t(e)]) continue;
        for (int j = 0; j < 2 && !found; ++j) {
          if (!alone(edges[std::size_t(e)][std::size_t(j)], e)) continue;
          paths.push_back(walk(e, edges[std::size_t(e)][std::size_t(j)]));
          ++open;
          found = true;
        }
      }
    }
    for (int e = 0; e < int(edges.size()); ++e)
      if (!gone[std::size_t(e)]) paths.push_back(walk(e, edges[std::size_t(e)][0]));
    if (open > 0) warn_(path_ + ": " + std::to_string(open) + " open path(s) closed (as OpenSCAD closes them)");
    std::erase_if(paths, [](const std::vector<int>& p) { return p.size() < 3; });
    if (paths.empty()) return {};
    return Polygon(points, paths);
  }

  std::string path_;
  DxfOptions o_;
  std::function<void(const std::string&)> warn_;
  std::string section_, block_;
  std::map<std::string, std::vector<Line>> blocks_;
  std::vector<Line> lines_;
  std::optional<std::vector<Vec2>> polyline_;
  bool polylineClosed_ = false, polylineInBlock_ = false;
  std::set<std::string> skipped_;
};

}  // namespace

Shape2d ReadDxf(const std::string& path, const DxfOptions& options, const std::function<void(const std::string&)>& warn) {
  return Reader(path, options, warn).Read();
}

}  // namespace gestalt
