#pragma once
// Every parameter of fat grafting, written once (planner/sdk/parameter_table.h): applyParameters,
// toJson, the params.set schema, params.table (the panel's form), the CLI's parameter flags and
// docs/PARAMETERS.md all come from this table; the defaults from Parameters{}.
#include "logic/parameters.h"
#include "planner/sdk/parameter_table.h"

namespace planner::fat_grafting {

const sdk::ParameterTable<Parameters>& parameterTable();

}  // namespace planner::fat_grafting
