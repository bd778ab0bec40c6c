// gestalt simplify: mesh level of detail under a proven Hausdorff bound (kernel/mesh/simplify.h).
#include <cstdio>
#include <string>

#include "io/mesh_io.h"
#include "io/read_input.h"
#include "kernel/mesh/simplify.h"
#include "tools/commands.h"

namespace gestalt::tools {

int SimplifyCommand(const Args& args) {
  if (WantsHelp(args, "usage: gestalt simplify IN OUT --tolerance T [--triangles N]\n"
                      "Simplifies IN by edge collapses (OpenMesh's quadric decimater, each collapse kept within T by\n"
                      "its Hausdorff module) and proves the result with gestalt's bounded Hausdorff distance: OUT is\n"
                      "within T of IN (before the output format's own rounding, e.g. float32 for STL). A valid closed\n"
                      "IN gives a valid closed OUT. --triangles N stops at N triangles. Prints the triangle counts,\n"
                      "the proven bound and the rounds (decimations) it took.\n"))
    return 0;
  const Parsed p = Parse(args, {}, {"--tolerance", "--triangles", "-D"});
  if (p.positional.size() != 2) throw UsageError("expected an input and an output file");
  if (!p.Has("--tolerance")) throw UsageError("expected --tolerance T (the largest Hausdorff distance)");
  MeshFormatFromPath(p.positional[1]);  // refuse an unknown output format before reading
  SimplifyOptions o;
  o.tolerance = p.Number("--tolerance", 0.0);
  if (!(o.tolerance > 0.0)) throw UsageError("--tolerance needs a positive number");
  const double target = p.Number("--triangles", 0.0);
  if (target < 0 || target != static_cast<double>(static_cast<std::size_t>(target))) {
    throw UsageError("--triangles needs a whole number >= 0");
  }
  o.targetTriangles = static_cast<std::size_t>(target);
  const Mesh mesh = ReadAnyMesh(p.positional[0], InputFrom(p));
  const SimplifyResult r = Simplify(mesh, o);
  WriteMesh(r.mesh, p.positional[1]);
  std::printf("simplify: triangles %zu -> %zu, hausdorff <= %.6g (attained %.6g), tolerance %.6g, rounds %d, %s\n",
              mesh.TriangleCount(), r.mesh.TriangleCount(), r.hausdorffUpper, r.hausdorffLower, o.tolerance, r.rounds,
              r.valid ? "valid closed" : "not a closed solid");
  return 0;
}

}  // namespace gestalt::tools
