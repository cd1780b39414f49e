#pragma once
// The flags of `planner-cli run compare`, each with its unit, range and default: the one table
// behind cli.plan's flag check, `--help` and `--xml` (see planner/sdk/cli_flags.h).
#include <vector>

#include "planner/json.h"
#include "planner/sdk/cli_flags.h"

namespace planner::compare {

const std::vector<sdk::CliFlag>& cliFlags();
// What the `cli.flags` command returns.
Json cliFlagsDescription();

}  // namespace planner::compare
