#include "tools/commands.h"

#include <cstdio>
#include <cstdlib>

#include "io/mesh_io.h"
#include "io/read_input.h"
#include "kernel/core/error.h"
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

int ParseBits(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || v < 0 || v > 30) {
    throw UsageError(flag + " needs a whole number of bits from 0 to 30, got '" + text + "'");
  }
  return static_cast<int>(v);
}

}  // namespace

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
      bool found = false;
      for (const auto& s : switches) found |= a == s;
      if (found) {
        p.flags.emplace_back(a, "");
        continue;
      }
      for (const auto& v : valued) found |= a == v;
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
  if (WantsHelp(args, "usage: gestalt info FILE [--json]\n"
                      "Prints vertex and triangle counts, bounding box, area, volume, whether the mesh is closed\n"
                      "and 2-manifold (if not, why: open edges and the loops they form, edges used three or more\n"
                      "times, vertices where sheets touch), and its genus. --json prints one JSON object with the\n"
                      "keys vertices, triangles, bbox, area, volume, closed, manifold, genus (null unless a closed\n"
                      "2-manifold), components, euler, open_edges, boundary_loops, non_manifold_edges,\n"
                      "non_manifold_vertices.\n"))
    return 0;
  const Parsed p = Parse(args, {"--json"}, {});
  ExpectPositional(p, 1, "one mesh file");
  const MeshInfo info = ComputeInfo(ReadAnyMesh(p.positional[0]));
  if (p.Has("--json")) {
    std::printf("%s\n", ToJson(info).c_str());
  } else {
    std::printf("%s", ToText(info).c_str());
  }
  return 0;
}

int Convert(const Args& args) {
  if (WantsHelp(args, "usage: gestalt convert IN OUT [--ascii] [--tolerance T] [--draco-bits B]\n"
                      "Reads IN and writes OUT; formats from the extensions (.stl .obj .ply .off .3mf .gltf .glb .drc;\n"
                      "IN may also be an OpenSCAD .csg file, evaluated with OpenSCAD's $fn/$fa/$fs tessellation, or\n"
                      "with gestalt's own within chordal tolerance T when --tolerance is given).\n"
                      "STL and PLY are written binary unless --ascii is given. Draco quantizes positions to B bits\n"
                      "(default 14; 0 keeps float32 exactly): within half of (largest bounding-box side) / (2^B - 1).\n"))
    return 0;
  const Parsed p = Parse(args, {"--ascii"}, {"--tolerance", "--draco-bits"});
  ExpectPositional(p, 2, "an input and an output file");
  MeshFormatFromPath(p.positional[1]);  // refuse an unknown output format before reading
  InputOptions input;
  if (p.Has("--tolerance")) input.tolerance = ParsePositive("--tolerance", p.Value("--tolerance"));
  const Mesh mesh = ReadAnyMesh(p.positional[0], input);
  MeshWriteOptions output{.binary = !p.Has("--ascii")};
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
  if (WantsHelp(args, "usage: gestalt check FILE\n"
                      "Exits 0 only when FILE is a valid closed, outward-oriented 2-manifold without degenerate,\n"
                      "duplicate or self-intersecting triangles. Otherwise lists each problem (with indices and\n"
                      "coordinates) and exits 1.\n"))
    return 0;
  const Parsed p = Parse(args, {}, {});
  ExpectPositional(p, 1, "one mesh file");
  const Mesh mesh = ReadAnyMesh(p.positional[0]);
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

int Compare(const Args& args) {
  if (WantsHelp(args, "usage: gestalt compare A B [--json] [--rel-error E]\n"
                      "Volumes and areas of A and B with their relative differences, and the symmetric Hausdorff\n"
                      "distance, absolute and relative to the bbox diagonal of both, with its proven error bound\n"
                      "(requested: E times the diagonal, default 1e-4). --json keys: volume_a, volume_b,\n"
                      "rel_volume_diff, area_a, area_b, rel_area_diff, hausdorff, hausdorff_bound, hausdorff_rel,\n"
                      "diagonal.\n"))
    return 0;
  const Parsed p = Parse(args, {"--json"}, {"--rel-error"});
  ExpectPositional(p, 2, "two mesh files");
  HausdorffOptions options;
  if (p.Has("--rel-error")) options.relativeError = ParsePositive("--rel-error", p.Value("--rel-error"));
  const Mesh a = ReadAnyMesh(p.positional[0]);
  const Mesh b = ReadAnyMesh(p.positional[1]);
  if (a.Empty() || b.Empty()) throw InvalidInput("compare: " + p.positional[a.Empty() ? 0 : 1] + " has no triangles");
  const MeshComparison c = Compare(a, b, options);
  if (p.Has("--json")) {
    std::printf("%s\n", ToJson(c).c_str());
  } else {
    std::printf("%s", ToText(c).c_str());
  }
  return 0;
}

}  // namespace gestalt::tools
