// Length units of mesh files. A model's numbers are in one unit (millimetres unless a caller
// says otherwise); files that record a unit carry it: 3MF as the model's unit attribute (its
// six units), glTF (always metres, by its specification) as a scale on the scene's root node,
// so positions keep the model's numbers exactly and a consumer reads metres. STL, OBJ, PLY,
// OFF and Draco record none: their numbers are the model's, in whatever unit it is in.
#pragma once

#include <string_view>

namespace gestalt {

enum class LengthUnit { kMicron, kMillimetre, kCentimetre, kMetre, kInch, kFoot };

// "um"/"micron", "mm"/"millimeter"/"millimetre", "cm"/"centimeter"/"centimetre",
// "m"/"meter"/"metre", "in"/"inch", "ft"/"foot"; throws InvalidInput naming them for another.
LengthUnit LengthUnitFromName(std::string_view name);
// The short name ("mm", "in", ...) and 3MF's name ("millimeter", "inch", ...).
std::string_view LengthUnitName(LengthUnit unit);
std::string_view ThreeMfUnitName(LengthUnit unit);
// How many `to` make one `from`: a ratio of whole microns rounded once, so exactly 1 for the
// same unit (the round trips through a file that records its unit are exact).
double UnitRatio(LengthUnit from, LengthUnit to);
// Metres in one `unit` (glTF's root scale): 0.001 for millimetres.
double MetresPerUnit(LengthUnit unit);

}  // namespace gestalt
