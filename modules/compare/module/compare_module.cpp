// The compare module library: the SDK's Module around CompareLogic.
#include "logic/compare_logic.h"
#include "planner/sdk/logic_host.h"
#include "planner/sdk/module.h"

namespace {

// The logic's commands over the SDK's host (planner/sdk/logic_host.h); a UserError is a
// std::runtime_error, which the SDK replies as the command's error message.
using CompareModule = planner::sdk::LogicModule<planner::compare::CompareLogic>;

}  // namespace

PLANNER_MODULE(CompareModule, "Compare",
               "0.1.0", "Compares two face scans (or one with its mirror image): alignment, distance map, volume between.",
               "compare/web")
