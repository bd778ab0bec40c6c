// The main job: the lecture's wheel (section 4.3, zeichneRad / zeichneSpeicheReifen), built
// from a hub and unit cubes placed with a TransformStack, exported as STL, OBJ and PLY and
// drawn as out/wheel.svg (hidden-line) and out/wheel.png (shaded).
//
//   example_wheel [--spokes N] [--out DIR]
//
// Each spoke/tyre unit is a unit cube [-0.5, 0.5]^3 scaled and then moved (the transforms are
// given in reverse order of their effect, as with OpenGL's matrix stack); the wheel turns the
// unit by 360/N degrees before each one. The parts are united into one Solid and the axle hole
// is subtracted (kernel/csg): a valid closed 2-manifold of genus N + 1 (N openings between the
// spokes, one axle hole). Fails (exit 1) if it is not.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include "io/mesh_io.h"
#include "io/render_file.h"
#include "kernel/core/error.h"
#include "kernel/core/transform_stack.h"
#include "kernel/csg/csg_tree.h"
#include "kernel/csg/solid.h"
#include "kernel/mesh/info.h"
#include "kernel/mesh/primitives.h"
#include "kernel/mesh/validate.h"

namespace {

using namespace gestalt;

// The parts of the wheel as the lecture models them: the hub, and per unit a spoke and a piece
// of tyre, each a unit cube scaled and then moved (4.3).
std::vector<Mesh> WheelParts(int spokes) {
  const Mesh unitCube = Box({1, 1, 1}, /*center=*/true);
  std::vector<Mesh> parts = {Cylinder(0.15, 0.3, Tolerance::Chordal(1e-3), /*center=*/true).mesh};  // hub
  // Neighbouring tyre pieces overlap by 0.02 at the outside. Without it their outer corners
  // would meet, up to the rounding of the rotations: the union is still one valid Solid
  // (touching operands are handled), but with corners ~1e-16 apart, which STL's float32
  // welds into degenerate triangles and non-manifold edges (`gestalt check out/wheel.stl`).
  const double tyreLength = 2 * 1.075 * std::tan(std::numbers::pi / spokes) + 0.02;
  TransformStack stack;
  for (int k = 0; k < spokes; ++k) {
    stack.RotateDegrees(360.0 / spokes, {0, 0, 1});
    stack.Push();  // the spoke: 0.02 thick, from the axis to radius 1
    stack.Translate({0, 0.5, 0});
    stack.Scale({0.02, 1.0, 0.02});
    parts.push_back(unitCube.Transformed(stack.Top()));
    stack.Pop();
    stack.Push();  // the piece of tyre at radius 1
    stack.Translate({0, 1.0, 0});
    stack.Scale({tyreLength, 0.15, 0.1});
    parts.push_back(unitCube.Transformed(stack.Top()));
    stack.Pop();
  }
  return parts;
}

// The wheel as one Solid: hub + spokes + tyre - axle hole (regularized booleans).
Solid BuildWheel(int spokes) {
  std::vector<Solid> parts;
  for (const Mesh& m : WheelParts(spokes)) parts.emplace_back(m);
  const Solid axleHole(Cylinder(0.05, 0.4, Tolerance::Chordal(1e-3), /*center=*/true).mesh);
  return UnionAll(std::move(parts)) - axleHole;
}

int Run(int argc, char** argv) {
  int spokes = 16;
  std::string out = "out";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--spokes" && i + 1 < argc) {
      spokes = std::atoi(argv[++i]);
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: example_wheel [--spokes N] [--out DIR]\n");
      return 2;
    }
  }
  if (spokes < 3 || spokes > 10000) throw InvalidInput("--spokes must be between 3 and 10000");
  const Mesh wheel = BuildWheel(spokes).ToMesh();
  std::filesystem::create_directories(out);
  for (const char* ext : {"stl", "obj", "ply"}) WriteMesh(wheel, out + "/wheel." + ext);
  RenderToFile({&wheel}, {.style = RenderStyle::kHiddenLine}, out + "/wheel.svg");
  RenderToFile({&wheel}, {.style = RenderStyle::kShaded}, out + "/wheel.png");
  const MeshInfo info = ComputeInfo(wheel);
  std::printf("wheel with %d spokes -> %s/wheel.{stl,obj,ply,svg,png}\n%s", spokes, out.c_str(), ToText(info).c_str());
  if (!Validate(wheel).ValidSolid() || info.topology.components != 1 || info.topology.genus != spokes + 1) {
    std::fprintf(stderr, "example_wheel: the wheel is not one valid solid of genus %d\n", spokes + 1);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const gestalt::Error& e) {
    std::fprintf(stderr, "example_wheel: %s\n", e.what());
    return 2;
  }
}
