#pragma once
// `planner-cli run MODULE --help`: the module's flag table (its `cli.flags` command, see
// planner/sdk/cli_flags.h) as text for a person. Pure: no I/O.
#include <string>

#include "planner/json.h"

namespace planner::cli {

// What the exit codes mean, as --help and the top-level usage print it.
extern const char* const kExitCodesText;

// `description` is what cli.flags returns: {module, title, description, flags: [...]}.
std::string moduleHelpText(const Json& description);

}  // namespace planner::cli
