// libFuzzer target: the .bpt Bézier patch reader, and the tessellation of what it reads at a
// chordal tolerance relative to the patches' size (degrees up to 3 tessellated: higher ones
// cost seconds each by design, docs/LIMITS.md).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/bpt_reader.h"
#include "kernel/core/error.h"
#include "kernel/surface/patch_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<gestalt::BezierSurface> patches = gestalt::ReadBptFromMemory(text, "fuzz.bpt");
    if (patches.empty() || patches.size() > 8) return 0;
    gestalt::BBox box;
    for (const auto& p : patches) {
      if (p.DegreeU() > 3 || p.DegreeV() > 3) return 0;
      for (const auto& c : p.ControlPoints()) box.Add(c);
    }
    const double size = box.Diagonal();
    if (!(size > 0.0) || !(size < 1e100)) return 0;
    gestalt::PatchMeshOptions options;
    options.maxTriangles = 100'000;
    (void)gestalt::TessellatePatches(patches, gestalt::Tolerance::Chordal(size * 1e-3), options);
  } catch (const gestalt::Error&) {
  }
  return 0;
}
