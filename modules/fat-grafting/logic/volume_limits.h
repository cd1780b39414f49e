#pragma once
// What volume a prepared region can plausibly give (liposuction), checked before a run so that
// an impossible request is refused with a reason instead of solved into nonsense.
#include <string>

#include "logic/parameters.h"
#include "logic/prepared_region.h"

namespace planner::fat_grafting {

// The fraction of the soft tissue under the outline that liposuction may remove at most.
constexpr double kMaxRemovedTissueFraction = 0.5;

// Empty when params.volumeCm3 is plausible for `prepared`; otherwise the surgeon's message.
std::string volumeProblem(const PreparedRegion& prepared, const Parameters& params);

}  // namespace planner::fat_grafting
