// Procedural models: fractal terrain triangles and time against the tolerance, with the proven
// bound and the deviation measured exactly against a finer level; L-system derivation, turtle
// and tube speed. Prints tables (docs/BENCHMARKS.md quotes them).
//   bench_procedural
#include <chrono>
#include <cstdio>
#include <string>

#include "kernel/procedural/lsystem.h"
#include "kernel/procedural/lsystem_interpretation.h"
#include "kernel/procedural/parametric_lsystem.h"
#include "kernel/procedural/terrain.h"
#include "kernel/procedural/turtle.h"

namespace {

using Clock = std::chrono::steady_clock;

template <class F>
double BestMs(int runs, F&& f) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return best;
}

void Terrain() {
  gestalt::TerrainOptions o;
  o.cellSize = 10.0;
  o.amplitude = 2.0;
  o.roughness = 0.8;
  o.seed = 7;
  const gestalt::FractalTerrain terrain(o);
  const gestalt::TerrainRegion region{{0.0, 0.0}, {20.0, 20.0}};
  std::printf("terrain: cell 10, amplitude 2, H 0.8, region 20 x 20; measured = exact largest height difference "
              "to level + 4\n");
  std::printf("%-8s %5s %10s %10s %10s %10s %8s\n", "tol", "level", "triangles", "time ms", "bound", "measured",
              "ratio");
  for (double tol : {1.0, 0.3, 0.1, 0.03}) {
    gestalt::TerrainTessellated t;
    const double ms = BestMs(3, [&] { t = terrain.Tessellate(region, gestalt::Tolerance::Chordal(tol)); });
    const double measured = t.level + 4 <= 10 ? terrain.MeasureDeviation(t, t.level + 4) : -1.0;
    std::printf("%-8.0e %5d %10zu %10.2f %10.4e", tol, t.level, t.mesh.TriangleCount(), ms, t.chordalError);
    if (measured >= 0.0) std::printf(" %10.4e %8.3f", measured, measured / t.chordalError);
    std::printf("\n");
    std::fflush(stdout);
  }
}

void LSystems() {
  std::printf("\nL-systems: derivation, turtle and tubes (tube tolerance 1e-3, width 0.1)\n");
  std::printf("%-26s %4s %12s %10s %12s %10s %12s %10s\n", "system", "n", "symbols", "derive ms", "segments", "turtle ms",
              "triangles", "tubes ms");
  const gestalt::LSystem koch("F", {{'F', "F+F--F+F"}});
  const gestalt::LSystem tree("A", {{'A', "F[&A]/////[&A]///////[&A]", 2.0}, {'A', "F[&A]////////[&A]", 1.0},
                                    {'A', "FA", 0.5}}, 1);
  const gestalt::LSystem bush("F", {{'F', "F[&F][/&F][\\&F]F"}});
  struct Case {
    const char* name;
    const gestalt::LSystem* system;
    int n;
    bool tubes;
  };
  for (const Case& c : {Case{"Koch curve (60 deg)", &koch, 10, false}, Case{"stochastic tree", &tree, 12, true},
                        Case{"3D bush F->F[&F][/&F][\\&F]F", &bush, 6, true}}) {
    std::string word;
    const double derive = BestMs(3, [&] { word = c.system->Derive(c.n); });
    gestalt::TurtleOptions o;
    o.angleDeg = 30.0;
    gestalt::TurtlePath path;
    const double turtle = BestMs(3, [&] { path = gestalt::InterpretTurtle(word, o); });
    gestalt::Tessellated tubes;
    const double tube = c.tubes ? BestMs(3, [&] { tubes = gestalt::TurtleTubes(path, gestalt::Tolerance::Chordal(1e-3)); }) : 0.0;
    std::printf("%-26s %4d %12zu %10.2f %12zu %10.2f %12zu %10.2f\n", c.name, c.n, word.size(), derive,
                path.segments.size(), turtle, tubes.mesh.TriangleCount(), tube);
  }
}

}  // namespace

// Parametric rules: expressions evaluated per module, context walks, interpretation by table.
void Parametric() {
  std::printf("\nParametric and context-sensitive L-systems (derive, then the standard interpretation)\n");
  std::printf("%-40s %4s %10s %10s %10s %10s\n", "system", "n", "modules", "derive ms", "segments", "interp ms");
  struct Case {
    const char* name;
    std::string axiom;
    std::vector<gestalt::ParametricRule> rules;
    int n;
  };
  const Case cases[] = {
      {"A(l): l>0.01 -> F(l)[+A(.75l)][-A(.8l)]", "A(1)", {{"A(l): l > 0.01 -> F(l)[+(40)A(l*0.75)][-(30)A(l*0.8)]"}}, 18},
      {"signal b < a -> b on 1M modules", "b" + std::string(999999, 'a'), {{"b < a -> b"}, {"b -> a"}}, 10},
  };
  for (const Case& c : cases) {
    const gestalt::ParametricLSystem s(c.axiom, c.rules);
    gestalt::ModuleWord w;
    const double derive = BestMs(3, [&] { w = s.Derive(c.n); });
    gestalt::TurtleDrawing d;
    const double interp = BestMs(3, [&] { d = gestalt::Interpret(w, gestalt::Interpretation::Standard()); });
    std::printf("%-40s %4d %10zu %10.2f %10zu %10.2f\n", c.name, c.n, w.size(), derive, d.path.segments.size(), interp);
  }
}

int main() {
  Terrain();
  LSystems();
  Parametric();
  return 0;
}
