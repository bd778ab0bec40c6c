#include "kernel/core/tolerance.h"

#include <cmath>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {

void CheckTolerance(const Tolerance& tol, const char* where) {
  if (!std::isfinite(tol.chordal) || tol.chordal <= 0.0) {
    throw InvalidInput(std::string(where) + ": tolerance.chordal must be a positive finite length, got " +
                       std::to_string(tol.chordal));
  }
  if (!std::isfinite(tol.angle)) {
    throw InvalidInput(std::string(where) + ": tolerance.angle must be finite (radians; <= 0 means no limit)");
  }
}

}  // namespace gestalt
