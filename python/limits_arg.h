// The `limits=` keyword of the reading functions: a dict of kernel/core/limits.h's fields
// ('triangles', 'primitive_triangles', 'placements', 'bytes', 'depth'), each a whole number
// >= 1; keys left out keep their defaults. Internal to python/.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>

#include "kernel/core/error.h"
#include "kernel/core/limits.h"

namespace gestalt::python {

inline Limits LimitsArg(const std::optional<pybind11::dict>& given) {
  Limits l;
  if (!given) return l;
  for (const auto& [key, value] : *given) {
    const std::string k = pybind11::str(key);
    if (!pybind11::isinstance<pybind11::int_>(value) || value.cast<long long>() < 1) {
      throw InvalidInput("limits['" + k + "'] must be a whole number >= 1");
    }
    const auto v = value.cast<unsigned long long>();
    if (k == "triangles") l.triangles = v;
    else if (k == "primitive_triangles") l.primitiveTriangles = v;
    else if (k == "placements") l.placements = v;
    else if (k == "bytes") l.bytes = v;
    else if (k == "depth" && v <= UINT32_MAX) l.depth = static_cast<std::uint32_t>(v);
    else throw InvalidInput("limits: unknown key or value '" + k + "' (triangles, primitive_triangles, placements, bytes, depth)");
  }
  return l;
}

constexpr const char* kLimitsDoc =
    "\n`limits` (docs/LIMITS.md): a dict bounding what the file may expand to, e.g. {'triangles': 10**8};\n"
    "keys triangles, primitive_triangles, placements, bytes, depth. Past a limit: ParseError with the estimate.";

}  // namespace gestalt::python
