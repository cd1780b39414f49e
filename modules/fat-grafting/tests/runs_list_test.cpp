// Step 4's runs of one region (issue 14, build item 2): the list alone, and the logic that keeps
// it: every run with its parameters and numbers, gone when its model is deleted, kept by a
// session, and two or more compared with one colour range.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_host.h"
#include "logic/fat_grafting_logic.h"
#include "logic/runs_list.h"
#include "test_scenes.h"

using namespace planner;
using namespace planner::fat_grafting;
using namespace planner::fat_grafting::test;

namespace {

fat_grafting::Run runOf(const std::string& id, std::vector<double> displacement, double volume = 4.0) {
    fat_grafting::Run r;
    r.resultModelId = id;
    r.name = "head + " + std::to_string(volume) + " cm³ · run " + id;
    r.numbers = runNumbers(Json{{"requested_cm3", volume}, {"max_displacement_mm", 1.0}, {"converged", true},
                                {"parameters", {{"preset", "clinical"}, {"stiffness_n_per_m", 50.0}}}});
    r.signedDisplacementMm = std::make_shared<const std::vector<double>>(std::move(displacement));
    return r;
}

}  // namespace

TEST(RunsList, KeepsRunsInOrderAndReplacesTheSameModel) {
    RunsList list;
    list.add(runOf("a", {0, 1}));
    list.add(runOf("b", {0, 2}));
    list.add(runOf("a", {0, 3}, 6.0));
    ASSERT_EQ(list.runs().size(), 2u);
    EXPECT_EQ(list.runs()[0].resultModelId, "a");
    EXPECT_EQ(list.runs()[0].numbers["volume_cm3"], 6.0);
    EXPECT_EQ(list.runs()[1].resultModelId, "b");
}

TEST(RunsList, NumbersAreTheReportsAndNullWhenMissing) {
    const Json n = runNumbers(Json{{"requested_cm3", 8.0}, {"injected_cm3", 7.99}, {"solver", "equilibrium"},
                                   {"volume_before_cm3", 1.5}, {"volume_after_cm3", 9.5}, {"max_displacement_mm", 4.25},
                                   {"converged", true}, {"iterations", 12}, {"seconds", 0.5},
                                   {"parameters", {{"preset", "thesis"}, {"stiffness_n_per_m", 80.0}}}});
    EXPECT_EQ(n["volume_cm3"], 8.0);
    EXPECT_EQ(n["preset"], "thesis");
    EXPECT_EQ(n["stiffness_n_per_m"], 80.0);
    EXPECT_EQ(n["max_displacement_mm"], 4.25);
    EXPECT_EQ(n["volume_after_cm3"], 9.5);
    EXPECT_EQ(n["converged"], true);
    EXPECT_EQ(n["iterations"], 12);
    EXPECT_TRUE(runNumbers(Json::object())["max_displacement_mm"].is_null());
}

TEST(RunsList, ADeletedModelLeavesTheListAndTheComparison) {
    RunsList list;
    for (const char* id : {"a", "b", "c"}) list.add(runOf(id, {0.0, 1.0}));
    list.setCompared({"a", "b"});
    EXPECT_FALSE(list.keepOnly([](const std::string&) { return true; }));
    EXPECT_TRUE(list.keepOnly([](const std::string& id) { return id != "b"; }));
    ASSERT_EQ(list.runs().size(), 2u);
    EXPECT_EQ(list.find("b"), nullptr);
    EXPECT_TRUE(list.compared().empty()) << "one run left is no comparison";
}

TEST(RunsList, AnotherRegionStartsANewList) {
    RunsList list;
    const Json markers = Json::array({{{"label", "M1"}, {"position", {0.1, 0.2, 0.3}}}});
    const Json params{{"target_edge_mm", 1.5}, {"outline", "smooth"}, {"feather_mm", 10.0}, {"volume_cm3", 4.0}};
    list.setRegion(regionKey(markers, params));
    list.add(runOf("a", {1.0}));
    Json otherVolume = params;
    otherVolume["volume_cm3"] = 8.0;  // not a region parameter
    list.setRegion(regionKey(markers, otherVolume));
    EXPECT_EQ(list.runs().size(), 1u);
    Json otherEdge = params;
    otherEdge["target_edge_mm"] = 3.0;
    list.setRegion(regionKey(markers, otherEdge));
    EXPECT_TRUE(list.runs().empty());
}

TEST(RunsList, CompareNeedsTwoKnownRuns) {
    RunsList list;
    list.add(runOf("a", {1.0}));
    list.add(runOf("b", {2.0}));
    fat_grafting::Run unknown = runOf("c", {});
    unknown.signedDisplacementMm = nullptr;
    list.add(unknown);
    EXPECT_THROW(list.setCompared({"a"}), std::invalid_argument);
    EXPECT_THROW(list.setCompared({"a", "a"}), std::invalid_argument);
    EXPECT_THROW(list.setCompared({"a", "zz"}), std::invalid_argument);
    EXPECT_THROW(list.setCompared({"a", "c"}), std::invalid_argument);
    list.setCompared({"b", "a"});
    EXPECT_EQ(list.compared(), (std::vector<std::string>{"b", "a"}));
}

