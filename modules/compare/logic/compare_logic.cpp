#include "logic/compare_logic.h"

#include <cstdio>
#include <functional>

#include "logic/cli_flags.h"
#include "logic/cli_plan.h"
#include "logic/export_files.h"
#include "logic/parameter_table.h"
#include "logic/session_result.h"
#include "planner/geometry/markups.h"
#include "planner/io/provenance.h"
#include "planner/sdk/error_boundary.h"
#include "planner/sdk/logic_commands.h"
#include "planner/sdk/view_events.h"
#include "planner/units.h"

namespace planner::compare {
namespace {

constexpr int kExitNotConverged = 3;
constexpr int kExitInternal = 4;

Vec3 positionOf(const Json& p) {
    if (!p.is_array() || p.size() != 3) throw UserError("a position must be [x, y, z] in decimetres");
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
        if (!p[k].is_number()) throw UserError("a position must be three numbers");
        v[k] = p[k].get<double>();
    }
    if (!v.allFinite()) throw UserError("a position must be three finite numbers");
    return v;
}

using sdk::pointsJson;

// The points of a markups file (the markup `choice` names, see markups.h), in dm; what reading
// left out (undefined points) goes to `log`.
std::vector<Vec3> readPointsMm(const std::string& path, const std::string& choice,
                               const std::function<void(const std::string&)>& log) {
    const geometry::Markups markups = geometry::readMarkups(path, geometry::markupsChoiceFrom(choice));
    for (const auto& note : markups.notes) log(path + ": " + note);
    std::vector<Vec3> out;
    for (const auto& p : markups.points) out.push_back(p.positionMm * kDmPerMm);
    return out;
}

}  // namespace

CompareLogic::CompareLogic(LogicHost& host) : host_(host) {}

CompareLogic::~CompareLogic() {
    worker_.stopAndJoin();
    alive_.reset();
}

Json CompareLogic::commands() const {
    return Json::array({
        sdk::commandEntry("state", "everything the panel needs to redraw: {step, busy, a, b, outline, landmarks_a, landmarks_b, "
                                   "parameters, progress, report, result_model_id, error}"),
        sdk::commandEntry("cli.plan", "the script planner-cli runs for `planner-cli run compare --flags`",
            {{"flags", "{a, b, mirror, units, scale, markers, align, landmarks-a, landmarks-b, injected-cm3, "
                       "keep-fraction, exclude-margin-mm, range-mm, max-iterations, out, force} as strings"}}),
        sdk::commandEntry("cli.flags", "the flags of `planner-cli run compare` with units, ranges and defaults (for --help, --xml)"),
        sdk::commandEntry("models.list", "step 1: the models of the store [{id, name, vertex_count, triangle_count}]"),
        sdk::commandEntry("select", "step 1: the reference model A (pre-op) and the compared model B (post-op; omit it to mirror A)",
            {{"a", "model id"}, {"b", "model id, optional"}}),
        sdk::commandEntry("markers.add", "step 2: add an outline marker on A (a pick)", {{"position", "[x,y,z] dm"}}),
        sdk::commandEntry("markers.set", "step 2: replace the outline markers", {{"positions", "[[x,y,z] dm, ...]"}}),
        sdk::commandEntry("markers.load", "step 2: the outline from a 3D Slicer .mrk.json (mm, A's file frame)", {{"path", "file"}}),
        sdk::commandEntry("markers.clear", "step 2: no outline (compare everywhere)"),
        sdk::commandEntry("landmarks.set", "step 2: landmark pairs for the alignment", {{"model", "a|b"}, {"positions", "[[x,y,z] dm, ...]"}}),
        sdk::commandEntry("landmarks.load", "step 2: landmarks from a .mrk.json (mm, that model's file frame)", {{"model", "a|b"}, {"path", "file"}}),
        sdk::commandEntry("params.get", "step 3: the parameters"),
        sdk::commandEntry("params.table", "every parameter with its kind, unit, range, step, choices, default, label, help "
                                          "and group: what the panel builds its form from"),
        sdk::commandEntry("params.set", "step 3: set parameters (any subset)", parameterSchema()),
        sdk::commandEntry("compare.start", "leave step 3: the worker aligns and measures; events progress, completed or error"),
        sdk::commandEntry("compare.cancel", "interrupt the computation; returns at once, nothing is kept"),
        sdk::commandEntry("step.go", "show another step (one that is enabled)", {{"step", "1..4"}}),
        sdk::commandEntry("result", "step 4: the report (distances in mm, volumes in cm³, alignment residuals)"),
        sdk::commandEntry("export", "step 4: write compared.ply (or \"format\"; the distance as vertex quality / point scalars), "
                                    "distances.csv, report.json, export-manifest.json",
                          {{"out", "folder"}, {"force", "optional boolean"},
                           {"format", "optional: ply (the default) | stl | obj | vtk | vtp | input (A's format)"}}),
        sdk::commandEntry("export.check", "what export would refuse, checked before any work", {{"out", "folder"}, {"force", "optional boolean"}}),
        sdk::commandEntry("session.save", "what a saved session needs to continue: the models, the outline, the landmarks, the parameters "
                                          "and the result (its model id, report and per-vertex distances: session_result.h)"),
        sdk::commandEntry("session.load", "continue a saved session (the output of session.save); a saved result comes back on its model "
                                          "(step 4, view.show, event session.restored {restored, result_model_id, message})",
            {{"version", "1"}, {"a", "model id"}, {"b", "model id or null"}, {"outline", "[[x,y,z] dm]"},
             {"landmarks_a", "[[x,y,z] dm]"}, {"landmarks_b", "[[x,y,z] dm]"}, {"parameters", "object"},
             {"result", "object or null"}}),
    });
}

