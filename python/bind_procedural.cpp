// Bindings of kernel/procedural: fractal terrain, L-systems and the 3D turtle.
#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>

#include "kernel/core/error.h"
#include "kernel/procedural/lsystem.h"
#include "kernel/procedural/terrain.h"
#include "kernel/procedural/turtle.h"
#include "python/common.h"
#include "python/curve_arrays.h"

namespace gestalt::python {
namespace {

Vec2 ToVec2(const std::pair<double, double>& p) { return {p.first, p.second}; }

TerrainMeshOptions MeshOptions(bool solid, std::optional<double> base) {
  TerrainMeshOptions o;
  o.solid = solid;
  if (base) o.base = *base;
  return o;
}

char Symbol(const std::string& s) {
  if (s.size() != 1) throw InvalidInput("LSystem: a rule's symbol must be one character, not '" + s + "'");
  return s[0];
}

using Successors = std::variant<std::string, std::vector<std::pair<std::string, double>>>;

std::vector<Production> ToProductions(const std::map<std::string, Successors>& rules) {
  std::vector<Production> out;
  for (const auto& [symbol, successors] : rules) {
    if (const auto* s = std::get_if<std::string>(&successors)) {
      out.push_back({Symbol(symbol), *s, 1.0});
    } else {
      for (const auto& [succ, weight] : std::get<1>(successors)) out.push_back({Symbol(symbol), succ, weight});
    }
  }
  return out;
}

void BindTerrain(py::module_& m) {
  py::class_<TerrainTessellated>(m, "TerrainTessellated",
      "A tessellated terrain region: the mesh, the proven bound and the lattice range it covers.")
      .def_readonly("mesh", &TerrainTessellated::mesh,
                    "The mesh; face_ids 0 terrain surface, 1 walls, 2 bottom (a view: it keeps this object alive).")
      .def_readonly("chordal_error", &TerrainTessellated::chordalError,
                    "Proven bound of the distance to the limit terrain (and to every finer level).")
      .def_readonly("angle_error", &TerrainTessellated::angleError,
                    "Measured largest angle (radians) between neighbouring surface facets.")
      .def_readonly("level", &TerrainTessellated::level, "The lattice level used.")
      .def_readonly("i0", &TerrainTessellated::i0, "First lattice column covered.")
      .def_readonly("j0", &TerrainTessellated::j0, "First lattice row covered.")
      .def_readonly("cells_x", &TerrainTessellated::cellsX, "Lattice cells covered along x.")
      .def_readonly("cells_y", &TerrainTessellated::cellsY, "Lattice cells covered along y.")
      .def("__repr__", [](const TerrainTessellated& t) {
        return "TerrainTessellated(level=" + std::to_string(t.level) + ", triangles=" +
               std::to_string(t.mesh.TriangleCount()) + ", chordal_error=" + Repr(t.chordalError) + ")";
      });

  py::class_<FractalTerrain>(m, "FractalTerrain",
      "Fractal terrain by midpoint displacement (lecture 8.3.1): nested square lattices of spacing\n"
      "cell_size 2^-level; each new point is the midpoint of the edge it splits plus\n"
      "amplitude 2^(-roughness level) r, r in [-1, 1) a hash of (seed, lattice point, level). Any\n"
      "tile and any level regenerates bitwise; the level-k mesh is within\n"
      "amplitude 2^(-H (k+1)) / (1 - 2^-H) of every finer level (proven, see terrain.h).")
      .def(py::init([](double cellSize, double amplitude, double roughness, std::uint64_t seed,
                       std::pair<double, double> origin) {
             return FractalTerrain(TerrainOptions{ToVec2(origin), cellSize, amplitude, roughness, seed});
           }),
           py::kw_only(), py::arg("cell_size") = 1.0, py::arg("amplitude") = 1.0, py::arg("roughness") = 0.8,
           py::arg("seed") = 0, py::arg("origin") = std::pair<double, double>(0.0, 0.0),
           "A terrain; InvalidInput for a non-positive cell_size or roughness or a negative amplitude.")
      .def(
          "heights",
          [](const FractalTerrain& t, int level, std::int64_t i0, std::int64_t j0, int nx, int ny) {
            const HeightGrid g = t.Heights(level, i0, j0, nx, ny);
            py::array_t<double> a({static_cast<py::ssize_t>(ny), static_cast<py::ssize_t>(nx)});
            std::copy(g.heights.begin(), g.heights.end(), a.mutable_data());
            return a;
          },
          py::arg("level"), py::arg("i0"), py::arg("j0"), py::arg("nx"), py::arg("ny"),
          "Heights of the level's lattice points i0 <= i < i0 + nx, j0 <= j < j0 + ny as an (ny, nx) array\n"
          "(row j - j0, column i - i0); point (i, j) lies at origin + (i, j) cell_size 2^-level.")
      .def("displacement_bound", &FractalTerrain::DisplacementBound, py::arg("level"),
           "amplitude 2^(-roughness level): the largest displacement of a point new at that level.")
      .def("remaining_bound", &FractalTerrain::RemainingBound, py::arg("level"),
           "The sum of displacement_bound over all finer levels (a geometric series).")
      .def("height_bound", &FractalTerrain::HeightBound, "No height exceeds this in absolute value.")
      .def("base_default", &FractalTerrain::BaseDefault, "The default bottom height of a solid block.")
      .def("level_for", &FractalTerrain::LevelFor, py::arg("tolerance"),
           "The smallest level whose bound meets tolerance.chordal.")
      .def(
          "tessellate",
          [](const FractalTerrain& t, std::pair<double, double> lo, std::pair<double, double> hi, const Tolerance& tol,
             bool solid, std::optional<double> base) {
            return t.Tessellate({ToVec2(lo), ToVec2(hi)}, tol, MeshOptions(solid, base));
          },
          py::arg("lo"), py::arg("hi"), py::arg("tolerance") = Tolerance{}, py::kw_only(), py::arg("solid") = false,
          py::arg("base") = py::none(),
          "The terrain over the rectangle lo..hi (x, y) at the level the tolerance needs (a TerrainTessellated):\n"
          "the lattice cells meeting the rectangle, two triangles each. solid=True adds walls and a flat\n"
          "bottom at `base` (default base_default()): a closed block, e.g. for printing.")
      .def(
          "tessellate_level",
          [](const FractalTerrain& t, std::pair<double, double> lo, std::pair<double, double> hi, int level, bool solid,
             std::optional<double> base) {
            return t.TessellateLevel({ToVec2(lo), ToVec2(hi)}, level, MeshOptions(solid, base));
          },
          py::arg("lo"), py::arg("hi"), py::arg("level"), py::kw_only(), py::arg("solid") = false,
          py::arg("base") = py::none(), "As tessellate, at a given level.")
      .def("measure_deviation", &FractalTerrain::MeasureDeviation, py::arg("coarse"), py::arg("fine_level"),
           "The exact largest height difference between a TerrainTessellated of this terrain and the finer\n"
           "level fine_level over its lattice range (measured at every fine lattice point; both are linear\n"
           "on the fine triangles): what chordal_error bounds from above.");
}

void BindLSystem(py::module_& m) {
  py::class_<LSystem>(m, "LSystem",
      "An L-system (lecture 8.3.2): an axiom and rules rewritten in parallel. rules maps a symbol to a\n"
      "successor string, or to a list of (successor, weight) pairs: a stochastic rule, chosen by a hash of\n"
      "(seed, the symbol's path in the derivation), so the same seed gives the same word. An empty\n"
      "successor removes the symbol. Brackets must balance (InvalidInput names the rule and position).")
      .def(py::init([](const std::string& axiom, const std::map<std::string, Successors>& rules, std::uint64_t seed) {
             return LSystem(axiom, ToProductions(rules), seed);
           }),
           py::arg("axiom"), py::arg("rules"), py::arg("seed") = 0, "From the axiom, the rules and a seed.")
      .def_property_readonly("axiom", &LSystem::Axiom, "The start word.")
      .def_property_readonly("seed", &LSystem::Seed, "The seed of the stochastic choices.")
      .def_property_readonly("stochastic", &LSystem::Stochastic, "True when a symbol has several rules.")
      .def("derive", &LSystem::Derive, py::arg("iterations"), py::arg("max_length") = kDefaultMaxLSystemLength,
           "The word after `iterations` generations. A generation longer than max_length symbols raises\n"
           "InvalidInput before it is built (naming the generation).");
}

void BindTurtle(py::module_& m) {
  py::class_<TurtlePath>(m, "TurtlePath", "What the 3D turtle drew: polylines and segments with widths.")
      .def_property_readonly(
          "polylines",
          [](const TurtlePath& p) {
            py::list out;
            for (const auto& line : p.polylines) out.append(PointsToNumpy<3>(line));
            return out;
          },
          "Connected runs of segments, each an (n, 3) array (a run ends at f, [ or ]).")
      .def_property_readonly("segment_count", [](const TurtlePath& p) { return p.segments.size(); },
                             "The number of drawn segments (F and G).")
      .def_property_readonly(
          "starts",
          [](const TurtlePath& p) {
            std::vector<Vec3> v;
            for (const auto& s : p.segments) v.push_back(s.start);
            return PointsToNumpy<3>(v);
          },
          "Segment start points, (n, 3).")
      .def_property_readonly(
          "ends",
          [](const TurtlePath& p) {
            std::vector<Vec3> v;
            for (const auto& s : p.segments) v.push_back(s.end);
            return PointsToNumpy<3>(v);
          },
          "Segment end points, (n, 3).")
      .def_property_readonly(
          "widths",
          [](const TurtlePath& p) {
            std::vector<double> v;
            for (const auto& s : p.segments) v.push_back(s.width);
            return v;
          },
          "Segment widths (diameters).")
      .def_property_readonly(
          "depths",
          [](const TurtlePath& p) {
            std::vector<int> v;
            for (const auto& s : p.segments) v.push_back(s.depth);
            return v;
          },
          "Segment bracket depths.");

  m.def(
      "turtle",
      [](const std::string& word, double angle, double step, double width, double stepScale, double widthScale,
         const Vec3Arg& start, const Vec3Arg& heading, const Vec3Arg& up) {
        return InterpretTurtle(word, {angle, step, width, stepScale, widthScale, start, heading, up});
      },
      py::arg("word"), py::kw_only(), py::arg("angle") = 90.0, py::arg("step") = 1.0, py::arg("width") = 0.1,
      py::arg("step_scale") = 1.0, py::arg("width_scale") = 1.0, py::arg("start") = Vec3Arg{Vec3::Zero()},
      py::arg("heading") = Vec3Arg{Vec3::UnitX()}, py::arg("up") = Vec3Arg{Vec3::UnitZ()},
      "Interprets an L-system word with the 3D turtle (a TurtlePath): F G forward drawing, f forward,\n"
      "+ - turn about U, & ^ pitch about L, \\ / roll about H by `angle` degrees, | turn around,\n"
      "[ ] push / pop; step and width are multiplied by step_scale and width_scale per bracket depth.\n"
      "A command followed by (number) takes it as its value: F(2.5) moves 2.5, +(30) turns 30 degrees.\n"
      "Other symbols are ignored; unbalanced brackets raise InvalidInput naming the position.");
  m.def("turtle_tubes", &TurtleTubes, py::arg("path"), py::arg("tolerance") = Tolerance{},
        "The segments as tubes (a Tessellated): per segment a closed prism of diameter `width` with the\n"
        "fewest sides whose sag meets tolerance.chordal (and 2 pi / n <= tolerance.angle); chordal_error is\n"
        "the roundness bound. Prisms overlap at the joints (union them with CSG for one solid).");
}

}  // namespace

void BindProcedural(py::module_& m) {
  BindTerrain(m);
  BindLSystem(m);
  BindTurtle(m);
}

}  // namespace gestalt::python
