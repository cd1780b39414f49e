#pragma once
// `planner-cli run compare --a FILE [--b FILE | --mirror] [--units mm|cm|dm|m] [--scale S]
//  [--markers F.mrk.json] [--align icp|landmarks|landmarks+icp|none] [--landmarks-a F --landmarks-b F]
//  [--injected-cm3 V] [--keep-fraction F] [--exclude-margin-mm M] [--range-mm R] --out DIR [--force]`
// becomes a script of this module's own commands (the ones the panel uses): export.check first
// (a bad --out fails before any work), then load both, select, markers, landmarks, parameters,
// the comparison, export.
#include "planner/json.h"

namespace planner::compare {

// `flags` maps flag names (without "--") to strings. Throws std::invalid_argument for a missing
// required flag, an unknown one, a value that is not one, or flags that contradict each other.
Json cliPlan(const Json& flags);

// The params.set keys of the flags that set a parameter (not --mirror, a switch; the others are
// skipped), checked by applyParameters; throws std::invalid_argument with the CLI's message
// ("--keep-fraction must ..."). The Python binding's keyword arguments.
Json cliParameters(const Json& flags);

}  // namespace planner::compare
