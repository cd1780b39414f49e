#pragma once
// One comparison for Python: the commands planner-cli's `run compare` script sends
// (modules/compare/logic/cli_plan.cpp), sent in-process to the module's logic, without the
// export. No Python here: it runs with the GIL released.
#include <string>
#include <vector>

#include "embedded_host.h"
#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/sdk/cli_flags.h"

namespace planner::python {

struct CompareRun {
    TriMesh aDm, bDm;             // decimetres; bDm empty: A against its own mirror image (--mirror)
    Json aInput, bInput;          // report.json's inputs.a, inputs.b
    std::vector<Vec3> outlineMm;  // the outline on A (may be empty: everywhere)
    std::vector<Vec3> landmarksAMm, landmarksBMm;  // for align landmarks / landmarks+icp
    Json flags = Json::object();  // planner-cli flag name -> value, as typed ("keep-fraction": "0.9", ...)
};

struct CompareOutcome {
    TriMesh meshDm;                  // B aligned onto A (or A's mirror image), decimetres
    std::vector<double> distanceMm;  // #V of meshDm: signed distance to A, > 0 outside A
    Json report;                     // as report.json (files in mm, scale 1)
    std::vector<std::string> warnings;
};

// The module's flag table (modules/compare/logic/cli_flags.cpp).
const std::vector<sdk::CliFlag>& compareFlags();

// Throws InputError with planner-cli's message for everything it refuses, Interrupted when
// `interrupted()` says so.
CompareOutcome runCompare(const CompareRun& run, const EmbeddedHost::InterruptCheck& interrupted);

}  // namespace planner::python
