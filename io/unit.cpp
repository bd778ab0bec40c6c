#include "io/unit.h"

#include <array>
#include <string>

#include "kernel/core/error.h"

namespace gestalt {
namespace {

struct UnitInfo {
  LengthUnit unit;
  std::string_view name;
  std::string_view threeMf;
  std::string_view spelling;  // the British spelling, or the empty view
  double microns;             // whole microns, exactly representable
};

constexpr std::array<UnitInfo, 6> kUnits = {{
    {LengthUnit::kMicron, "um", "micron", "", 1.0},
    {LengthUnit::kMillimetre, "mm", "millimeter", "millimetre", 1e3},
    {LengthUnit::kCentimetre, "cm", "centimeter", "centimetre", 1e4},
    {LengthUnit::kMetre, "m", "meter", "metre", 1e6},
    {LengthUnit::kInch, "in", "inch", "", 25400.0},
    {LengthUnit::kFoot, "ft", "foot", "", 304800.0},
}};

const UnitInfo& Info(LengthUnit unit) {
  for (const UnitInfo& u : kUnits) {
    if (u.unit == unit) return u;
  }
  throw InvalidInput("LengthUnit: unknown value " + std::to_string(static_cast<int>(unit)));
}

}  // namespace

LengthUnit LengthUnitFromName(std::string_view name) {
  for (const UnitInfo& u : kUnits) {
    if (name == u.name || name == u.threeMf || (!u.spelling.empty() && name == u.spelling)) return u.unit;
  }
  throw InvalidInput("unknown length unit '" + std::string(name) + "' (expected um, mm, cm, m, in or ft)");
}

std::string_view LengthUnitName(LengthUnit unit) { return Info(unit).name; }
std::string_view ThreeMfUnitName(LengthUnit unit) { return Info(unit).threeMf; }
double UnitRatio(LengthUnit from, LengthUnit to) { return Info(from).microns / Info(to).microns; }
double MetresPerUnit(LengthUnit unit) { return Info(unit).microns / 1e6; }

}  // namespace gestalt
