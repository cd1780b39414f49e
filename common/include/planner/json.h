#pragma once
// The project's JSON value. Modules and tools use planner::Json and never name the
// third-party library behind it, so it can be swapped in one place.
#include <nlohmann/json.hpp>

namespace planner {
using Json = nlohmann::json;
}
