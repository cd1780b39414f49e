// The logic driven directly, through a host that records events (no ABI, no Qt).
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "tmpl_module_logic.h"

namespace planner::tmpl_module {
namespace {

class RecordingHost final : public sdk::LogicHost {
public:
    void postEvent(const Json& event) override { events.push_back(event); }
    void runOnMainThread(std::function<void()> task) override { task(); }
    std::vector<sdk::ModelInfo> listModels() override { return {}; }
    std::optional<sdk::Model> getModel(const std::string&) override { return std::nullopt; }
    std::string addModel(const std::string&, const TriMesh&, const Json&) override {
        throw std::runtime_error("no model store in this test");
    }
    std::vector<Json> events;
};

TEST(TmplModuleLogic, ComputeMultipliesByTheDefaultScale) {
    RecordingHost host;
    TmplModuleLogic logic(host);
    const Json y = logic.call("compute", {{"x", 3.0}});
    EXPECT_DOUBLE_EQ(y["y"].get<double>(), Parameters{}.scale * 3.0);
    ASSERT_FALSE(host.events.empty());
    EXPECT_EQ(host.events.back()["type"], "state");
    EXPECT_EQ(host.events.back()["last"], y);  // the event carries the whole state
}

TEST(TmplModuleLogic, ParamsSetChangesTheScaleAndRefusesOutOfRange) {
    RecordingHost host;
    TmplModuleLogic logic(host);
    logic.call("params.set", {{"scale", 5.0}});
    EXPECT_DOUBLE_EQ(logic.call("compute", {{"x", 2.0}})["y"].get<double>(), 10.0);
    EXPECT_THROW(logic.call("params.set", {{"scale", -1.0}}), sdk::CommandError);
    EXPECT_THROW(logic.call("params.set", {{"no_such", 1.0}}), sdk::CommandError);
    EXPECT_DOUBLE_EQ(logic.call("state", Json::object())["parameters"]["scale"].get<double>(), 5.0);  // unchanged
}

TEST(TmplModuleLogic, CliPlanCallsTheSameCommandsAsThePanel) {
    RecordingHost host;
    TmplModuleLogic logic(host);
    const Json plan = logic.call("cli.plan", {{"flags", {{"x", "4"}, {"scale", "0.5"}}}});
    ASSERT_EQ(plan["steps"].size(), 2u);
    EXPECT_EQ(plan["steps"][0]["call"], "params.set");
    EXPECT_EQ(plan["steps"][1]["args"]["x"], 4.0);
    EXPECT_THROW(logic.call("cli.plan", {{"flags", {{"x", "four"}}}}), sdk::CommandError);
    EXPECT_THROW(logic.call("cli.plan", {{"flags", Json::object()}}), sdk::CommandError);
    EXPECT_THROW(logic.call("cli.plan", {{"flags", {{"x", "1"}, {"scale", "500"}}}}), sdk::CommandError);  // out of range
    EXPECT_THROW(logic.call("cli.plan", {{"flags", {{"x", "1"}, {"speed", "1"}}}}), sdk::CommandError);   // no such flag
}

TEST(TmplModuleLogic, AnUnknownCommandIsARefusalToRead) {
    RecordingHost host;
    TmplModuleLogic logic(host);
    EXPECT_THROW(logic.call("no.such.command", Json::object()), sdk::CommandError);
}

}  // namespace
}  // namespace planner::tmpl_module
