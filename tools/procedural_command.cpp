// gestalt terrain / gestalt lsystem: procedural models written as mesh files.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "io/mesh_io.h"
#include "kernel/procedural/lsystem.h"
#include "kernel/procedural/lsystem_interpretation.h"
#include "kernel/procedural/parametric_lsystem.h"
#include "kernel/procedural/terrain.h"
#include "kernel/procedural/turtle.h"
#include "tools/commands.h"

namespace gestalt::tools {
namespace {

constexpr const char* kTerrainHelp =
    "usage: gestalt terrain -o OUT [--size S] [--tolerance T] [--seed N] [--roughness H] [--amplitude A] [--solid]\n"
    "Fractal terrain (midpoint displacement) over the square [0, S]^2 (default S 100), level-0 cell S / 2,\n"
    "at the level the chordal tolerance T needs (default S / 200); heights within A (default S / 10) at\n"
    "level 0, displacements A 2^(-H level) (default H 0.8); N the seed (default 0). --solid closes it\n"
    "into a block with a flat bottom. Prints the level, triangle count and the proven bound.\n";

constexpr const char* kLSystemHelp =
    "usage: gestalt lsystem -o OUT --axiom W --rule X=W [--rule ...] [-n N] [--seed S] [--angle D]\n"
    "                       [--step L] [--width D] [--step-scale F] [--width-scale F] [--tolerance T] [--print]\n"
    "                       [--zk] [--ignore S] [--action X=COMMANDS ...]\n"
    "Derives the L-system N generations (default 4; a symbol with several --rule is stochastic, equal\n"
    "weights, chosen by a hash of the seed and its path), interprets it with the 3D turtle (F G f + - & ^\n"
    "\\ / | [ ], heading +z, angle D degrees, default 25) and writes its tubes (roundness tolerance T,\n"
    "default 1e-3) to OUT. --print writes the derived word to stdout instead of the summary.\n"
    "A rule with '->' is parametric, conditional or context-sensitive: 'left < A(x) > right : cond ->\n"
    "successor', e.g. --rule 'A(x): x > 1 -> F(x)[+A(x/2)]' (then every rule must use '->'); --ignore S\n"
    "lists symbols the context skips. --zk reads ( ) as branches and interprets the lecture's zK grammar\n"
    "(z segment, ( left branch, [ right branch). --action X=COMMANDS sets what X does (forward(len),\n"
    "move, turn(deg), pitch, roll, turnaround, push, pop, width(w); arguments of p0..p9, step, angle).\n";

std::uint64_t Seed(const Parsed& p) {
  if (!p.Has("--seed")) return 0;
  const std::string text = p.Value("--seed");
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || text[0] == '-') throw UsageError("--seed needs a whole number, got '" + text + "'");
  return v;
}

std::string Output(const Parsed& p) {
  if (!p.Has("-o")) throw UsageError("expected -o OUT (a mesh file)");
  if (!p.positional.empty()) throw UsageError("unexpected argument '" + p.positional.front() + "'");
  return p.Value("-o");
}

}  // namespace

int Terrain(const Args& args) {
  if (WantsHelp(args, kTerrainHelp)) return 0;
  const Parsed p = Parse(args, {"--solid"}, {"-o", "--size", "--tolerance", "--seed", "--roughness", "--amplitude"});
  const std::string out = Output(p);
  const double size = p.Number("--size", 100.0);
  if (!(size > 0.0)) throw UsageError("--size needs a positive number");
  TerrainOptions o;
  o.cellSize = size / 2;
  o.amplitude = p.Number("--amplitude", size / 10);
  o.roughness = p.Number("--roughness", 0.8);
  o.seed = Seed(p);
  const FractalTerrain terrain(o);
  TerrainMeshOptions meshOptions;
  meshOptions.solid = p.Has("--solid");
  const TerrainTessellated t =
      terrain.Tessellate({{0.0, 0.0}, {size, size}}, Tolerance::Chordal(p.Number("--tolerance", size / 200)), meshOptions);
  WriteMesh(t.mesh, out, {.force = p.Has("--force")});
  std::printf("terrain: level %d, triangles %zu, bound %.6g\n", t.level, t.mesh.TriangleCount(), t.chordalError);
  return 0;
}

