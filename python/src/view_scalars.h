#pragma once
// The per-vertex values a module hands the view for a result model (its view.show "scalars"),
// read with the host core's one parser: a run's displacement or distance, as the desktop colours it.
#include <string>
#include <vector>

#include "planner/json.h"

namespace planner::python {

// The values of the last well-formed view.show whose scalars are for `modelId`; empty if none.
std::vector<double> shownScalars(const std::vector<Json>& events, const std::string& modelId);

}  // namespace planner::python
