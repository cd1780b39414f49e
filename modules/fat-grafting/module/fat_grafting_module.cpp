// The fat-grafting module library: the SDK's Module around FatGraftingLogic.
#include "logic/fat_grafting_logic.h"
#include "planner/sdk/logic_host.h"
#include "planner/sdk/module.h"

namespace {

// The logic's commands over the SDK's host (planner/sdk/logic_host.h); a UserError is a
// std::runtime_error, which the SDK replies as the command's error message.
using FatGraftingModule = planner::sdk::LogicModule<planner::fat_grafting::FatGraftingLogic>;

}  // namespace

PLANNER_MODULE(FatGraftingModule, "Fat grafting",
               "1.0.0", "Simulates fat-tissue grafting in a marked face region (4 steps).", "fat-grafting/web")
