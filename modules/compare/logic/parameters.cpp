#include "logic/parameters.h"

#include "logic/parameter_table.h"

namespace planner::compare {

Json parameterSchema() { return parameterTable().schema(); }

Json toJson(const Parameters& p) { return parameterTable().toJson(p); }

Parameters applyParameters(Parameters p, const Json& changes) { return parameterTable().apply(p, changes); }

}  // namespace planner::compare