TEST(RunsList, TheSharedRangeIsTheLargestMagnitudeOfTheComparedRuns) {
    RunsList list;
    list.add(runOf("a", {0.0, 1.5, -0.5}));
    list.add(runOf("b", {0.0, 2.0, -3.25}));
    list.add(runOf("c", {9.0}));
    EXPECT_EQ(sharedRangeMm(list, {"a", "b"}), 3.25);
    EXPECT_EQ(sharedRangeMm(list, {"a"}), 1.5);
    list.setCompared({"a", "b"});
    const Json e = compareViewEvent(list);
    EXPECT_EQ(e["type"], "view.show");
    EXPECT_EQ(e["model_ids"], Json::array({"a", "b"}));
    EXPECT_EQ(e["compare"], true);
    ASSERT_EQ(e["scalars"].size(), 2u);
    for (const Json& s : e["scalars"]) {
        EXPECT_EQ(s["range"], Json::array({-3.25, 3.25})) << "every view the same range";
        EXPECT_EQ(s["diverging"], true);
    }
    EXPECT_EQ(e["scalars"][0]["values"], Json::array({0.0, 1.5, -0.5}));
}

TEST(RunsList, TheSessionKeepsEverythingButTheDisplacements) {
    RunsList list;
    list.setRegion("region-1");
    list.add(runOf("a", {1.0}, 4.0));
    list.add(runOf("b", {2.0}, 8.0));
    const RunsList back = RunsList::fromSessionJson(Json::parse(list.sessionJson().dump()));
    EXPECT_EQ(back.region(), "region-1");
    ASSERT_EQ(back.runs().size(), 2u);
    EXPECT_EQ(back.runs()[1].name, list.runs()[1].name);
    EXPECT_EQ(back.runs()[1].numbers, list.runs()[1].numbers);
    EXPECT_EQ(back.runs()[1].signedDisplacementMm, nullptr);
    EXPECT_TRUE(RunsList::fromSessionJson(nullptr).runs().empty());
    EXPECT_THROW(RunsList::fromSessionJson(Json{{"runs", {{{"name", "no id"}}}}}), std::invalid_argument);
}

// ------------------------------------------------------------------ the logic that keeps it

namespace {

struct RunsFixture : ::testing::Test {
    FakeHost host;
    std::unique_ptr<FatGraftingLogic> logic = std::make_unique<FatGraftingLogic>(host);
    std::string modelId;

    void SetUp() override { modelId = host.add("sphere", sphereDm(3), {{"source", {{"unit", "dm"}, {"scale", 1.0}}}}); }
    Json call(const std::string& method, const Json& args = Json::object()) { return logic->call(method, args); }

    void prepareRegion() {
        call("select_model", {{"model_id", modelId}});
        for (const auto& p : capRing(25.0)) call("markers.add", {{"position", positionJson(p)}});
        call("params.set", {{"target_edge_mm", 6.0}, {"gravity", false}});
        call("region.confirm");
        ASSERT_TRUE(host.waitFor("region.ready").is_object());
    }
    Json simulate(double cm3, Json extra = Json::object()) {
        extra["volume_cm3"] = cm3;
        call("params.set", extra);
        std::size_t from = host.events.size();
        call("simulate.start");
        return host.waitFor("completed", 120.0, &from);
    }
};

}  // namespace

TEST_F(RunsFixture, EveryRunIsListedWithItsParametersAndNumbers) {
    prepareRegion();
    const Json a = simulate(4.0);
    const Json b = simulate(8.0, {{"stiffness_n_per_m", 80.0}});
    ASSERT_TRUE(a.is_object() && b.is_object());
    const Json runs = call("state")["runs"];
    ASSERT_EQ(runs.size(), 2u) << runs.dump();
    EXPECT_EQ(runs[0]["result_model_id"], a["result_model_id"]);
    EXPECT_EQ(runs[1]["result_model_id"], b["result_model_id"]);
    EXPECT_EQ(runs[0]["numbers"]["volume_cm3"], 4.0);
    EXPECT_EQ(runs[1]["numbers"]["volume_cm3"], 8.0);
    EXPECT_EQ(runs[0]["numbers"]["stiffness_n_per_m"], 50.0);
    EXPECT_EQ(runs[1]["numbers"]["stiffness_n_per_m"], 80.0);
    EXPECT_EQ(runs[1]["parameters"]["stiffness_n_per_m"], 80.0);
    EXPECT_EQ(runs[1]["numbers"]["max_displacement_mm"], b["report"]["max_displacement_mm"]);
    EXPECT_EQ(runs[1]["numbers"]["volume_after_cm3"], b["report"]["volume_after_cm3"]);
    EXPECT_EQ(runs[1]["numbers"]["converged"], true);
    EXPECT_EQ(runs[1]["name"], host.listModels().back().name);
    EXPECT_EQ(call("runs.list"), runs);
}

