// Bindings of kernel/procedural/parametric_lsystem.h and lsystem_interpretation.h: parametric,
// conditional and context-sensitive L-systems, and interpretation by a table of actions or a
// Python callable per symbol.
#include <functional>
#include <map>
#include <variant>

#include "kernel/core/error.h"
#include "kernel/procedural/lsystem_interpretation.h"
#include "kernel/procedural/parametric_lsystem.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

using RuleArg = std::variant<std::string, std::pair<std::string, double>>;
using ActionArg = std::variant<std::string, py::function>;

char Symbol(const std::string& s) {
  if (s.size() != 1) throw InvalidInput("interpret: an action's symbol must be one character, not '" + s + "'");
  return s[0];
}

void BindParametric(py::module_& m) {
  py::class_<ParametricLSystem>(m, "ParametricLSystem",
      "A parametric, conditional and context-sensitive L-system (lecture 8.3.2; ABOP 1.8, 1.10).\n"
      "Rules are 'left < A(x, y) > right : condition -> successor', e.g. 'A(x): x > 1 -> F(x)[+A(x/2)]'\n"
      "or 'b < a -> b'; a rule given as (text, weight) is chosen with that weight among the rules that\n"
      "match the same module (by a hash of the seed and the module's path). Context skips the symbols\n"
      "of `ignore` and whole branches; paren_branches=True reads ( ) as branch symbols (the lecture's\n"
      "zK grammar, no parameters). InvalidInput names the rule and the column of an error.")
      .def(py::init([](const std::string& axiom, const std::vector<RuleArg>& rules, const std::string& ignore,
                       bool parenBranches, std::uint64_t seed) {
             std::vector<ParametricRule> r;
             for (const RuleArg& a : rules) {
               if (const auto* s = std::get_if<std::string>(&a)) r.push_back({*s, 1.0});
               else r.push_back({std::get<1>(a).first, std::get<1>(a).second});
             }
             return ParametricLSystem(axiom, r, {ignore, parenBranches, seed});
           }),
           py::arg("axiom"), py::arg("rules"), py::kw_only(), py::arg("ignore") = "", py::arg("paren_branches") = false,
           py::arg("seed") = 0, "From the axiom (a word such as 'B(2)A(4,4)') and the rules.")
      .def_property_readonly("rule_count", &ParametricLSystem::RuleCount, "The number of rules.")
      .def(
          "derive", [](const ParametricLSystem& s, int n, std::size_t maxLength) { return ToString(s.Derive(n, maxLength)); },
          py::arg("iterations"), py::arg("max_length") = kDefaultMaxLSystemLength,
          "The word after `iterations` generations as text ('F(4)[+A(2)]'; parameters in the shortest\n"
          "form that reads back exactly).")
      .def(
          "derive_modules",
          [](const ParametricLSystem& s, int n, std::size_t maxLength) {
            std::vector<std::pair<std::string, std::vector<double>>> out;
            for (const Module& mod : s.Derive(n, maxLength)) out.push_back({std::string(1, mod.symbol), mod.params});
            return out;
          },
          py::arg("iterations"), py::arg("max_length") = kDefaultMaxLSystemLength,
          "The word as a list of (symbol, parameters).");
}

