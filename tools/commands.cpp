#include "tools/commands.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "io/mesh_io.h"
#include "io/read_input.h"
#include "kernel/core/error.h"
#include "kernel/mesh/hausdorff.h"
#include "kernel/mesh/info.h"
#include "kernel/mesh/validate.h"

namespace gestalt::tools {
namespace {

void ExpectPositional(const Parsed& p, std::size_t n, const char* what) {
  if (p.positional.size() != n) throw UsageError(std::string("expected ") + what);
}

double ParsePositive(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v > 0.0)) {
    throw UsageError(flag + " needs a positive number, got '" + text + "'");
  }
  return v;
}

double ParseNonNegative(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(v >= 0.0) || !std::isfinite(v)) {
    throw UsageError(flag + " needs a number >= 0, got '" + text + "'");
  }
  return v;
}

int ParseBits(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || v < 0 || v > 30) {
    throw UsageError(flag + " needs a whole number of bits from 0 to 30, got '" + text + "'");
  }
  return static_cast<int>(v);
}

LengthUnit ParseUnit(const std::string& text) {
  try {
    return LengthUnitFromName(text);
  } catch (const InvalidInput&) {
    throw UsageError("--unit needs um, mm, cm, m, in or ft, got '" + text + "'");
  }
}

}  // namespace

// The resource limits of every reading command (docs/LIMITS.md), accepted by Parse everywhere.
constexpr const char* kLimitFlags[] = {"--max-triangles", "--max-primitive-triangles", "--max-placements", "--max-bytes", "--max-depth"};

Limits LimitsFrom(const Parsed& p) {
  Limits l;
  auto count = [&](const char* flag, auto& into) {
    if (!p.Has(flag)) return;
    const std::string text = p.Value(flag);
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    const bool fits = sizeof(into) >= 8 || v <= UINT32_MAX;
    if (text.empty() || text[0] == '-' || end == text.c_str() || *end != '\0' || errno == ERANGE || v == 0 || !fits) {
      throw UsageError(std::string(flag) + " needs a whole number >= 1, got '" + text + "'");
    }
    into = static_cast<std::remove_reference_t<decltype(into)>>(v);
  };
  count("--max-triangles", l.triangles);
  count("--max-primitive-triangles", l.primitiveTriangles);
  count("--max-placements", l.placements);
  count("--max-bytes", l.bytes);
  count("--max-depth", l.depth);
  return l;
}

InputOptions InputFrom(const Parsed& p) {
  InputOptions input;
  input.fast = p.Has("--fast");
  if (p.Has("--unit")) input.unit = ParseUnit(p.Value("--unit"));
  input.limits = LimitsFrom(p);
  for (const auto& [flag, value] : p.flags) {
    if (flag != "-D") continue;
    const std::size_t eq = value.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("-D needs name=value (an OpenSCAD assignment), got '" + value + "'");
    input.defines[value.substr(0, eq)] = value.substr(eq + 1);
  }
  return input;
}

bool Parsed::Has(const std::string& name) const {
  for (const auto& f : flags)
    if (f.first == name) return true;
  return false;
}

std::string Parsed::Value(const std::string& name) const {
  for (const auto& f : flags)
    if (f.first == name) return f.second;
  return {};
}

double Parsed::Number(const std::string& name, double fallback) const {
  if (!Has(name)) return fallback;
  const std::string text = Value(name);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw UsageError(name + " needs a number, got '" + text + "'");
  return v;
}

Parsed Parse(const Args& args, const std::vector<std::string>& switches, const std::vector<std::string>& valued) {
  Parsed p;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-' && a != "-") {
      bool found = a == "--force";  // every command that writes: replace a read-only target
      for (const auto& s : switches) found |= a == s;
      if (found) {
        p.flags.emplace_back(a, "");
        continue;
      }
      for (const auto& v : valued) found |= a == v;
      for (const char* v : kLimitFlags) found |= a == v;
      if (!found) throw UsageError("unknown option '" + a + "'");
      if (i + 1 >= args.size()) throw UsageError("option '" + a + "' needs a value");
      p.flags.emplace_back(a, args[++i]);
    } else {
      p.positional.push_back(a);
    }
  }
  return p;
}

bool WantsHelp(const Args& args, const char* text) {
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::fputs(text, stdout);
      return true;
    }
  }
  return false;
}

int Info(const Args& args) {
  if (WantsHelp(args, "usage: gestalt info FILE [--json] [--fast] [--unit U]\n"
                      "Prints vertex and triangle counts, bounding box, area, volume, whether the mesh is closed\n"
                      "and 2-manifold (if not, why: open edges and the loops they form, edges used three or more\n"
                      "times, vertices where sheets touch), and its genus. --json prints one JSON object with the\n"
                      "keys vertices, triangles, bbox, area, volume, closed, manifold, genus (null unless a closed\n"
                      "2-manifold), components, euler, open_edges, boundary_loops, non_manifold_edges,\n"
                      "non_manifold_vertices. Lengths are in millimetres, or in U (um mm cm m in ft): 3MF and glTF\n"
                      "files record their unit and convert; STL, OBJ, PLY, OFF and Draco record none.\n"))
    return 0;
  const Parsed p = Parse(args, {"--json", "--fast"}, {"-D", "--unit"});
  ExpectPositional(p, 1, "one mesh file");
  const MeshInfo info = ComputeInfo(ReadAnyMesh(p.positional[0], InputFrom(p)));
  if (p.Has("--json")) {
    std::printf("%s\n", ToJson(info).c_str());
  } else {
    std::printf("%s", ToText(info).c_str());
  }
  return 0;
}

