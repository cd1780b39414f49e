#pragma once
// The module's parameters, each written once (planner/sdk/parameter_table.h): from the table come
// params.set's check, params.table (the panel's form), the CLI flag and its --help line. The
// defaults are Parameters{}'s.
#include "planner/sdk/parameter_table.h"

namespace planner::tmpl_module {

struct Parameters {
    double scale = 2.0;  // what compute multiplies by
};

const sdk::ParameterTable<Parameters>& parameterTable();

}  // namespace planner::tmpl_module