Json CompareLogic::call(const std::string& method, const Json& argsIn) {
    const Json args = argsIn.is_object() ? argsIn : Json::object();
    return sdk::callBehindErrorBoundary(kModuleId, method, host_, [&]() -> std::optional<Json> {
        if (method == "state") return stateJson();
        if (method == "cli.plan") return cliPlan(args.contains("flags") ? args["flags"] : Json::object());
        if (method == "cli.flags") return cliFlagsDescription();
        if (method == "models.list") return sdk::modelListJson(host_);
        if (method == "select") return select(args);
        if (method.rfind("markers.", 0) == 0 || method.rfind("landmarks.", 0) == 0) return pointsCommand(method, args);
        if (method == "params.get") return toJson(params_);
        if (method == "params.table") return parameterTable().describe("compare");
        if (method == "params.set") {
            requireIdle("change the parameters");
            params_ = applyParameters(params_, args);
            dropResult();
            postState();
            return toJson(params_);
        }
        if (method == "compare.start") return start();
        if (method == "compare.cancel") return cancel();
        if (method == "step.go") {
            requireIdle("change the step");
            if (!args.contains("step") || !args["step"].is_number_integer()) throw UserError("\"step\" must be 1..4");
            const int s = args["step"].get<int>();
            const int max = !a_ ? 1 : !result_ ? 3 : 4;
            if (s < 1 || s > max) throw UserError("step " + std::to_string(s) + " is not available yet");
            step_ = s;
            postPickMode();
            postState();
            return stateJson();
        }
        if (method == "result") {
            if (!result_) throw UserError("there is no result yet: run the comparison (step 3) first");
            return Json{{"report", result_->report}, {"result_model_id", resultModelId_}};
        }
        if (method == "export") return exportResult(args);
        if (method == "session.save") return saveSession();
        if (method == "session.load") return loadSession(args);
        if (method == "export.check") return checkExportTarget(sdk::requiredStringArg(args, "out"), sdk::optionalBoolArg(args, "force"));
        return std::nullopt;
    });
}

Json CompareLogic::stateJson() const { return sdk::toJson(moduleState()); }

