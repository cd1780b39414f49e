// The "physics-scenarios" module: the source system's example scenes through the module ABI.
#include <memory>
#include <string>

#include "planner/parse_number.h"
#include "planner/sdk/module.h"
#include "planner/sdk/module_state.h"
#include "planner/sdk/view_events.h"
#include "scenario_models.h"
#include "scenario_runner.h"
#include "scene_player.h"
#include "scene_view_events.h"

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
    ~PhysicsScenariosModule() override {
        runner_.cancel();
        player_.reset();  // joins its worker before the host goes
    }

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
            {{"name", "scene.select"},
             {"description", "plays a scene live in the view (paused at time 0): view.scene events, the triangles once, "
                             "then positions per frame the view drew"},
             {"args", {{"scenario", "particle-box | falling-ball | cloths-and-balls"}}}},
            {{"name", "scene.play"}, {"description", "plays in real time times the speed"},
             {"args", {{"for_s", "optional: pauses after this many seconds (event 'scene.paused')"}}}},
            {{"name", "scene.pause"}, {"description", "stops the clock"}},
            {{"name", "scene.step"}, {"description", "pauses and advances one time step"}},
            {{"name", "scene.reset"}, {"description", "the scene built again, paused at time 0"}},
            {{"name", "scene.speed"}, {"description", "simulated seconds per wall second"},
             {"args", {{"factor", "0.05 to 4"}}}},
            {{"name", "scene.state"}, {"description", "the live scene's clock, rates (steps/s, frames drawn/s) and counts"}},
            {{"name", "scene.close"}, {"description", "stops the live scene and gives the view back"}},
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
        if (method.rfind("scene.", 0) == 0) return scene(method, args);
        throw CommandError("unknown command '" + method + "'");
    }

private:
    static physics::ScenarioKind kindFrom(const Json& args) {
        physics::ScenarioKind kind{};
        const Json name = args.value("scenario", Json());
        if (!name.is_string() || !physics::parseScenarioKind(name.get<std::string>(), kind))
            throw CommandError("unknown scenario '" + (name.is_string() ? name.get<std::string>() : name.dump()) +
                               "' (particle-box, falling-ball or cloths-and-balls)");
        return kind;
    }

    // The live scene: the player steps on its own worker; each frame goes to the view from
    // there, and the next one only after the host ran the view's handler (the acknowledgement
    // is queued for the main thread behind the frame's event).
    Json scene(const std::string& method, const Json& args) {
        if (method == "scene.select") {
            const physics::ScenarioKind kind = kindFrom(args);
            if (player_) player_->select(kind);
            else
                player_ = std::make_unique<scenarios::ScenePlayer>(
                    kind,
                    [this](const scenarios::SceneFrame& frame) {
                        host().postEvent(scenarios::sceneFrameEvent(frame));
                        runOnMainThread([this] {
                            if (player_) player_->frameDrawn();
                        });
                    },
                    [this](const scenarios::PlayerStatus& status) {
                        host().postEvent({{"type", "scene.paused"}, {"status", scenarios::statusJson(status)}});
                    });
            return settled();
        }
        if (method == "scene.state") return player_ ? settled() : Json{{"scene", nullptr}};
        if (method == "scene.close") {
            if (player_) {
                player_.reset();
                host().postEvent(scenarios::sceneClearEvent());
            }
            return Json{{"scene", nullptr}};
        }
        if (!player_) throw CommandError("no scene is shown: choose one first (scene.select)");
        if (method == "scene.play") {
            const double forS = args.value("for_s", 0.0);
            if (!(forS >= 0 && forS <= 3600)) throw CommandError("for_s must be between 0 and 3600 s");
            player_->play(forS);
        } else if (method == "scene.pause") {
            player_->pause();
        } else if (method == "scene.step") {
            player_->step();
        } else if (method == "scene.reset") {
            player_->reset();
        } else if (method == "scene.speed") {
            const Json factor = args.value("factor", Json());
            if (!factor.is_number() || !(factor.get<double>() > 0))
                throw CommandError("factor must be a positive number (" + std::to_string(scenarios::ScenePlayer::kMinSpeed) +
                                   " to " + std::to_string(scenarios::ScenePlayer::kMaxSpeed) + ")");
            player_->setSpeed(factor.get<double>());
        } else {
            throw CommandError("unknown command '" + method + "'");
        }
        return settled();
    }

    Json settled() const {
        player_->settle();
        return scenarios::statusJson(player_->status());
    }

    // The `state` command's answer and event (one shape: planner/sdk/module_state.h).
    sdk::ModuleState state(const char* name) const { return {name, Json{{"last", last_}, {"scene", player_ ? scenarios::statusJson(player_->status()) : Json()}}}; }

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
    std::unique_ptr<scenarios::ScenePlayer> player_;  // the live scene, once one was chosen
    Json last_ = Json::object();
};

}  // namespace

PLANNER_MODULE(PhysicsScenariosModule, "Physics scenarios", "1.0.0",
               "The source system's example scenes: particles in a box, a falling ball, cloths with balls",
               "physics-scenarios/web")
