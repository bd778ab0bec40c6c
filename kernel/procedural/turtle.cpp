// The 3D turtle and its tubes (conventions in turtle.h).
#include "kernel/procedural/turtle.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <string>

#include "kernel/core/error.h"
#include "kernel/mesh/internal/primitive_util.h"
#include "kernel/procedural/lsystem.h"

namespace gestalt {
namespace {

struct State {
  Vec3 pos, h, l, u;
  double step = 1.0, width = 1.0;
};

// (cos, sin) of an angle in degrees; exact at multiples of 90 degrees.
Vec2 CosSinDeg(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0.0) r += 360.0;
  if (std::fmod(r, 90.0) == 0.0) {
    static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0}, kSin[4] = {0.0, 1.0, 0.0, -1.0};
    const int q = static_cast<int>(r / 90.0) % 4;
    return {kCos[q], kSin[q]};
  }
  const double t = r * std::numbers::pi / 180.0;
  return {std::cos(t), std::sin(t)};
}

// Rotates the pair (a, b) by (c, s): a toward b, a' = c a + s b, b' = c b - s a.
void Rotate(Vec3& a, Vec3& b, const Vec2& cs) {
  const Vec3 na = cs.x() * a + cs.y() * b;
  b = cs.x() * b - cs.y() * a;
  a = na;
}

// The explicit argument of the command at word[i], as in F(2.5) or +(30): read when a '(' follows
// a command that takes one; i is moved to the ')'. Throws InvalidInput naming the position of
// an unclosed '(' or of an argument that is not a finite number.
std::optional<double> Argument(std::string_view word, std::size_t& i) {
  static constexpr std::string_view kTakesArgument = "FGf+-&^\\/";
  if (i + 1 >= word.size() || word[i + 1] != '(' || kTakesArgument.find(word[i]) == std::string_view::npos) return {};
  const std::size_t close = word.find(')', i + 2);
  if (close == std::string_view::npos) {
    throw InvalidInput("InterpretTurtle: '(' at position " + std::to_string(i + 1) + " is never closed");
  }
  const std::string text(word.substr(i + 2, close - i - 2));
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw InvalidInput("InterpretTurtle: the argument '" + text + "' at position " + std::to_string(i + 2) +
                       " is not a finite number");
  }
  if (word[i] == 'F' || word[i] == 'G' || word[i] == 'f') {
    if (!(v > 0.0)) throw InvalidInput("InterpretTurtle: the step at position " + std::to_string(i + 2) + " must be positive");
  }
  i = close;
  return v;
}

void CheckOptions(const TurtleOptions& o) {
  const char* where = "InterpretTurtle";
  if (!std::isfinite(o.angleDeg)) throw InvalidInput("InterpretTurtle: angleDeg must be finite");
  internal::CheckPositive(o.step, "step", where);
  internal::CheckPositive(o.width, "width", where);
  internal::CheckPositive(o.stepScale, "stepScale", where);
  internal::CheckPositive(o.widthScale, "widthScale", where);
  if (!o.start.allFinite()) throw InvalidInput("InterpretTurtle: start must be finite");
  if (!o.heading.allFinite() || !o.up.allFinite() || o.heading.norm() == 0.0 ||
      o.heading.cross(o.up).norm() <= 1e-12 * o.heading.norm() * o.up.norm()) {
    throw InvalidInput("InterpretTurtle: heading and up must be finite, non-zero and not parallel");
  }
}

}  // namespace

