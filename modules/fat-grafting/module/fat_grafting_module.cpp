// The fat-grafting module library: the SDK's Module around FatGraftingLogic.
#include "logic/fat_grafting_logic.h"
#include "planner/sdk/module.h"

namespace {

using planner::Json;

class FatGraftingModule final : public planner::sdk::Module, private planner::fat_grafting::LogicHost {
public:
    static constexpr const char* kId = "fat-grafting";

    explicit FatGraftingModule(planner::sdk::Host host) : Module(std::move(host)), logic_(*this) {}

    Json commands() const override { return logic_.commands(); }

    Json call(const std::string& method, const Json& args) override {
        try {
            return logic_.call(method, args);
        } catch (const planner::fat_grafting::UserError& e) {
            throw planner::sdk::CommandError(e.what());
        }
    }

private:
    // LogicHost, over the SDK.
    void postEvent(const Json& event) override { host().postEvent(event); }
    void runOnMainThread(std::function<void()> task) override { Module::runOnMainThread(std::move(task)); }
    std::vector<planner::sdk::ModelInfo> listModels() override { return host().listModels(); }
    std::optional<planner::sdk::Model> getModel(const std::string& id) override { return host().getModel(id); }
    std::string addModel(const std::string& name, const planner::TriMesh& mesh, const Json& metadata) override {
        return host().addModel(name, mesh, metadata);
    }
    void logError(const std::string& message) override { host().log(planner::sdk::LogLevel::Error, message); }
    void logWarning(const std::string& message) override { host().log(planner::sdk::LogLevel::Warning, message); }

    planner::fat_grafting::FatGraftingLogic logic_;  // its destructor cancels and joins the worker
};

}  // namespace

PLANNER_MODULE(FatGraftingModule, "Fat grafting",
               "1.0.0", "Simulates fat-tissue grafting in a marked face region (4 steps).", "fat-grafting/web")
