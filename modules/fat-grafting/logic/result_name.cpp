#include "logic/result_name.h"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace planner::fat_grafting {

std::string resultName(const std::string& modelName, double volumeCm3, int run, const std::string& clock) {
    char volume[32];
    std::snprintf(volume, sizeof volume, "%g", std::abs(volumeCm3));
    // Liposuction: "− 3 cm³", never "+ -3 cm³".
    std::string name = modelName + (volumeCm3 < 0 ? " − " : " + ") + volume + " cm³ · run " + std::to_string(run);
    if (!clock.empty()) name += " · " + clock;
    return name;
}

std::string localClockHHMM() {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    if (!::localtime_r(&now, &local)) return {};
    char text[8];
    std::strftime(text, sizeof text, "%H:%M", &local);
    return text;
}

}  // namespace planner::fat_grafting