sdk::ModuleState CompareLogic::moduleState() const {
    auto model = [](const std::optional<Picked>& m) { return m ? Json{{"id", m->id}, {"name", m->name}} : Json(nullptr); };
    Json enabled = Json::array();
    const int max = !a_ ? 1 : !result_ ? 3 : 4;
    for (int k = 1; k <= 4; ++k) enabled.push_back(!busy_ && k <= max);
    Json out{{"step", step_},
             {"steps_enabled", enabled},
             {"busy", busy_},
             {"a", model(a_)},
             {"b", model(b_)},
             {"outline", pointsJson(outline_)},
             {"landmarks_a", pointsJson(landmarksA_)},
             {"landmarks_b", pointsJson(landmarksB_)},
             {"parameters", toJson(params_)},
             {"report", result_ ? result_->report : Json(nullptr)},
             {"result_model_id", resultModelId_.empty() ? Json(nullptr) : Json(resultModelId_)},
             {"error", lastError_.empty() ? Json(nullptr) : Json(lastError_)}};
    std::lock_guard<std::mutex> lock(jobMutex_);
    out["progress"] = busy_ ? progress_ : Json(nullptr);
    return sdk::ModuleState{busy_ ? "PROCESS" : !a_ ? "NULL" : "READY", std::move(out)};
}

void CompareLogic::postState() {
    host_.postEvent(sdk::stateEvent(moduleState()));
}

void CompareLogic::postOverlay() {
    if (!a_) return;
    sdk::ViewOverlay overlay;
    overlay.modelId = a_->id;
    overlay.points = outline_;
    overlay.polyline = outline_;
    host_.postEvent(sdk::toJson(overlay));
}

void CompareLogic::postPickMode() {
    // Clicks place outline markers on A only on step 2 while idle; elsewhere a drag rotates the view.
    const std::string want = (!busy_ && step_ == 2 && a_) ? a_->id : std::string();
    if (want == pickModelId_) return;
    pickModelId_ = want;
    host_.postEvent(sdk::toJson(want.empty() ? sdk::ViewPick{} : sdk::ViewPick{want, "markers.add", ""}));
}

void CompareLogic::requireIdle(const char* what) const {
    if (busy_) throw UserError(std::string("cannot ") + what + " while the comparison is running: cancel it first");
}

void CompareLogic::dropResult() {
    result_.reset();
    resultModelId_.clear();
    if (step_ > 3) step_ = 3;
}

Json CompareLogic::select(const Json& args) {
    requireIdle("choose the models");
    auto find = [&](const std::string& id) {
        for (const auto& m : host_.listModels())
            if (m.id == id) {
                if (m.triangleCount == 0) throw UserError("the model \"" + m.name + "\" has no triangles");
                return Picked{m.id, m.name, m.metadata.is_object() ? m.metadata : Json::object()};
            }
        throw UserError("there is no model \"" + id + "\"");
    };
    const Picked a = find(sdk::requiredStringArg(args, "a"));
    std::optional<Picked> b;
    if (args.contains("b") && !args["b"].is_null()) {
        b = find(sdk::requiredStringArg(args, "b"));
        if (b->id == a.id) throw UserError("choose two different models (or leave the second out to mirror the first)");
    }
    if (!a_ || a_->id != a.id) outline_.clear();
    a_ = a;
    b_ = b;
    dropResult();
    lastError_.clear();
    step_ = 2;
    postOverlay();
    postPickMode();
    postState();
    return stateJson();
}

