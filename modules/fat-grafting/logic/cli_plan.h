#pragma once
// `planner-cli run fat-grafting --model FILE [--units mm|cm|dm|m] [--scale S] --markers FILE.mrk.json
//  --volume-cm3 V [--closing fan|double-layer] [--solver NAME] [--gravity on|off] [--density KG_M3]
//  [--stiffness N_PER_M] [--damping D] [--tolerance T] [--time-budget-s S] [--max-iterations N]
//  [--target-edge-mm E] ... --out DIR [--force]`
// becomes a script of this module's own commands (the ones the panels use): export.check first
// (a bad --out fails before any work), then load, markers, parameters, region, simulation, export.
#include "planner/json.h"

namespace planner::fat_grafting {

// `flags` maps flag names (without "--") to strings. Throws std::invalid_argument for a missing
// required flag, an unknown one, or a value that is not one (every parameter is checked here,
// strictly: decimal, whole-string, in range; counts as whole numbers).
Json cliPlan(const Json& flags);

// The params.set keys of the flags that set a parameter (the others are skipped), each value
// checked on its own as cliPlan checks it; throws std::invalid_argument with the CLI's message
// ("--density must be ..."; an unknown flag too). The Python binding's keyword arguments.
Json cliParameters(const Json& flags);

}  // namespace planner::fat_grafting
