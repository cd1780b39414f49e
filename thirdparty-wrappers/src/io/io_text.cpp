#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>

#include "mesh_io_detail.h"

namespace planner::io::detail {

std::optional<LengthUnit> unitFromStatement(const std::string& text) {
    std::string word;
    for (char c : text) {
        if (!std::isalpha(static_cast<unsigned char>(c))) break;
        word.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
    if (word == "millimetre" || word == "millimeter" || word == "millimetres" || word == "millimeters")
        return LengthUnit::Millimetre;
    if (word == "centimetre" || word == "centimeter" || word == "centimetres" || word == "centimeters")
        return LengthUnit::Centimetre;
    if (word == "decimetre" || word == "decimeter" || word == "decimetres" || word == "decimeters")
        return LengthUnit::Decimetre;
    if (word == "metre" || word == "meter" || word == "metres" || word == "meters") return LengthUnit::Metre;
    return parseLengthUnit(word);
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

std::string formatExact(double value) {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (ec != std::errc()) return "?";
    return std::string(buffer, end);
}

}  // namespace planner::io::detail
