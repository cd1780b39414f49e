#pragma once
// Length units. The planning system stores models in decimetres (as the source system
// did); the physics runs in metres; the surgeon reads cm³ and cm².
#include <optional>
#include <string>

#include "planner/export.h"

namespace planner {

enum class LengthUnit { Millimetre, Centimetre, Decimetre, Metre };

// Metres per one unit.
PLANNER_API double metresPer(LengthUnit unit);
// "mm" | "cm" | "dm" | "m"; nullopt for anything else.
PLANNER_API std::optional<LengthUnit> parseLengthUnit(const std::string& text);
PLANNER_API const char* unitName(LengthUnit unit);
// Factor that converts a length in `from` into `to`.
inline double lengthFactor(LengthUnit from, LengthUnit to) { return metresPer(from) / metresPer(to); }

// Models are stored in decimetres; surgeons read millimetres.
constexpr double kMmPerDm = 100.0;
constexpr double kDmPerMm = 0.01;
constexpr double kCubicMetresPerCm3 = 1e-6;
constexpr double kSquareMetresPerCm2 = 1e-4;

}  // namespace planner