int Convert(const Args& args) {
  if (WantsHelp(args, "usage: gestalt convert IN OUT [--ascii] [--tolerance T] [--draco-bits B] [--fast] [--unit U]\n"
                      "Reads IN and writes OUT; formats from the extensions (.stl .obj .ply .off .3mf .gltf .glb .drc;\n"
                      "IN may also be an OpenSCAD .csg file, evaluated with OpenSCAD's $fn/$fa/$fs tessellation, or\n"
                      "with gestalt's own within chordal tolerance T when --tolerance is given, or a .scad model, exported\n"
                      "to .csg by the installed openscad (cached; -D name=value passed to it, repeatable)); the\n"
                      "booleans run on the exact engine (CGAL), or on the fast one (doubles, kernel/csg/fast) with --fast.\n"
                      "STL and PLY are written binary unless --ascii is given. Draco quantizes positions to B bits\n"
                      "(default 14; 0 keeps float32 exactly): within half of (largest bounding-box side) / (2^B - 1).\n"
                      "Units: the model's numbers are millimetres, or U (um mm cm m in ft). 3MF records the unit and\n"
                      "glTF (metres by definition) a root scale (0.001 for mm), so viewers show the true size; read,\n"
                      "both convert to U. STL, OBJ, PLY, OFF and Draco record no unit: numbers are kept as they are.\n"))
    return 0;
  const Parsed p = Parse(args, {"--ascii", "--fast"}, {"--tolerance", "--draco-bits", "-D", "--unit"});
  ExpectPositional(p, 2, "an input and an output file");
  MeshFormatFromPath(p.positional[1]);  // refuse an unknown output format before reading
  InputOptions input = InputFrom(p);
  if (p.Has("--tolerance")) input.tolerance = ParsePositive("--tolerance", p.Value("--tolerance"));
  const Mesh mesh = ReadAnyMesh(p.positional[0], input);
  MeshWriteOptions output{.binary = !p.Has("--ascii"), .force = p.Has("--force"), .unit = input.unit};
  if (p.Has("--draco-bits")) output.dracoPositionBits = ParseBits("--draco-bits", p.Value("--draco-bits"));
  const MeshWriteReport written = WriteMesh(mesh, p.positional[1], output);
  const SnapReport& s = written.snap;
  if (written.snapped && (s.collapses || s.flips || s.nudges || s.removedParts)) {
    std::fprintf(stderr,
                 "gestalt: %s: snapped to the file's precision (spacing %.3g): vertices moved by up to %.3g; repaired "
                 "in %d rounds with %zu edge collapses, %zu flips (each within %.3g; surface moved by at most %.3g "
                 "more) and %zu vertices moved to a neighbouring grid value; %zu part(s) thinner than the spacing "
                 "removed (%zu triangles)\n",
                 p.positional[1].c_str(), s.spacing, s.maxVertexMove, s.rounds, s.collapses, s.flips, s.repairEpsilon,
                 s.repairBound, s.nudges, s.removedParts, s.removedTriangles);
  }
  if (written.snapped && s.removedParts && written.snap.removedTriangles == mesh.TriangleCount()) {
    std::fprintf(stderr, "gestalt: %s: every part is thinner than the file's precision: the file holds no triangles\n",
                 p.positional[1].c_str());
  }
  return 0;
}

int Check(const Args& args) {
  if (WantsHelp(args, "usage: gestalt check FILE [--fast]\n"
                      "Exits 0 only when FILE is a valid closed, outward-oriented 2-manifold without degenerate,\n"
                      "duplicate or self-intersecting triangles. Otherwise lists each problem (with indices and\n"
                      "coordinates) and exits 1.\n"))
    return 0;
  const Parsed p = Parse(args, {"--fast"}, {"-D"});
  ExpectPositional(p, 1, "one mesh file");
  const Mesh mesh = ReadAnyMesh(p.positional[0], InputFrom(p));
  const ValidationReport r = Validate(mesh);
  if (r.ValidSolid()) {
    std::printf("%s: valid closed 2-manifold (%zu vertices, %zu triangles)\n", p.positional[0].c_str(),
                mesh.VertexCount(), mesh.TriangleCount());
    return 0;
  }
  if (mesh.Empty()) std::printf("%s: the mesh has no triangles\n", p.positional[0].c_str());
  for (std::size_t k = 0; k < r.counts.size(); ++k) {
    const auto kind = static_cast<DefectKind>(k);
    if (r.counts[k] == 0 || kind == DefectKind::kUnusedVertex) continue;
    std::printf("%s: %zu x %s\n", p.positional[0].c_str(), r.counts[k], ToString(kind));
    std::size_t listed = 0;
    for (const Defect& d : r.defects) {
      if (d.kind != kind) continue;
      std::printf("  %s\n", d.Describe(mesh).c_str());
      ++listed;
    }
    if (listed < r.counts[k]) std::printf("  ... and %zu more\n", r.counts[k] - listed);
  }
  return 1;
}