Json CompareLogic::pointsCommand(const std::string& method, const Json& args) {
    requireIdle("edit the points");
    if (!a_) throw UserError("choose the models first (step 1)");
    auto listOf = [&]() -> std::vector<Vec3>& {
        const std::string which = sdk::requiredStringArg(args, "model");
        if (which == "a") return landmarksA_;
        if (which == "b") return landmarksB_;
        throw UserError("\"model\" must be \"a\" or \"b\"");
    };
    auto positions = [&]() {
        if (!args.contains("positions") || !args["positions"].is_array()) throw UserError("\"positions\" must be a list of [x, y, z] (dm)");
        std::vector<Vec3> out;
        for (const Json& p : args["positions"]) out.push_back(positionOf(p));
        return out;
    };
    const auto warn = [this](const std::string& note) { host_.logWarning(note); };
    // Which file the points came from (the report's inputs), until they are set another way.
    const std::string fileKey = method.rfind("markers.", 0) == 0 ? "markers" : "landmarks_" + args.value("model", std::string());
    inputFiles_.erase(fileKey);
    if (method.size() > 5 && method.compare(method.size() - 5, 5, ".load") == 0) {
        Json file = io::describeInputFile(sdk::requiredStringArg(args, "path"));
        if (args.contains("markup")) file["markup"] = args["markup"];
        inputFiles_[fileKey] = file;
    }
    if (method == "markers.add") outline_.push_back(positionOf(args.value("position", Json())));
    else if (method == "markers.set") outline_ = positions();
    else if (method == "markers.load") outline_ = readPointsMm(sdk::requiredStringArg(args, "path"), args.value("markup", std::string()), warn);
    else if (method == "markers.clear") outline_.clear();
    else if (method == "landmarks.set") listOf() = positions();
    else if (method == "landmarks.load") listOf() = readPointsMm(sdk::requiredStringArg(args, "path"), args.value("markup", std::string()), warn);
    else throw UserError("unknown command \"" + method + "\"");
    dropResult();
    postOverlay();
    postState();
    return Json{{"outline", pointsJson(outline_)}, {"landmarks_a", pointsJson(landmarksA_)}, {"landmarks_b", pointsJson(landmarksB_)}};
}

Json CompareLogic::start() {
    requireIdle("start another comparison");
    if (!a_) throw UserError("choose the models first (step 1)");
    if (!b_ && !params_.mirror) throw UserError("choose a second model, or turn on mirroring to compare the first with its mirror image");
    CompareInput in;
    const auto a = host_.getModel(a_->id);
    if (!a) throw UserError("the model \"" + a_->name + "\" is no longer in the store");
    in.aDm = a->mesh;
    if (!params_.mirror) {
        if (!b_) throw UserError("choose a second model");
        const auto b = host_.getModel(b_->id);
        if (!b) throw UserError("the model \"" + b_->name + "\" is no longer in the store");
        in.bDm = b->mesh;
    }
    in.outlineDm = outline_;
    in.landmarksADm = landmarksA_;
    in.landmarksBDm = landmarksB_;
    in.align = params_.align;
    in.mirror = params_.mirror;
    in.mirrorFromLandmarks = params_.mirrorFromLandmarks;
    in.keepFraction = params_.keepFraction;
    in.excludeMarginMm = params_.excludeMarginMm;
    in.maxIterations = params_.maxIterations;
    in.injectedCm3 = params_.injectedCm3;
    in.rangeMm = params_.rangeMm;
    if (in.injectedCm3 > 0 && in.outlineDm.empty())
        throw UserError("the retention needs the graft's outline: place markers on the first model (step 2)");
    dropResult();
    lastError_.clear();
    {
        std::lock_guard<std::mutex> lock(jobMutex_);
        outcome_ = Outcome{};
        progress_ = Json{{"stage", "starting"}, {"fraction", 0.0}};
    }
    busy_ = true;
    postPickMode();
    try {
        worker_.start([this, in = std::move(in)](const std::atomic<bool>& cancelFlag) {
            Outcome o;
            try {
                auto progress = [this](const std::string& stage, double fraction) {
                    const Json p{{"stage", stage}, {"fraction", fraction}};
                    {
                        std::lock_guard<std::mutex> lock(jobMutex_);
                        progress_ = p;
                    }
                    Json event = p;
                    event["type"] = "progress";
                    host_.postEvent(event);
                };
                o.result = std::make_shared<CompareResult>(runCompare(in, cancelFlag, progress));
            } catch (const Cancelled&) {
                o.cancelled = true;
            } catch (const std::exception& e) {
                o.error = sdk::userMessageFor(e, "the comparison", [this](const std::string& d) { host_.logError(d); });
            }
            finishJob(std::move(o));
        }, [this](std::exception_ptr caught) {  // a throw the job's catch let through still ends it
            Outcome o;
            o.error = sdk::userMessageFor(caught, "the comparison", [this](const std::string& d) { host_.logError(d); });
            finishJob(std::move(o));
        });
    } catch (...) {
        busy_ = false;
        throw;
    }
    postState();
    return stateJson();
}