TEST_F(RunsFixture, TwoRunsSideBySideShareOneColourRange) {
    prepareRegion();
    const std::string a = simulate(4.0)["result_model_id"];
    const std::string b = simulate(8.0)["result_model_id"];
    std::size_t from = host.events.size();
    const Json reply = call("runs.compare", {{"result_model_ids", {a, b}}});
    const Json show = host.waitFor("view.show", 10.0, &from);
    ASSERT_TRUE(show.is_object());
    EXPECT_EQ(show["model_ids"], Json::array({a, b}));
    const double range = reply["range_mm"];
    const double maxA = host.model(a).metadata["fat_grafting"]["max_displacement_mm"];
    const double maxB = host.model(b).metadata["fat_grafting"]["max_displacement_mm"];
    EXPECT_GT(maxB, maxA) << "8 cm³ lifts more than 4";
    // The largest |signed displacement| of both: the 8 cm³ run's largest move (outward).
    EXPECT_NEAR(range, std::max(maxA, maxB), 1e-12);
    for (const Json& s : show["scalars"]) EXPECT_EQ(s["range"], Json::array({-range, range}));
    const Json st = call("state");
    EXPECT_EQ(st["runs_compared"], Json::array({a, b}));
    EXPECT_EQ(st["runs_range_mm"], range);
    EXPECT_THROW(call("runs.compare", {{"result_model_ids", {a}}}), UserError);

    // Leaving compare: the last result's before/after view again.
    from = host.events.size();
    call("runs.compare_end");
    const Json back = host.waitFor("view.show", 10.0, &from);
    ASSERT_TRUE(back.is_object());
    EXPECT_EQ(back["model_ids"], Json::array({modelId, b}));
    EXPECT_TRUE(call("state")["runs_compared"].empty());
}

TEST_F(RunsFixture, ADeletedResultModelLeavesTheRuns) {
    prepareRegion();
    const std::string a = simulate(4.0)["result_model_id"];
    const std::string b = simulate(6.0)["result_model_id"];
    const std::string c = simulate(8.0)["result_model_id"];
    call("runs.compare", {{"result_model_ids", {a, b}}});
    host.remove(a);
    const Json runs = call("state")["runs"];
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0]["result_model_id"], b);
    EXPECT_EQ(runs[1]["result_model_id"], c);
    EXPECT_TRUE(call("state")["runs_compared"].empty());
    EXPECT_EQ(call("runs.list").size(), 2u);
    EXPECT_EQ(call("session.save")["runs"]["runs"].size(), 2u);
    EXPECT_THROW(call("runs.compare", {{"result_model_ids", {a, b}}}), UserError);
}

TEST_F(RunsFixture, AnotherRegionStartsANewListAndTheSameRegionKeepsIt) {
    prepareRegion();
    simulate(4.0);
    std::size_t again = host.events.size();
    call("region.confirm");  // the same markers and edge again: the same region
    ASSERT_TRUE(host.waitFor("region.ready", 120.0, &again).is_object());
    ASSERT_TRUE(host.waitIdle(*logic));
    simulate(5.0);
    EXPECT_EQ(call("state")["runs"].size(), 2u);
    call("markers.delete", {{"index", 0}});
    std::size_t from = host.events.size();
    call("region.confirm");
    ASSERT_TRUE(host.waitFor("region.ready", 120.0, &from).is_object());
    ASSERT_TRUE(host.waitIdle(*logic));
    EXPECT_TRUE(call("state")["runs"].empty());
}

TEST_F(RunsFixture, ASessionKeepsTheRunsAndTheyCompareAfterReopening) {
    prepareRegion();
    const std::string a = simulate(4.0)["result_model_id"];
    const std::string b = simulate(8.0)["result_model_id"];
    const Json before = call("state")["runs"];
    const Json saved = Json::parse(call("session.save").dump());
    logic.reset();
    logic = std::make_unique<FatGraftingLogic>(host);
    std::size_t from = host.events.size();
    call("session.load", saved);
    const Json restored = host.waitFor("session.restored", 120.0, &from);
    ASSERT_TRUE(restored.is_object());
    ASSERT_EQ(restored["restored"], true) << restored.dump();
    EXPECT_EQ(call("state")["runs"], before);
    const Json reply = call("runs.compare", {{"result_model_ids", {a, b}}});
    EXPECT_NEAR(reply["range_mm"].get<double>(), host.model(b).metadata["fat_grafting"]["max_displacement_mm"].get<double>(),
                1e-9);
}
