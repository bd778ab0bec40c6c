#include "kernel/procedural/lsystem_interpretation.h"

#include <cctype>
#include <cmath>
#include <limits>

#include "kernel/core/error.h"
#include "kernel/procedural/internal/lsystem_expr.h"

namespace gestalt {
namespace {

constexpr int kParams = 10;  // p0 ... p9

const std::vector<std::string>& ActionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (int i = 0; i < kParams; ++i) n.push_back(std::string(1, 'p') += static_cast<char>('0' + i));
    for (const char* s : {"step", "angle", "width", "depth"}) n.push_back(s);
    return n;
  }();
  return names;
}

std::vector<double> ActionVars(const Turtle& t, const std::vector<double>& params) {
  std::vector<double> v(kParams, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < params.size() && i < kParams; ++i) v[i] = params[i];
  v.insert(v.end(), {t.Step(), t.AngleDeg(), t.Width(), static_cast<double>(t.Depth())});
  return v;
}

// p0 when the module has one, else `fallback`.
double FirstOr(const std::vector<double>& params, double fallback) { return params.empty() ? fallback : params[0]; }

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// "name(arg, arg)" commands separated by commas at depth 0.
std::vector<std::string> SplitTop(const std::string& s) {
  std::vector<std::string> parts(1);
  int depth = 0;
  for (char c : s) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      parts.emplace_back();
      continue;
    }
    parts.back() += c;
  }
  return parts;
}

}  // namespace

Interpretation Interpretation::Standard() {
  Interpretation in;
  const auto forward = [](Turtle& t, const std::vector<double>& p) { t.Forward(FirstOr(p, t.Step())); };
  in.Set('F', forward);
  in.Set('G', forward);
  in.Set('f', [](Turtle& t, const std::vector<double>& p) { t.Move(FirstOr(p, t.Step())); });
  in.Set('+', [](Turtle& t, const std::vector<double>& p) { t.Turn(FirstOr(p, t.AngleDeg())); });
  in.Set('-', [](Turtle& t, const std::vector<double>& p) { t.Turn(-FirstOr(p, t.AngleDeg())); });
  in.Set('&', [](Turtle& t, const std::vector<double>& p) { t.Pitch(FirstOr(p, t.AngleDeg())); });
  in.Set('^', [](Turtle& t, const std::vector<double>& p) { t.Pitch(-FirstOr(p, t.AngleDeg())); });
  in.Set('\\', [](Turtle& t, const std::vector<double>& p) { t.Roll(FirstOr(p, t.AngleDeg())); });
  in.Set('/', [](Turtle& t, const std::vector<double>& p) { t.Roll(-FirstOr(p, t.AngleDeg())); });
  in.Set('|', [](Turtle& t, const std::vector<double>&) { t.TurnAround(); });
  in.Set('[', [](Turtle& t, const std::vector<double>&) { t.Push(); });
  in.Set(']', [](Turtle& t, const std::vector<double>&) { t.Pop(); });
  return in;
}

Interpretation Interpretation::ZK() {
  Interpretation in;
  in.Set('z', "forward");
  in.Set('(', "push, turn(angle)");
  in.Set('[', "push, turn(-angle)");
  in.Set(')', "pop");
  in.Set(']', "pop");
  in.Set('I', "instance(0)");
  in.Set('B', "instance(1)");
  return in;
}

void Interpretation::Set(char symbol, SymbolAction action) { actions_[static_cast<unsigned char>(symbol)] = std::move(action); }

