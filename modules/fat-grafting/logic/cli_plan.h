#pragma once
// `planner-cli run fat-grafting --model FILE [--units mm|cm|dm|m] [--scale S] --markers FILE.mrk.json
//  --volume-cm3 V [--closing fan|double-layer] [--solver NAME] [--gravity on|off] [--density KG_M3]
//  [--stiffness N_PER_M] [--damping D] [--tolerance T] [--time-budget-s S] [--target-edge-mm E] --out DIR`
// becomes a script of this module's own commands (the ones the panels use).
#include "planner/json.h"

namespace planner::fat_grafting {

// `flags` maps flag names (without "--") to strings. Throws std::invalid_argument for a missing
// required flag or an unknown one.
Json cliPlan(const Json& flags);

}  // namespace planner::fat_grafting