int LSystemCommand(const Args& args) {
  if (WantsHelp(args, kLSystemHelp)) return 0;
  const Parsed p = Parse(args, {"--print", "--zk"}, {"-o", "--axiom", "--rule", "-n", "--seed", "--angle", "--step", "--width",
                                            "--step-scale", "--width-scale", "--tolerance", "--ignore", "--action"});
  const bool print = p.Has("--print");
  const std::string out = print && !p.Has("-o") ? std::string() : Output(p);
  if (!p.Has("--axiom")) throw UsageError("expected --axiom W");
  bool parametric = p.Has("--zk") || p.Has("--ignore") || p.Has("--action");
  for (const auto& [flag, value] : p.flags) parametric = parametric || (flag == "--rule" && value.find("->") != std::string::npos);
  std::vector<Production> rules;
  std::vector<ParametricRule> parametricRules;
  for (const auto& [flag, value] : p.flags) {
    if (flag != "--rule") continue;
    if (parametric) {
      if (value.find("->") == std::string::npos) throw UsageError("--rule needs 'PREDECESSOR -> SUCCESSOR' here, got '" + value + "'");
      parametricRules.push_back({value, 1.0});
      continue;
    }
    if (value.size() < 2 || value[1] != '=') throw UsageError("--rule needs X=SUCCESSOR, got '" + value + "'");
    rules.push_back({value[0], value.substr(2), 1.0});
  }
  const double n = p.Number("-n", 4);
  if (n != static_cast<int>(n)) throw UsageError("-n needs a whole number");
  const bool zk = p.Has("--zk");
  ModuleWord modules;
  std::string word;
  if (parametric) {
    const ParametricLSystem system(p.Value("--axiom"), parametricRules,
                                   {p.Has("--ignore") ? p.Value("--ignore") : std::string(), zk, Seed(p)});
    modules = system.Derive(static_cast<int>(n));
    word = ToString(modules);
  } else {
    word = LSystem(p.Value("--axiom"), rules, Seed(p)).Derive(static_cast<int>(n));
  }
  if (print) {
    std::printf("%s\n", word.c_str());
    if (out.empty()) return 0;
  }
  TurtleOptions t;
  t.angleDeg = p.Number("--angle", 25.0);
  t.step = p.Number("--step", 1.0);
  t.width = p.Number("--width", 0.1);
  t.stepScale = p.Number("--step-scale", 1.0);
  t.widthScale = p.Number("--width-scale", 1.0);
  t.heading = Vec3::UnitZ();
  t.up = Vec3::UnitX();
  TurtlePath path;
  if (parametric) {
    Interpretation in = zk ? Interpretation::ZK() : Interpretation::Standard();
    for (const auto& [flag, value] : p.flags) {
      if (flag != "--action") continue;
      if (value.size() < 2 || value[1] != '=') throw UsageError("--action needs X=COMMANDS, got '" + value + "'");
      in.Set(value[0], value.substr(2));
    }
    path = Interpret(modules, in, t).path;
  } else {
    path = InterpretTurtle(word, t);
  }
  const Tessellated tubes = TurtleTubes(path, Tolerance::Chordal(p.Number("--tolerance", 1e-3)));
  WriteMesh(tubes.mesh, out, {.force = p.Has("--force")});
  if (!print) {
    std::printf("lsystem: %zu symbols, segments %zu, triangles %zu, roundness bound %.6g\n",
                parametric ? modules.size() : word.size(),
                path.segments.size(), tubes.mesh.TriangleCount(), tubes.chordalError);
  }
  return 0;
}

}  // namespace gestalt::tools
