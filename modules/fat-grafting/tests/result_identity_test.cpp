// Issue 14, defect 7: results that can be told apart (the run and the time in the name), and no
// result of a model the surgeon deleted (refused at the start and at the end of a run).
#include <gtest/gtest.h>

#include <regex>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "logic/result_name.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using namespace planner::fat_grafting::test;

namespace {

struct Runs : ::testing::Test {
    FakeHost host;
    std::unique_ptr<FatGraftingLogic> logic = std::make_unique<FatGraftingLogic>(host);
    std::string modelId = host.add("sphere", sphereDm(3), {{"source", {{"unit", "dm"}, {"scale", 1.0}}}});

    Json call(const std::string& method, const Json& args = Json::object()) { return logic->call(method, args); }
    void prepareRegion() {
        call("select_model", {{"model_id", modelId}});
        for (const auto& p : capRing(25.0)) call("markers.add", {{"position", positionJson(p)}});
        call("params.set", {{"target_edge_mm", 6.0}, {"gravity", false}});
        call("region.confirm");
        ASSERT_TRUE(host.waitFor("region.ready").is_object());
    }
    // The run's end: its "completed" or "error" event.
    Json finish(std::size_t from) {
        EXPECT_TRUE(host.waitIdle(*logic));
        for (std::size_t i = from; i < host.events.size(); ++i) {
            const std::string type = host.events[i].value("type", "");
            if (type == "completed" || type == "error") return host.events[i];
        }
        return nullptr;
    }
};

}  // namespace

TEST(ResultName, NamesTheVolumeTheRunAndTheTime) {
    EXPECT_EQ("head + 8 cm³ · run 2 · 14:05", resultName("head", 8.0, 2, "14:05"));
    EXPECT_EQ("head − 3 cm³ · run 1 · 09:00", resultName("head", -3.0, 1, "09:00"));
    EXPECT_TRUE(std::regex_match(localClockHHMM(), std::regex("[0-2][0-9]:[0-5][0-9]")));
}

TEST_F(Runs, TwoRunsOfOneVolumeHaveDifferentNames) {
    prepareRegion();
    std::vector<std::string> names, ids;
    for (int k = 0; k < 2; ++k) {
        call("params.set", {{"volume_cm3", 2.0}});
        const std::size_t from = host.events.size();
        call("simulate.start");
        const Json done = finish(from);
        ASSERT_EQ("completed", done.value("type", "")) << done.dump();
        ids.push_back(done["result_model_id"]);
        names.push_back(host.name(ids.back()));
    }
    EXPECT_NE(names[0], names[1]);
    EXPECT_NE(std::string::npos, names[0].find("sphere + 2 cm³ · run 1")) << names[0];
    EXPECT_NE(std::string::npos, names[1].find("sphere + 2 cm³ · run 2")) << names[1];
    EXPECT_EQ(2, host.model(ids[1]).metadata.value("run", 0));

    // Run 1 deleted: the next is run 3, not a second "run 2".
    host.remove(ids[0]);
    const std::size_t from = host.events.size();
    call("simulate.start");
    const Json done = finish(from);
    ASSERT_EQ("completed", done.value("type", "")) << done.dump();
    EXPECT_NE(std::string::npos, host.name(done["result_model_id"]).find("run 3")) << host.name(done["result_model_id"]);
}

TEST_F(Runs, AModelDeletedDuringARunGetsNoResult) {
    prepareRegion();
    call("params.set", {{"volume_cm3", 2.0}});
    const std::size_t from = host.events.size();
    call("simulate.start");
    host.remove(modelId);  // before the run's end reaches the main thread
    const Json end = finish(from);
    ASSERT_EQ("error", end.value("type", "")) << end.dump();
    EXPECT_NE(std::string::npos, end.value("message", "").find("deleted")) << end.dump();
    EXPECT_EQ(0u, host.modelCount()) << "a result was added for a deleted model";
    EXPECT_EQ(1, call("state")["step"]);
}

TEST_F(Runs, ASimulationDoesNotStartOnADeletedModel) {
    prepareRegion();
    host.remove(modelId);
    try {
        call("simulate.start", {{"volume_cm3", 2.0}});
        FAIL() << "a simulation started on a deleted model";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string::npos, std::string(e.what()).find("deleted")) << e.what();
    }
    EXPECT_EQ(0u, host.modelCount());
}