void Interpretation::Set(char symbol, const std::string& commands) {
  const std::string where = "Interpretation: symbol '" + std::string(1, symbol) + "'";
  struct Command {
    std::string name;
    std::vector<internal::ExprPtr> args;
  };
  std::vector<Command> list;
  for (const std::string& part : SplitTop(commands)) {
    const std::string text = Trim(part);
    Command c;
    const std::size_t open = text.find('(');
    c.name = Trim(text.substr(0, open));
    if (open != std::string::npos) {
      if (text.back() != ')') throw InvalidInput(where + ": '" + text + "' lacks its ')'");
      const std::string inner = text.substr(open + 1, text.size() - open - 2);
      if (!Trim(inner).empty())
        for (const std::string& a : SplitTop(inner)) c.args.push_back(internal::ParseExpr(a, ActionNames(), where));
    }
    static const char* kKnown[] = {"forward", "move", "turn", "pitch", "roll", "turnaround", "push", "pop", "width", "instance"};
    bool known = false;
    for (const char* k : kKnown) known = known || c.name == k;
    if (!known) throw InvalidInput(where + ": unknown command '" + c.name + "' (forward, move, turn, pitch, roll, turnaround, push, pop, width, instance)");
    const std::size_t maxArgs = c.name == "instance" ? 2 : (c.name == "turnaround" || c.name == "push" || c.name == "pop") ? 0 : 1;
    if (c.args.size() > maxArgs) throw InvalidInput(where + ": '" + c.name + "' takes at most " + std::to_string(maxArgs) + " argument(s)");
    if (c.name == "instance" && c.args.empty()) throw InvalidInput(where + ": 'instance' needs the geometry index");
    list.push_back(std::move(c));
  }
  Set(symbol, [list, where](Turtle& t, const std::vector<double>& params) {
    for (const Command& c : list) {
      const std::vector<double> vars = ActionVars(t, params);
      const auto arg = [&](std::size_t i, double fallback) {
        return i < c.args.size() ? c.args[i]->Eval(vars) : FirstOr(params, fallback);
      };
      if (c.name == "forward") t.Forward(arg(0, t.Step()));
      else if (c.name == "move") t.Move(arg(0, t.Step()));
      else if (c.name == "turn") t.Turn(arg(0, t.AngleDeg()));
      else if (c.name == "pitch") t.Pitch(arg(0, t.AngleDeg()));
      else if (c.name == "roll") t.Roll(arg(0, t.AngleDeg()));
      else if (c.name == "turnaround") t.TurnAround();
      else if (c.name == "push") t.Push();
      else if (c.name == "pop") t.Pop();
      else if (c.name == "width") t.SetWidth(arg(0, t.Width()));
      else {
        const double g = c.args[0]->Eval(vars);
        if (!(g >= 0.0 && g < 4294967296.0) || g != std::floor(g)) throw InvalidInput(where + ": instance needs a whole index >= 0");
        t.Instance(static_cast<std::uint32_t>(g), c.args.size() > 1 ? c.args[1]->Eval(vars) : 1.0);
      }
    }
  });
}

TurtleDrawing Interpret(const ModuleWord& word, const Interpretation& interpretation, const TurtleOptions& options) {
  Turtle t(options);
  for (const Module& m : word) {
    const SymbolAction& action = interpretation.Find(m.symbol);
    if (action) action(t, m.params);
  }
  TurtleDrawing out;
  out.path = t.TakePath();
  out.instances = t.Instances();
  return out;
}

Mesh InstanceMesh(const std::vector<TurtleInstance>& instances, const std::vector<Mesh>& geometries) {
  Mesh out;
  for (const TurtleInstance& in : instances) {
    if (in.geometry >= geometries.size()) {
      throw InvalidInput("InstanceMesh: instance of geometry " + std::to_string(in.geometry) + ", but only " +
                         std::to_string(geometries.size()) + " given");
    }
    const Mesh& g = geometries[in.geometry];
    g.CheckIndices("InstanceMesh");
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    for (const Vec3& p : g.positions) {
      out.positions.push_back(in.position + in.scale * (p.x() * in.heading + p.y() * in.left + p.z() * in.up));
    }
    for (const auto& t : g.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    out.faceIds.insert(out.faceIds.end(), g.triangles.size(), in.geometry);
  }
  return out;
}

}  // namespace gestalt
