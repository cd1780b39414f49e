#include "planner/units.h"

namespace planner {

double metresPer(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Millimetre: return 1e-3;
        case LengthUnit::Centimetre: return 1e-2;
        case LengthUnit::Decimetre: return 1e-1;
        case LengthUnit::Metre: return 1.0;
    }
    return 1.0;
}

std::optional<LengthUnit> parseLengthUnit(const std::string& text) {
    if (text == "mm") return LengthUnit::Millimetre;
    if (text == "cm") return LengthUnit::Centimetre;
    if (text == "dm") return LengthUnit::Decimetre;
    if (text == "m") return LengthUnit::Metre;
    return std::nullopt;
}

const char* unitName(LengthUnit unit) {
    switch (unit) {
        case LengthUnit::Millimetre: return "mm";
        case LengthUnit::Centimetre: return "cm";
        case LengthUnit::Decimetre: return "dm";
        case LengthUnit::Metre: return "m";
    }
    return "?";
}

}  // namespace planner
