// libFuzzer target: the OpenSCAD .csg reader and evaluator (parser, builder, booleans on the
// fast and the exact engine alternately). Any gestalt::Error is a correct refusal.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/csg_reader.h"
#include "kernel/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gestalt::CsgReadOptions o;
  o.warn = [](const std::string&) {};
  o.limits = {.triangles = 50'000, .primitiveTriangles = 5'000, .placements = 10'000, .bytes = 1u << 20, .depth = 100};
  o.engine = size % 2 ? gestalt::BooleanEngine::kFast : gestalt::BooleanEngine::kExact;
  try {
    const gestalt::CsgDesign d = gestalt::ReadCsgDesignFromMemory(text, "fuzz.csg", "/nonexistent-fuzz-folder", o);
    (void)gestalt::EvaluateCsgDesign(d, "fuzz.csg", o);
  } catch (const gestalt::Error&) {
  }
  return 0;
}
