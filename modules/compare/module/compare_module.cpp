// The compare module library: the SDK's Module around CompareLogic.
#include "logic/compare_logic.h"
#include "planner/sdk/module.h"

namespace {

using planner::Json;

class CompareModule final : public planner::sdk::Module, private planner::compare::LogicHost {
public:
    static constexpr const char* kId = "compare";

    explicit CompareModule(planner::sdk::Host host) : Module(std::move(host)), logic_(*this) {}

    Json commands() const override { return logic_.commands(); }

    Json call(const std::string& method, const Json& args) override {
        try {
            return logic_.call(method, args);
        } catch (const planner::compare::UserError& e) {
            throw planner::sdk::CommandError(e.what());
        }
    }

private:
    void postEvent(const Json& event) override { host().postEvent(event); }
    void runOnMainThread(std::function<void()> task) override { Module::runOnMainThread(std::move(task)); }
    std::vector<planner::sdk::ModelInfo> listModels() override { return host().listModels(); }
    std::optional<planner::sdk::Model> getModel(const std::string& id) override { return host().getModel(id); }
    std::string addModel(const std::string& name, const planner::TriMesh& mesh, const Json& metadata) override {
        return host().addModel(name, mesh, metadata);
    }
    void logError(const std::string& message) override { host().log(planner::sdk::LogLevel::Error, message); }
    void logWarning(const std::string& message) override { host().log(planner::sdk::LogLevel::Warning, message); }

    planner::compare::CompareLogic logic_;  // its destructor cancels and joins the worker
};

}  // namespace

PLANNER_MODULE(CompareModule, "Compare",
               "0.1.0", "Compares two face scans (or one with its mirror image): alignment, distance map, volume between.",
               "compare/web")
