#pragma once
// A volume another module suggests for the graft (compare's mirror: the deficit on the affected
// side), as the host hands it over: its "host.event" command with the event the other module
// posted ({"type": "volume.suggested", "for_module": "fat-grafting", "volume_cm3": 9.8,
// "model_id": ..., "from_module": "compare"}). No module links another; the host routes.
#include <optional>
#include <string>

#include "planner/json.h"

namespace planner::fat_grafting {

struct SuggestedVolume {
    double volumeCm3 = 0;
    std::string fromModule;  // "compare"
    std::string modelId;     // the model it was measured on ("" when not said)
};

// The suggestion in `event`, or nullopt when the event is not one for this module (another
// type, another addressee). Throws std::invalid_argument for a suggestion without a finite
// positive volume.
std::optional<SuggestedVolume> suggestedVolumeFrom(const Json& event);

// {volume_cm3, from_module, model_id} for the state and the panel.
Json toJson(const SuggestedVolume& s);

}  // namespace planner::fat_grafting
