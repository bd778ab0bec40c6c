#include "io/bpt_reader.h"

#include <algorithm>
#include <cstdint>

#include "io/internal/text_scanner.h"
#include "io/internal/whole_file.h"
#include "kernel/core/error.h"
#include "kernel/surface/patch_mesh.h"

namespace gestalt {

std::vector<BezierSurface> ReadBptFromMemory(std::string_view text, const std::string& name) {
  internal::TextScanner in(text, name);
  in.SkipBom();
  in.SkipWhitespace();
  const char* at = in.Here();
  const std::int64_t count = in.Integer("the patch count");
  if (count < 0) in.FailAt(at, "the patch count must not be negative");
  // Each patch needs at least "1 1" and 4 points: about 30 bytes.
  if (static_cast<std::uint64_t>(count) > text.size() / 8 + 1) {
    in.FailAt(at, "the patch count " + std::to_string(count) + " is more than the file can hold");
  }
  in.EndLine("the patch count");
  std::vector<BezierSurface> patches;
  patches.reserve(static_cast<std::size_t>(count));
  for (std::int64_t p = 0; p < count; ++p) {
    in.SkipWhitespace();
    if (in.AtEnd()) in.Fail("expected the degree line of patch " + std::to_string(p + 1) + " of " + std::to_string(count) + ", got end of file");
    const char* degAt = in.Here();
    const std::int64_t m = in.Integer("the u degree");
    const std::int64_t n = in.Integer("the v degree");
    if (m < 1 || m > 30 || n < 1 || n > 30) in.FailAt(degAt, "patch degrees must be in 1..30");
    in.EndLine("the degree line");
    std::vector<Vec3> points;
    for (std::int64_t k = 0; k < (m + 1) * (n + 1); ++k) {
      in.SkipWhitespace();
      if (in.AtEnd()) {
        in.Fail("expected control point " + std::to_string(k + 1) + " of patch " + std::to_string(p + 1) + ", got end of file");
      }
      const double x = in.Coordinate("x");
      const double y = in.Coordinate("y");
      const double z = in.Coordinate("z");
      in.EndLine("a control point");
      points.emplace_back(x, y, z);
    }
    patches.emplace_back(static_cast<int>(m), static_cast<int>(n), std::move(points));
  }
  in.SkipWhitespace();
  if (!in.AtEnd()) in.Fail("unexpected data after the last patch");
  return patches;
}

std::vector<BezierSurface> ReadBpt(const std::string& path) {
  const std::string text = internal::ReadWholeFile(path);
  return ReadBptFromMemory(text, path);
}

Mesh ReadBptAsMesh(const std::string& path, const Tolerance& tol, const Limits& limits) {
  PatchMeshOptions options;
  options.maxTriangles = static_cast<std::size_t>(std::min<std::uint64_t>(limits.triangles, SIZE_MAX));
  return TessellatePatches(ReadBpt(path), tol, options).tessellated.mesh;
}

}  // namespace gestalt
