// gestalt: the command-line face of the kernel.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "kernel/core/error.h"
#include "tools/commands.h"

namespace {

constexpr const char* kUsage =
    "usage: gestalt <command> [options]\n"
    "\n"
    "commands:\n"
    "  info FILE [--json]          counts, bbox, area, volume, closed, manifold, genus\n"
    "  convert IN OUT [--ascii]    convert between mesh formats (from the extensions), or tessellate .csg/.bpt\n"
    "  check FILE                  exit 0 only for a valid closed 2-manifold; else list problems, exit 1\n"
    "  compare A B [--json]        volumes, areas, Hausdorff distance; --max-hausdorff D, --max-volume-diff R for CI\n"
    "  render IN... -o OUT         draw meshes as SVG or PNG (hidden-line, painter, shaded, raycast-*, ...)\n"
    "  simplify IN OUT --tolerance T  fewer triangles within a proven Hausdorff distance T\n"
    "  terrain -o OUT              fractal terrain (or a closed block) at a chordal tolerance\n"
    "  lsystem -o OUT --axiom W    an L-system's turtle tubes (--rule X=W, -n generations)\n"
    "  particles --preset P -o OUT one frame of a particle system (fountain, firework) as SVG, PNG or mesh\n"
    "  offset IN OUT --distance D  grow / shrink a closed mesh by D (level set; rounds its edges)\n"
    "  voxelize IN OUT [--depth N] octree of a closed mesh: the full cells' boundary, volume bracket\n"
    "\n"
    "\n"
    "Inputs (IN, FILE, A, B): meshes .stl .obj .ply .off .3mf .gltf .glb .drc, OpenSCAD CSG trees .csg,\n"
    "OpenSCAD programs .scad (run through openscad to a .csg) and Bezier patch sets .bpt.\n"
    "Outputs (OUT): the mesh formats; render writes .svg and .png.\n"
    "`gestalt <command> --help` describes a command. Errors: one line on stderr, exit code 2.\n";

constexpr const char* kCommands[] = {"info",    "convert", "check",     "compare", "render",  "simplify",
                                     "terrain", "lsystem", "particles", "offset",  "voxelize"};

bool IsCommand(const std::string& name) {
  for (const char* c : kCommands)
    if (name == c) return true;
  return false;
}

// An error's text without a leading "<command>: " the library put there (the line already
// starts with "gestalt <command>: ").
std::string Message(const std::string& command, const char* what) {
  std::string m = what;
  if (m.rfind(command + ": ", 0) == 0) m.erase(0, command.size() + 2);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gestalt::tools;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const Args args(argv + 2, argv + argc);
  try {
    if (command == "info") return Info(args);
    if (command == "convert") return Convert(args);
    if (command == "check") return Check(args);
    if (command == "compare") return Compare(args);
    if (command == "render") return Render(args);
    if (command == "simplify") return SimplifyCommand(args);
    if (command == "terrain") return Terrain(args);
    if (command == "lsystem") return LSystemCommand(args);
    if (command == "particles") return Particles(args);
    if (command == "offset") return Offset(args);
    if (command == "voxelize") return Voxelize(args);
    throw UsageError("unknown command '" + command + "'");
  } catch (const UsageError& e) {
    if (IsCommand(command)) {
      std::fprintf(stderr, "gestalt %s: %s (see gestalt %s --help)\n", command.c_str(), e.what(), command.c_str());
    } else {
      std::fprintf(stderr, "gestalt: %s (see gestalt --help)\n", e.what());
    }
  } catch (const gestalt::Error& e) {
    std::fprintf(stderr, "gestalt %s: %s\n", command.c_str(), Message(command, e.what()).c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "gestalt %s: out of memory\n", command.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gestalt %s: internal error: %s\n", command.c_str(), e.what());
  }
  return 2;
}