Json CompareLogic::cancel() {
    if (!busy_) throw UserError("nothing is running");
    worker_.requestCancel();
    return Json{{"cancelling", true}};
}

void CompareLogic::finishJob(Outcome outcome) {  // worker thread
    {
        std::lock_guard<std::mutex> lock(jobMutex_);
        outcome_ = std::move(outcome);
    }
    std::weak_ptr<int> alive = alive_;
    host_.runOnMainThread([this, alive]() {
        if (alive.lock()) onJobFinished();
    });
}

void CompareLogic::onJobFinished() {  // main thread
    Outcome o;
    {
        std::lock_guard<std::mutex> lock(jobMutex_);
        o = std::move(outcome_);
        outcome_ = Outcome{};
        progress_ = nullptr;
    }
    busy_ = false;
    if (o.cancelled || worker_.cancelRequested()) {
        host_.postEvent({{"type", "cancelled"}});
    } else if (!o.error.empty() || !o.result) {
        lastError_ = o.error.empty() ? "the comparison failed" : o.error;
        Json event{{"type", "error"}, {"message", lastError_}};
        if (lastError_.rfind("internal error", 0) == 0) event["exit_code"] = kExitInternal;
        host_.postEvent(event);
    } else {
        try {
            const std::string name = (b_ ? b_->name : a_->name + " mirrored") + " compared to " + a_->name;
            Json meta = Json::object();
            if (a_->metadata.contains("source")) meta["source"] = a_->metadata["source"];
            meta["compare"] = Json{{"a", a_->id}, {"b", b_ ? Json(b_->id) : Json(nullptr)}, {"mirror", params_.mirror}};
            resultModelId_ = host_.addModel(name, o.result->bAlignedDm, meta);
            result_ = o.result;
            step_ = 4;
            host_.postEvent({{"type", "completed"}, {"result_model_id", resultModelId_}, {"report", result_->report}});
            postResultView();
            if (params_.mirror && result_->report.contains("deficit_cm3")) {
                // Handed to whoever listens (a fat-grafting panel, a script): the volume to graft.
                host_.postEvent({{"type", "volume.suggested"}, {"for_module", "fat-grafting"},
                                 {"model_id", a_->id}, {"outline", pointsJson(outline_)},
                                 {"volume_cm3", result_->report["deficit_cm3"]}});
            }
        } catch (const std::exception& e) {
            lastError_ = std::string("the result could not be stored: ") + e.what();
            host_.postEvent({{"type", "error"}, {"message", lastError_}});
        }
    }
    postPickMode();
    postState();
}

void CompareLogic::postResultView() {
    // A and the result side by side, the result coloured by its signed distances.
    const Json range = result_->report["distance"]["colour_range_mm"];
    sdk::VertexScalars scalars;
    scalars.modelId = resultModelId_;
    scalars.name = "signed_distance_mm";
    scalars.values = result_->distanceMm;
    scalars.diverging = true;
    if (range.is_array() && range.size() == 2 && range[0].is_number() && range[1].is_number())
        scalars.range = std::make_pair(range[0].get<double>(), range[1].get<double>());
    host_.postEvent(sdk::toJson(sdk::ViewShow{{a_->id, resultModelId_}, true, {std::move(scalars)}}));
}

Json CompareLogic::saveSession() const {
    Json out{{"version", 1},
             {"a", a_ ? Json(a_->id) : Json(nullptr)},
             {"b", b_ ? Json(b_->id) : Json(nullptr)},
             {"outline", pointsJson(outline_)},
             {"landmarks_a", pointsJson(landmarksA_)},
             {"landmarks_b", pointsJson(landmarksB_)},
             {"parameters", toJson(params_)},
             {"input_files", inputFiles_},  // the report's inputs: which files the points came from
             {"result", nullptr}};
    if (result_ && !resultModelId_.empty()) out["result"] = resultToSession(*result_, resultModelId_);
    return out;
}

