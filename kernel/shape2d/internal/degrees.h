// OpenSCAD 2021.01's sin_degrees / cos_degrees: the angle folded into [0, 90], exact at 0, 30,
// 45, 60 and 90 degrees (the same rule as kernel/mesh/openscad_primitives.cpp, which keeps its
// copy private).
#pragma once

#include <cmath>

namespace gestalt::internal {

inline constexpr double kPiScad = 3.14159265358979323846;

inline double ReduceDegrees360(double x) {
  if (!(x >= 0.0 && x < 360.0)) x -= 360.0 * std::floor(x / 360.0);
  return x;
}

inline double SinDegrees(double x) {
  x = ReduceDegrees360(x);
  const bool negative = x >= 180.0;
  if (negative) x -= 180.0;
  if (x > 90.0) x = 180.0 - x;
  double s;
  if (x < 45.0) {
    s = x == 30.0 ? 0.5 : std::sin(x * kPiScad / 180.0);
  } else if (x == 45.0) {
    s = 0.70710678118654752440;
  } else if (x == 60.0) {
    s = 0.86602540378443864676;
  } else {
    s = std::cos((90.0 - x) * kPiScad / 180.0);
  }
  return negative ? -s : s;
}

inline double CosDegrees(double x) {
  x = ReduceDegrees360(x);
  bool negative = x >= 180.0;
  if (negative) x -= 180.0;
  if (x > 90.0) {
    x = 180.0 - x;
    negative = !negative;
  }
  double c;
  if (x > 45.0) {
    c = x == 60.0 ? 0.5 : std::sin((90.0 - x) * kPiScad / 180.0);
  } else if (x == 45.0) {
    c = 0.70710678118654752440;
  } else if (x == 30.0) {
    c = 0.86602540378443864676;
  } else {
    c = std::cos(x * kPiScad / 180.0);
  }
  return negative ? -c : c;
}

}  // namespace gestalt::internal
