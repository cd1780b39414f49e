#pragma once
// One fat-grafting run for Python: the commands planner-cli's `run fat-grafting` script sends
// (modules/fat-grafting/logic/cli_plan.cpp), sent in-process to the module's logic, without the
// export. No Python here: it runs with the GIL released.
#include <string>
#include <vector>

#include "embedded_host.h"
#include "planner/json.h"
#include "planner/mesh.h"
#include "planner/sdk/cli_flags.h"

namespace planner::python {

struct FatGraftingRun {
    TriMesh meshDm;               // the model, decimetres (V #V x 3, F #F x 3)
    Json modelInput;              // report.json's inputs.model
    std::vector<Vec3> markersMm;  // #M, the model's frame; or, when markersPath is set, read from it
    std::string markersPath;      // a .mrk.json (planner-cli's --markers)
    std::string markup;           // --markup: which markup of that file ("" = the only one)
    Json flags = Json::object();  // planner-cli flag name -> value, as typed ("volume-cm3": "10", ...)
};

struct FatGraftingOutcome {
    TriMesh meshDm;                           // the result (the region refined: more vertices)
    std::vector<double> signedDisplacementMm; // #V of meshDm, + outward
    Json report;                              // as report.json (result in mm, scale 1)
    std::vector<std::string> warnings;
};

// The module's flag table (modules/fat-grafting/logic/cli_flags.cpp).
const std::vector<sdk::CliFlag>& fatGraftingFlags();

// Throws InputError with planner-cli's message for everything it refuses (std::invalid_argument
// from the flag check too), Interrupted when `interrupted()` says so.
FatGraftingOutcome runFatGrafting(const FatGraftingRun& run, const EmbeddedHost::InterruptCheck& interrupted);

}  // namespace planner::python
