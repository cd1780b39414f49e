#include "compare_run.h"

#include "errors.h"
#include "logic/cli_flags.h"
#include "logic/cli_plan.h"
#include "logic/compare_logic.h"
#include "logic/export_files.h"
#include "mm_frame.h"
#include "module_call.h"
#include "view_scalars.h"

namespace planner::python {
namespace {

Json positionsJsonDm(const std::vector<Vec3>& mm) {
    Json out = Json::array();
    for (const Vec3& p : mm) out.push_back(positionJson(p * kDmPerMm));
    return out;
}

}  // namespace

const std::vector<sdk::CliFlag>& compareFlags() { return compare::cliFlags(); }

CompareOutcome runCompare(const CompareRun& run, const EmbeddedHost::InterruptCheck& interrupted) {
    Json params;
    try {
        params = compare::cliParameters(run.flags);  // the CLI's check and message, before any work
    } catch (const std::invalid_argument& e) {
        throw InputError(e.what());
    }
    const bool mirror = run.bDm.empty();
    params["mirror"] = mirror;
    EmbeddedHost host;
    compare::CompareLogic logic(host);  // destroyed first: it cancels and joins its worker
    Json select{{"a", host.addModel("a", run.aDm, Json::object())}};
    if (!mirror) select["b"] = host.addModel("b", run.bDm, Json::object());
    callModule(logic, host, "select", select);
    Json inputs = Json::object();
    if (!run.aInput.is_null()) inputs["a"] = run.aInput;
    if (!mirror && !run.bInput.is_null()) inputs["b"] = run.bInput;
    if (!run.outlineMm.empty()) callModule(logic, host, "markers.set", {{"positions", positionsJsonDm(run.outlineMm)}});
    if (!run.landmarksAMm.empty() || !run.landmarksBMm.empty()) {
        callModule(logic, host, "landmarks.set", {{"model", "a"}, {"positions", positionsJsonDm(run.landmarksAMm)}});
        callModule(logic, host, "landmarks.set", {{"model", "b"}, {"positions", positionsJsonDm(run.landmarksBMm)}});
    }
    callModule(logic, host, "params.set", params);
    callModule(logic, host, "compare.start");
    const Json done = host.waitFor("completed", interrupted);

    CompareOutcome out;
    const std::string resultId = done.value("result_model_id", std::string());
    out.meshDm = host.model(resultId).mesh;
    out.report = compare::reportForExport(callModule(logic, host, "result")["report"], LengthUnit::Millimetre, 1.0, inputs);
    // The signed distance the module hands the view (its "view.show" event).
    out.distanceMm = shownScalars(host.events(), resultId);
    if (out.distanceMm.size() != static_cast<std::size_t>(out.meshDm.vertexCount()))
        throw InputError("internal error: the comparison gave no distance per vertex");
    out.warnings = host.warnings();
    return out;
}

}  // namespace planner::python
