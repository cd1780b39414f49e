#pragma once
// `planner-cli run MODULE --xml`: the module's flag table (cli.flags) as a 3D Slicer Execution
// Model description, so Slicer runs planner-cli as a CLI module: models as <geometry
// type="model">, markups as <pointfile> (LPS), numbers with their constraints, choices as
// string-enumerations, the output folder, the returned values (channel output, written with
// --returnparameterfile) and a hidden --progress slicer (Slicer's <filter-progress> lines).
// Pure: no I/O.
#include <string>

#include "planner/json.h"

namespace planner::cli {

std::string moduleSemXml(const Json& description, const std::string& version);

// The returned values as Slicer reads a return-parameter file: "name = value" lines, values
// from `report` (the export's) by each return's report_key; a missing one is left out.
std::string returnParameters(const Json& description, const Json& report);

}  // namespace planner::cli