namespace {

// The Hausdorff bracket of `c` refined until it decides `limit` (upper <= limit, or lower >
// limit), or stops narrowing (the rounding allowance, or the work limit).
void Decide(const Mesh& a, const Mesh& b, double limit, HausdorffOptions options, MeshComparison& c) {
  for (;;) {
    const HausdorffResult& h = c.hausdorff;
    if (h.upper <= limit || h.lower > limit || !h.converged) return;
    const double width = h.upper - h.lower;
    options.relativeError = 0.0;
    options.distanceRelativeError = 0.0;
    options.absoluteError = width / 4;
    const HausdorffResult next = SymmetricHausdorff(a, b, options);
    if (!(next.upper - next.lower < width)) return;  // as narrow as it gets
    c.hausdorff = next;
  }
}

std::string G(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

int Compare(const Args& args) {
  if (WantsHelp(args, "usage: gestalt compare A B [--json] [--rel-error E] [--max-hausdorff D] [--max-volume-diff R] [--fast]\n"
                      "Volumes and areas of A and B with their relative differences, and the symmetric Hausdorff\n"
                      "distance, absolute and relative to the bbox diagonal of both, with its proven error bound:\n"
                      "by default at most 1% of the distance or 1e-9 of the diagonal, whichever is reached first;\n"
                      "--rel-error E asks for E times the diagonal instead.\n"
                      "Checks for CI (exit 1 when one fails, naming the figure on stderr; exit 0 when all pass):\n"
                      "  --max-hausdorff D     the distance must be proven <= D (refined until the bound decides)\n"
                      "  --max-volume-diff R   |volume A - volume B| / max(|volume A|, |volume B|) must be <= R\n"
                      "--json keys: volume_a, volume_b, rel_volume_diff, area_a, area_b, rel_area_diff, hausdorff,\n"
                      "hausdorff_bound, hausdorff_rel, diagonal.\n"))
    return 0;
  const Parsed p = Parse(args, {"--json", "--fast"}, {"--rel-error", "--max-hausdorff", "--max-volume-diff", "-D"});
  ExpectPositional(p, 2, "two mesh files");
  HausdorffOptions options;
  options.relativeError = 1e-9;
  options.distanceRelativeError = 0.01;
  if (p.Has("--rel-error")) {
    options.relativeError = ParsePositive("--rel-error", p.Value("--rel-error"));
    options.distanceRelativeError = 0.0;
  }
  const double maxHausdorff = p.Has("--max-hausdorff") ? ParseNonNegative("--max-hausdorff", p.Value("--max-hausdorff")) : -1;
  const double maxVolume = p.Has("--max-volume-diff") ? ParseNonNegative("--max-volume-diff", p.Value("--max-volume-diff")) : -1;
  const Mesh a = ReadAnyMesh(p.positional[0], InputFrom(p));
  const Mesh b = ReadAnyMesh(p.positional[1], InputFrom(p));
  if (a.Empty() || b.Empty()) throw InvalidInput(p.positional[a.Empty() ? 0 : 1] + " has no triangles");
  MeshComparison c = Compare(a, b, options);
  if (maxHausdorff >= 0) Decide(a, b, maxHausdorff, options, c);
  if (p.Has("--json")) {
    std::printf("%s\n", ToJson(c).c_str());
  } else {
    std::printf("%s", ToText(c).c_str());
  }
  std::vector<std::string> failed;
  if (maxHausdorff >= 0 && c.hausdorff.upper > maxHausdorff) {
    const HausdorffResult& h = c.hausdorff;
    failed.push_back(h.lower > maxHausdorff
                         ? "hausdorff " + G(h.value()) + " (at least " + G(h.lower) + ") exceeds --max-hausdorff " + G(maxHausdorff)
                         : "hausdorff in [" + G(h.lower) + ", " + G(h.upper) + "] is not proven <= --max-hausdorff " +
                               G(maxHausdorff) + (h.converged ? " (the bound cannot narrow further)" : " (work limit reached)"));
  }
  if (maxVolume >= 0 && c.relVolumeDiff > maxVolume) {
    failed.push_back("relative volume difference " + G(c.relVolumeDiff) + " exceeds --max-volume-diff " + G(maxVolume));
  }
  for (const std::string& f : failed) std::fprintf(stderr, "gestalt compare: %s\n", f.c_str());
  return failed.empty() ? 0 : 1;
}

}  // namespace gestalt::tools
