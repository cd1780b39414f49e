#include "logic/suggested_volume.h"

#include <cmath>
#include <stdexcept>

namespace planner::fat_grafting {

std::optional<SuggestedVolume> suggestedVolumeFrom(const Json& event) {
    if (!event.is_object() || event.value("type", "") != "volume.suggested" || event.value("for_module", "") != "fat-grafting")
        return std::nullopt;
    if (!event.contains("volume_cm3") || !event["volume_cm3"].is_number())
        throw std::invalid_argument("a suggested volume needs \"volume_cm3\" (a number)");
    SuggestedVolume s;
    s.volumeCm3 = event["volume_cm3"].get<double>();
    if (!std::isfinite(s.volumeCm3) || s.volumeCm3 <= 0)
        throw std::invalid_argument("a suggested volume must be a positive number of cm³");
    s.fromModule = event.contains("from_module") && event["from_module"].is_string() ? event["from_module"].get<std::string>() : "";
    s.modelId = event.contains("model_id") && event["model_id"].is_string() ? event["model_id"].get<std::string>() : "";
    return s;
}

Json toJson(const SuggestedVolume& s) {
    return Json{{"volume_cm3", s.volumeCm3},
                {"from_module", s.fromModule.empty() ? Json(nullptr) : Json(s.fromModule)},
                {"model_id", s.modelId.empty() ? Json(nullptr) : Json(s.modelId)}};
}

}  // namespace planner::fat_grafting
