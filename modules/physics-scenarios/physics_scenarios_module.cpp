// The "physics-scenarios" module: the source system's example scenes through the module ABI.
#include <string>

#include "planner/parse_number.h"
#include "planner/sdk/module.h"
#include "planner/sdk/module_state.h"
#include "planner/sdk/view_events.h"
#include "scenario_models.h"
#include "scenario_runner.h"

namespace {

using planner::Json;
using planner::sdk::CommandError;
namespace physics = planner::physics;
namespace scenarios = planner::scenarios;
namespace sdk = planner::sdk;

class PhysicsScenariosModule final : public planner::sdk::Module {
public:
    static constexpr const char* kId = "physics-scenarios";
    explicit PhysicsScenariosModule(planner::sdk::Host host) : Module(std::move(host)) {}
    ~PhysicsScenariosModule() override { runner_.cancel(); }

    Json commands() const override {
        return Json::array({
            {{"name", "state"}, {"description", "idle or running, and the last report"}},
            {{"name", "scenarios.list"}, {"description", "the scenes that can run"}},
            {{"name", "scenario.run"},
             {"description", "runs a scene on a worker thread; events 'progress' then 'completed'"},
             {"args", {{"scenario", "particle-box | falling-ball | cloths-and-balls"}, {"steps", "number of time steps"},
                       {"add_models", "add the final state to the model store (default true)"}}}},
            {{"name", "scenario.cancel"}, {"description", "stops the running scene at once"}},
            {{"name", "result"}, {"description", "the last report"}},
            {{"name", "cli.plan"}, {"description", "planner-cli run physics-scenarios --scenario NAME [--steps N]"}},
        });
    }

    Json call(const std::string& method, const Json& args) override {
        if (method == "state") return sdk::toJson(state(runner_.running() ? "PROCESS" : "READY"));
        if (method == "scenarios.list") return Json::array({"particle-box", "falling-ball", "cloths-and-balls"});
        if (method == "scenario.run") return run(args);
        if (method == "scenario.cancel") {
            runner_.cancel();
            return Json{{"cancelled", true}};
        }
        if (method == "result") return last_;
        if (method == "cli.plan") return plan(args.value("flags", Json::object()));
        throw CommandError("unknown command '" + method + "'");
    }

private:
    // The `state` command's answer and event (one shape: planner/sdk/module_state.h).
    sdk::ModuleState state(const char* name) const { return {name, Json{{"last", last_}}}; }

    Json run(const Json& args) {
        physics::ScenarioKind kind{};
        const std::string name = args.value("scenario", "");
        if (!physics::parseScenarioKind(name, kind))
            throw CommandError("unknown scenario '" + name + "' (particle-box, falling-ball or cloths-and-balls)");
        const int steps = args.value("steps", 300);
        if (steps < 1 || steps > 1000000) throw CommandError("steps must be between 1 and 1000000");
        const bool addModels = args.value("add_models", true);
        if (runner_.running()) throw CommandError("a scene is already running: cancel it first");
        runner_.start(
            kind, steps,
            [this](int step, int total, const physics::ScenarioStats& stats) {
                host().postEvent({{"type", "progress"}, {"fraction", double(step) / total}, {"step", step},
                                  {"energy_j", stats.energy}, {"finite", stats.finite}});
            },
            [this, addModels](scenarios::RunReport report) {
                // The store is main-thread only: hand the finished scene over.
                runOnMainThread([this, addModels, report = std::move(report)] { finish(report, addModels); });
            });
        host().postEvent(sdk::stateEvent(state("PROCESS")));
        return Json{{"started", name}, {"steps", steps}};
    }

    void finish(const scenarios::RunReport& report, bool addModels) {
        runner_.join();
        last_ = scenarios::toJson(report);
        if (addModels && !report.cancelled) {
            Json ids = Json::array();
            const std::string base = physics::scenarioName(report.kind);
            for (size_t m = 0; m < report.meshes.size(); ++m) {
                if (report.meshes[m].F.rows() == 0) continue;
                ids.push_back(host().addModel(base + " mesh " + std::to_string(m + 1), scenarios::toDecimetres(report.meshes[m]),
                                              Json{{"scenario", base}}));
            }
            if (report.particles.rows() > 0)
                ids.push_back(host().addModel(base + " particles", scenarios::particlesAsMesh(report.particles, report.particleRadius),
                                              Json{{"scenario", base}}));
            last_["model_ids"] = ids;
            host().postEvent(sdk::toJson(sdk::ViewShow{ids.get<std::vector<std::string>>(), false, {}}));
        }
        host().postEvent(sdk::stateEvent(state("READY")));
        host().postEvent(Json{{"type", report.cancelled ? "cancelled" : "completed"}, {"report", last_}});
    }

    static Json plan(const Json& flags) {
        for (auto it = flags.begin(); it != flags.end(); ++it)
            if (it.key() != "scenario" && it.key() != "steps")
                throw CommandError("unknown flag --" + it.key() + " (physics-scenarios takes --scenario and --steps)");
        const Json name = flags.value("scenario", Json());
        const std::string scenario = name.is_string() ? name.get<std::string>() : "";
        if (scenario.empty()) throw CommandError("--scenario is required (particle-box, falling-ball or cloths-and-balls)");
        long long steps = 300;
        if (flags.contains("steps")) {
            // Whole, decimal and in the range scenario.run accepts: "2.9", "10abc" and "1e12" are refused.
            try {
                steps = planner::parseInteger(flags["steps"].is_string() ? flags["steps"].get<std::string>()
                                                                         : flags["steps"].dump(),
                                              "--steps", 1, 1000000);
            } catch (const planner::NumberError& e) {
                throw CommandError(e.what());
            }
        }
        return Json{{"steps", Json::array({
            {{"call", "scenario.run"}, {"args", {{"scenario", scenario}, {"steps", steps}, {"add_models", false}}}},
            {{"wait_for", "completed"}, {"timeout_s", 3600}, {"fail_on", Json::array({"error", "cancelled"})}},
            {{"call", "result"}, {"print", true}},
        })}};
    }

    scenarios::ScenarioRunner runner_;
    Json last_ = Json::object();
};

}  // namespace

PLANNER_MODULE(PhysicsScenariosModule, "Physics scenarios", "1.0.0",
               "The source system's example scenes: particles in a box, a falling ball, cloths with balls", nullptr)
