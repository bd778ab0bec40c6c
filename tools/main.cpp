// gestalt: the command-line face of the kernel.
//
// Long operations report progress as one line on stderr when it is a terminal (--quiet, on any
// command, turns it off) and stop at Ctrl-C: the first SIGINT cancels (kernel/core/progress.h:
// the running operation unwinds within a checkpoint, writers leave no partial file) and the
// command exits 130; a second one kills at once.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/progress.h"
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
    "Limits (every command; docs/LIMITS.md): --max-triangles N, --max-primitive-triangles N, --max-placements N,\n"
    "--max-bytes N, --max-depth N bound what an input may expand to; past them it is refused with the estimate.\n"
    "Outputs keep the replaced file's mode, owner and hard links; a read-only one is refused unless --force.\n"
    "`gestalt <command> --help` describes a command. Errors: one line on stderr, exit code 2.\n"
    "Long operations show their progress on stderr when it is a terminal (--quiet: not); Ctrl-C\n"
    "cancels them (exit code 130, no output file written).\n";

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

extern "C" void OnInterrupt(int) {
  if (gestalt::CancelRequested()) {  // the second Ctrl-C
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
  gestalt::RequestCancel();
}

// "\rgestalt convert: csg 42%" on stderr, the line cleared when the command ends.
class ProgressLine {
 public:
  ProgressLine(const std::string& command, bool show)
      : command_(command),
        scope_({.report = show ? std::function<void(std::string_view, double)>(
                                     [this](std::string_view stage, double f) { Show(stage, f); })
                               : nullptr,
                  .cancel = nullptr}) {}
  ~ProgressLine() {
    if (shown_) std::fputs("\r\x1b[K", stderr);
  }

 private:
  void Show(std::string_view stage, double fraction) {
    std::fprintf(stderr, "\rgestalt %s: %.*s %d%%\x1b[K", command_.c_str(), static_cast<int>(stage.size()), stage.data(),
                 static_cast<int>(fraction * 100.0));
    std::fflush(stderr);
    shown_ = true;
  }

  std::string command_;
  bool shown_ = false;
  gestalt::ProgressScope scope_;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace gestalt::tools;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  Args args;
  bool quiet = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quiet")) quiet = true;
    else args.emplace_back(argv[i]);
  }
  std::signal(SIGINT, OnInterrupt);
  try {
    const ProgressLine progress(command, !quiet && isatty(STDERR_FILENO));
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
  } catch (const gestalt::Cancelled&) {
    std::fprintf(stderr, "gestalt %s: cancelled\n", command.c_str());
    return 130;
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