void BindTurtleState(py::module_& m) {
  py::class_<Turtle>(m, "Turtle",
      "The turtle an interpretation drives (given to a Python action as its first argument). Angles in\n"
      "degrees; turn is about up (+ toward left), pitch about left (+ toward -up), roll about the heading.")
      .def("forward", &Turtle::Forward, py::arg("length"), "Draws a segment of `length` (> 0).")
      .def("move", &Turtle::Move, py::arg("length"), "Moves without drawing.")
      .def("turn", &Turtle::Turn, py::arg("degrees"), "Turns about up.")
      .def("pitch", &Turtle::Pitch, py::arg("degrees"), "Pitches about left.")
      .def("roll", &Turtle::Roll, py::arg("degrees"), "Rolls about the heading.")
      .def("turn_around", &Turtle::TurnAround, "Turns by 180 degrees about up.")
      .def("push", &Turtle::Push, "Saves the state (step and width scale by step_scale, width_scale).")
      .def("pop", &Turtle::Pop, "Restores the last saved state (InvalidInput when none).")
      .def("set_width", &Turtle::SetWidth, py::arg("width"), "Sets the branch diameter (> 0).")
      .def("instance", &Turtle::Instance, py::arg("geometry"), py::arg("scale") = 1.0,
           "Places geometry number `geometry` here (x = heading, y = left, z = up, scaled).")
      .def_property_readonly("position", [](const Turtle& t) { return ToNumpy(t.Position()); }, "Position.")
      .def_property_readonly("heading", [](const Turtle& t) { return ToNumpy(t.Heading()); }, "Heading H.")
      .def_property_readonly("left", [](const Turtle& t) { return ToNumpy(t.Left()); }, "Left L.")
      .def_property_readonly("up", [](const Turtle& t) { return ToNumpy(t.Up()); }, "Up U.")
      .def_property_readonly("step", &Turtle::Step, "The current step.")
      .def_property_readonly("width", &Turtle::Width, "The current width.")
      .def_property_readonly("angle", &Turtle::AngleDeg, "The default angle, degrees.")
      .def_property_readonly("depth", &Turtle::Depth, "Saved states on the stack.")
      .def("__repr__", [](const Turtle& t) { return "Turtle(depth=" + std::to_string(t.Depth()) + ")"; });

  py::class_<TurtleDrawing>(m, "TurtleDrawing", "What an interpretation drew: a TurtlePath and placed instances.")
      .def_readonly("path", &TurtleDrawing::path, "The segments and polylines (a TurtlePath; tubes via turtle_tubes).")
      .def_property_readonly("instance_count", [](const TurtleDrawing& d) { return d.instances.size(); },
                             "The number of placed instances.")
      .def(
          "instance_mesh",
          [](const TurtleDrawing& d, const std::vector<Mesh>& geometries) {
            for (const Mesh& g : geometries) Checked(g, "instance_mesh");
            return InstanceMesh(d.instances, geometries);
          },
          py::arg("geometries"),
          "Every instance's geometry placed in its turtle frame, one Mesh (face_ids: geometry indices).")
      .def("__repr__", [](const TurtleDrawing& d) {
        return "TurtleDrawing(segments=" + std::to_string(d.path.segments.size()) +
               ", instances=" + std::to_string(d.instances.size()) + ")";
      });

  m.def(
      "interpret",
      [](const std::string& word, const std::map<std::string, ActionArg>& actions, const std::string& base,
         bool parenBranches, double angle, double step, double width, double stepScale, double widthScale,
         const Vec3Arg& start, const Vec3Arg& heading, const Vec3Arg& up) {
        Interpretation in;
        if (base == "standard") in = Interpretation::Standard();
        else if (base == "zk") in = Interpretation::ZK();
        else if (base != "none") throw InvalidInput("interpret: base must be 'standard', 'zk' or 'none', not '" + base + "'");
        for (const auto& [symbol, action] : actions) {
          if (const auto* text = std::get_if<std::string>(&action)) {
            in.Set(Symbol(symbol), *text);
          } else {
            py::function f = std::get<py::function>(action);
            in.Set(Symbol(symbol), [f](Turtle& t, const std::vector<double>& params) {
              py::tuple args(params.size() + 1);
              args[0] = py::cast(&t, py::return_value_policy::reference);
              for (std::size_t i = 0; i < params.size(); ++i) args[i + 1] = py::float_(params[i]);
              f(*args);
            });
          }
        }
        const ModuleWord w = ParseModuleWord(word, parenBranches || base == "zk", "interpret: word");
        return Interpret(w, in, {angle, step, width, stepScale, widthScale, start, heading, up});
      },
      py::arg("word"), py::arg("actions") = std::map<std::string, ActionArg>{}, py::kw_only(),
      py::arg("base") = "standard", py::arg("paren_branches") = false, py::arg("angle") = 90.0, py::arg("step") = 1.0,
      py::arg("width") = 0.1, py::arg("step_scale") = 1.0, py::arg("width_scale") = 1.0,
      py::arg("start") = Vec3Arg{Vec3::Zero()}, py::arg("heading") = Vec3Arg{Vec3::UnitX()},
      py::arg("up") = Vec3Arg{Vec3::UnitZ()},
      "Interprets a word (parametric text such as 'F(2)+(30)A(1,2)') symbol by symbol (a TurtleDrawing).\n"
      "base: 'standard' (the turtle commands F G f + - & ^ \\ / | [ ], a module's first parameter\n"
      "replacing step or angle), 'zk' (the lecture's zK grammar: z forward, ( left branch, [ right\n"
      "branch, ) ] end, I leaf = instance 0, B blossom = instance 1; implies paren_branches) or 'none'.\n"
      "actions: symbol -> commands text ('forward(p0*2), turn(-angle)': forward move turn pitch roll\n"
      "turnaround push pop width instance, arguments expressions of p0..p9, step, angle, width, depth)\n"
      "or a callable f(turtle, *params) that drives the Turtle; they replace the base's.");
}

}  // namespace

void BindGrammars(py::module_& m) {
  BindParametric(m);
  BindTurtleState(m);
}

}  // namespace gestalt::python