TurtlePath InterpretTurtle(std::string_view word, const TurtleOptions& options) {
  CheckOptions(options);
  CheckBrackets(std::string(word), "InterpretTurtle: word");
  State s;
  s.pos = options.start;
  s.h = options.heading.normalized();
  s.u = (options.up - options.up.dot(s.h) * s.h).normalized();
  s.l = s.u.cross(s.h);  // H x L = U
  s.step = options.step;
  s.width = options.width;
  const Vec2 cs = CosSinDeg(options.angleDeg), turnAround(-1.0, 0.0);
  std::vector<State> stack;
  TurtlePath out;
  out.segments.reserve(static_cast<std::size_t>(std::count(word.begin(), word.end(), 'F') + std::count(word.begin(), word.end(), 'G')));
  std::vector<Vec3> run;
  const auto flush = [&] {
    if (run.size() >= 2) out.polylines.push_back(std::move(run));
    run.clear();
  };
  for (std::size_t i = 0; i < word.size(); ++i) {
    const char c = word[i];
    const std::optional<double> arg = Argument(word, i);
    const double step = arg ? *arg : s.step;
    const Vec2 turn = arg ? CosSinDeg(*arg) : cs, turnNeg(turn.x(), -turn.y());
    switch (c) {
      case 'F':
      case 'G': {
        const Vec3 end = s.pos + step * s.h;
        out.segments.push_back({s.pos, end, s.l, s.u, s.width, static_cast<int>(stack.size())});
        if (run.empty()) run.push_back(s.pos);
        run.push_back(end);
        s.pos = end;
        break;
      }
      case 'f':
        flush();
        s.pos += step * s.h;
        break;
      case '+': Rotate(s.h, s.l, turn); break;     // about U
      case '-': Rotate(s.h, s.l, turnNeg); break;
      case '|': Rotate(s.h, s.l, turnAround); break;
      case '&': Rotate(s.u, s.h, turn); break;     // about L: H toward -U
      case '^': Rotate(s.u, s.h, turnNeg); break;
      case '\\': Rotate(s.l, s.u, turn); break;    // about H: L toward U
      case '/': Rotate(s.l, s.u, turnNeg); break;
      case '[':
        flush();
        stack.push_back(s);
        s.step *= options.stepScale;
        s.width *= options.widthScale;
        break;
      case ']':
        flush();
        s = stack.back();  // CheckBrackets: never empty here
        stack.pop_back();
        break;
      default: break;  // a non-terminal: no command
    }
  }
  flush();
  return out;
}

Tessellated TurtleTubes(const TurtlePath& path, const Tolerance& tol) {
  const char* where = "TurtleTubes";
  CheckTolerance(tol, where);
  const int angleSides = internal::AngleSegments(tol.angle, where);
  std::vector<int> sides(path.segments.size());
  double triangles = 0.0;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const double r = 0.5 * path.segments[i].width;
    internal::CheckPositive(r, "segment width", where);
    sides[i] = std::max(internal::CircleSegments(r, tol.chordal, where), angleSides);
    triangles += 4.0 * sides[i] - 4.0;
  }
  internal::CheckTriangleCount(triangles, where);
  Tessellated out;
  Mesh& m = out.mesh;
  m.triangles.reserve(static_cast<std::size_t>(triangles));
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const TurtleSegment& seg = path.segments[i];
    const int n = sides[i];
    const double r = 0.5 * seg.width;
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (const Vec3& centre : {seg.start, seg.end}) {
      for (int k = 0; k < n; ++k) {
        const Vec2 cs = internal::UnitCircle(k, n);
        m.positions.push_back(centre + r * (cs.x() * seg.left + cs.y() * seg.up));
      }
    }
    const auto s = [&](int k) { return base + static_cast<std::uint32_t>(k % n); };
    const auto e = [&](int k) { return base + static_cast<std::uint32_t>(n + k % n); };
    for (int k = 0; k < n; ++k) {
      m.triangles.push_back({s(k), s(k + 1), e(k + 1)});
      m.triangles.push_back({s(k), e(k + 1), e(k)});
      m.faceIds.insert(m.faceIds.end(), {0, 0});
    }
    for (int k = 1; k + 1 < n; ++k) {
      m.triangles.push_back({s(0), s(k + 1), s(k)});
      m.triangles.push_back({e(0), e(k), e(k + 1)});
      m.faceIds.insert(m.faceIds.end(), {1, 1});
    }
    out.chordalError = std::max(out.chordalError, internal::CircleSag(r, n));
    out.angleError = std::max(out.angleError, 2.0 * std::numbers::pi / n);
  }
  return out;
}

}  // namespace gestalt
