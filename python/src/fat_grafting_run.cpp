#include "fat_grafting_run.h"

#include "errors.h"
#include "logic/cli_flags.h"
#include "logic/cli_plan.h"
#include "logic/export_writer.h"
#include "logic/fat_grafting_logic.h"
#include "mm_frame.h"
#include "module_call.h"
#include "view_scalars.h"
#include "planner/io/provenance.h"
#include "planner/units.h"

namespace planner::python {

const std::vector<sdk::CliFlag>& fatGraftingFlags() { return fat_grafting::cliFlags(); }

FatGraftingOutcome runFatGrafting(const FatGraftingRun& run, const EmbeddedHost::InterruptCheck& interrupted) {
    Json params;
    try {
        params = fat_grafting::cliParameters(run.flags);  // the CLI's check and message, before any work
    } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
    }
    EmbeddedHost host;
    fat_grafting::FatGraftingLogic logic(host);  // destroyed first: it cancels and joins its worker
    const std::string modelId = host.addModel("model", run.meshDm, Json::object());
    callModule(logic, host, "select_model", {{"model_id", modelId}});
    Json inputs = Json::object();
    if (!run.modelInput.is_null()) inputs["model"] = run.modelInput;
    if (!run.markersPath.empty()) {
        Json args{{"path", run.markersPath}};
        if (!run.markup.empty()) args["markup"] = run.markup;
        const Json loaded = callModule(logic, host, "markers.load", args);
        // report.json's inputs.markers, as the logic keeps them for its export
        inputs["markers"] = io::describeInputFile(run.markersPath);
        if (!loaded.value("markup", std::string()).empty()) inputs["markers"]["markup"] = loaded["markup"];
    } else {
        for (const Vec3& p : run.markersMm)
            callModule(logic, host, "markers.add", {{"position", positionJson(p * kDmPerMm)}});
        inputs["markers"] = {{"source", "array"}, {"count", run.markersMm.size()}};
    }
    callModule(logic, host, "params.set", params);
    callModule(logic, host, "region.confirm");
    host.waitFor("region.ready", interrupted);
    callModule(logic, host, "simulate.start");
    const Json done = host.waitFor("completed", interrupted);

    FatGraftingOutcome out;
    const std::string resultId = done.value("result_model_id", std::string());
    out.meshDm = host.model(resultId).mesh;
    out.report = fat_grafting::reportForExport(callModule(logic, host, "result")["report"], LengthUnit::Millimetre, 1.0,
                                               inputs);
    // The per-vertex displacement the module hands the view (its "view.show" event).
    out.signedDisplacementMm = shownScalars(host.events(), resultId);
    if (out.signedDisplacementMm.size() != static_cast<std::size_t>(out.meshDm.vertexCount()))
        out.signedDisplacementMm.assign(static_cast<std::size_t>(out.meshDm.vertexCount()), 0.0);
    out.warnings = host.warnings();
    return out;
}

}  // namespace planner::python