Json CompareLogic::loadSession(const Json& args) {
    requireIdle("load a session");
    if (args.value("version", 0) != 1) throw UserError("this compare session has another format version (1 is read)");
    auto points = [&](const char* key) {
        std::vector<Vec3> out;
        const Json list = args.value(key, Json::array());
        if (!list.is_array()) throw UserError(std::string("the session's \"") + key + "\" is not a list of positions");
        for (const Json& p : list) out.push_back(positionOf(p));
        return out;
    };
    // Everything is checked before anything changes.
    const Parameters params = applyParameters(Parameters{}, args.value("parameters", Json::object()));
    std::vector<Vec3> outline = points("outline"), la = points("landmarks_a"), lb = points("landmarks_b");
    // The saved result, back on the result model the session holds (nothing to compute again).
    std::shared_ptr<CompareResult> restored;
    std::string restoredId, notRestored;
    const Json saved = args.value("result", Json());
    if (saved.is_object()) {
        try {
            restoredId = saved.at("model_id").get<std::string>();
            const auto model = host_.getModel(restoredId);
            if (!model) throw std::invalid_argument("its model " + restoredId + " is not in the session");
            const Json meta = model->metadata.is_object() ? model->metadata.value("compare", Json()) : Json();
            if (!meta.is_object() || meta.value("a", Json()) != args.value("a", Json()))
                throw std::invalid_argument("the model " + restoredId + " is not this comparison's result");
            restored = std::make_shared<CompareResult>(resultFromSession(saved, model->mesh));
        } catch (const std::exception& e) {
            notRestored = std::string("the saved comparison could not be restored: ") + e.what();
            restored.reset();
        }
    }
    if (args.value("a", Json()).is_string()) {
        Json select{{"a", args["a"]}};
        if (args.value("b", Json()).is_string()) select["b"] = args["b"];
        this->select(select);
    }
    params_ = params;
    outline_ = std::move(outline);
    landmarksA_ = std::move(la);
    landmarksB_ = std::move(lb);
    inputFiles_ = args.value("input_files", Json::object()).is_object() ? args.value("input_files", Json::object()) : Json::object();
    postOverlay();
    if (restored && a_) {
        result_ = restored;
        resultModelId_ = restoredId;
        step_ = 4;
        postPickMode();
        postResultView();
        host_.postEvent({{"type", "session.restored"}, {"restored", true}, {"result_model_id", resultModelId_}});
    } else if (saved.is_object()) {
        if (notRestored.empty()) notRestored = "the saved comparison could not be restored: its first model is not in the session";
        lastError_ = notRestored;
        host_.logWarning(notRestored);
        host_.postEvent({{"type", "session.restored"}, {"restored", false}, {"result_model_id", nullptr}, {"message", notRestored}});
    }
    postState();
    return stateJson();
}

Json CompareLogic::exportResult(const Json& args) {
    requireIdle("export");
    if (!result_) throw UserError("there is no result to export: run the comparison first");
    Json inputs = inputFiles_;
    if (a_) inputs["a"] = io::describeInputModel(a_->metadata.value("source", Json()));
    if (b_) inputs["b"] = io::describeInputModel(b_->metadata.value("source", Json()));
    ExportData data{result_->bAlignedDm, result_->distanceMm, result_->covered, result_->inside, result_->report,
                    a_ ? a_->metadata.value("source", Json()) : Json(), inputs};
    if (args.contains("format") && args["format"].is_string()) data.format = args["format"].get<std::string>();
    Json written = writeExport(sdk::requiredStringArg(args, "out"), data, sdk::optionalBoolArg(args, "force"));
    if (!result_->converged) {
        written["exit_code"] = kExitNotConverged;
        written["exit_reason"] = "the alignment did not converge within its iterations (the export is written; report.json says \"converged\": false)";
    }
    return written;
}

}  // namespace planner::compare
