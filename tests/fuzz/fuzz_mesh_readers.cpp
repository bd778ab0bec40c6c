// libFuzzer target: every mesh reader (tests/fuzz/run_fuzz.sh builds and runs it). The first
// byte picks the format, the rest is the file. Any gestalt::Error is a correct refusal; a
// crash, a sanitizer report, a hang or an allocation past the limits is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/mesh_io.h"
#include "kernel/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using gestalt::MeshFormat;
  if (size < 1) return 0;
  static const MeshFormat kFormats[] = {MeshFormat::kStl, MeshFormat::kObj, MeshFormat::kPly, MeshFormat::kOff,
                                        MeshFormat::k3mf, MeshFormat::kGltf, MeshFormat::kGlb, MeshFormat::kDraco};
  const MeshFormat format = kFormats[data[0] % 8];
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  // Small limits: what passes them must be read quickly (libFuzzer's -rss_limit_mb and -timeout catch the rest).
  const gestalt::Limits limits{.triangles = 200'000, .primitiveTriangles = 20'000, .placements = 20'000, .bytes = 16u << 20, .depth = 200};
  try {
    (void)gestalt::ReadMeshFromMemory(bytes, format, "fuzz", {.limits = limits});
  } catch (const gestalt::Error&) {
  }
  return 0;
}
