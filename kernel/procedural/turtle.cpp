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

void CheckFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw InvalidInput(std::string("Turtle: ") + what + " must be finite");
}

}  // namespace

Turtle::Turtle(const TurtleOptions& options) : options_(options) {
  CheckOptions(options);
  s_.pos = options.start;
  s_.h = options.heading.normalized();
  s_.u = (options.up - options.up.dot(s_.h) * s_.h).normalized();
  s_.l = s_.u.cross(s_.h);  // H x L = U
  s_.step = options.step;
  s_.width = options.width;
}

void Turtle::Forward(double length) {
  if (!(length > 0.0) || !std::isfinite(length)) throw InvalidInput("Turtle: a forward step must be positive and finite");
  const Vec3 end = s_.pos + length * s_.h;
  path_.segments.push_back({s_.pos, end, s_.l, s_.u, s_.width, Depth()});
  if (run_.empty()) run_.push_back(s_.pos);
  run_.push_back(end);
  s_.pos = end;
}

void Turtle::Move(double length) {
  CheckFinite(length, "a move");
  Flush();
  s_.pos += length * s_.h;
}

void Turtle::Turn(double degrees) {
  CheckFinite(degrees, "an angle");
  Rotate(s_.h, s_.l, CosSinDeg(degrees));
}
void Turtle::Pitch(double degrees) {
  CheckFinite(degrees, "an angle");
  Rotate(s_.u, s_.h, CosSinDeg(degrees));
}
void Turtle::Roll(double degrees) {
  CheckFinite(degrees, "an angle");
  Rotate(s_.l, s_.u, CosSinDeg(degrees));
}
void Turtle::TurnAround() { Rotate(s_.h, s_.l, Vec2(-1.0, 0.0)); }

void Turtle::Push() {
  Flush();
  stack_.push_back(s_);
  s_.step *= options_.stepScale;
  s_.width *= options_.widthScale;
}

void Turtle::Pop() {
  if (stack_.empty()) throw InvalidInput("Turtle: pop without a saved state");
  Flush();
  s_ = stack_.back();
  stack_.pop_back();
}

void Turtle::SetWidth(double width) {
  if (!(width > 0.0) || !std::isfinite(width)) throw InvalidInput("Turtle: a width must be positive and finite");
  s_.width = width;
}

void Turtle::Instance(std::uint32_t geometry, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw InvalidInput("Turtle: an instance scale must be positive and finite");
  instances_.push_back({geometry, s_.pos, s_.h, s_.l, s_.u, scale});
}

void Turtle::Flush() {
  if (run_.size() >= 2) path_.polylines.push_back(std::move(run_));
  run_.clear();
}

TurtlePath Turtle::TakePath() {
  Flush();
  TurtlePath out = std::move(path_);
  path_ = {};
  return out;
}

TurtlePath InterpretTurtle(std::string_view word, const TurtleOptions& options) {
  CheckOptions(options);
  CheckBrackets(std::string(word), "InterpretTurtle: word");
  Turtle t(options);
  for (std::size_t i = 0; i < word.size(); ++i) {
    const char c = word[i];
    const std::optional<double> arg = Argument(word, i);
    const double angle = arg ? *arg : options.angleDeg;
    switch (c) {
      case 'F':
      case 'G': t.Forward(arg ? *arg : t.Step()); break;
      case 'f': t.Move(arg ? *arg : t.Step()); break;
      case '+': t.Turn(angle); break;
      case '-': t.Turn(-angle); break;
      case '|': t.TurnAround(); break;
      case '&': t.Pitch(angle); break;
      case '^': t.Pitch(-angle); break;
      case '\\': t.Roll(angle); break;
      case '/': t.Roll(-angle); break;
      case '[': t.Push(); break;
      case ']': t.Pop(); break;
      default: break;  // a non-terminal: no command
    }
  }
  return t.TakePath();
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
