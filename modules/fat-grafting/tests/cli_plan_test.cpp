#include <gtest/gtest.h>

#include "logic/cli_plan.h"
#include "planner/json.h"

using planner::Json;
using planner::fat_grafting::cliPlan;

TEST(CliPlan, BuildsTheScriptOfTheFourSteps) {
    const Json script = cliPlan({{"model", "head.ply"}, {"units", "dm"}, {"scale", "0.5"}, {"markers", "cheek.mrk.json"},
                                 {"volume-cm3", "10"}, {"solver", "xpbd"}, {"gravity", "off"}, {"out", "out"}});
    EXPECT_EQ(script["module"], "fat-grafting");
    const Json& steps = script["steps"];
    ASSERT_GE(steps.size(), 8u);
    EXPECT_EQ(steps[0]["call"], "export.check");  // the output folder before any work
    EXPECT_EQ(steps[0]["args"]["out"], "out");
    EXPECT_EQ(steps[1]["load_model"], "head.ply");
    EXPECT_EQ(steps[1]["scale"], 0.5);
    EXPECT_EQ(steps[4]["args"]["volume_cm3"], "10");
    EXPECT_EQ(steps[4]["args"]["solver"], "xpbd");
    EXPECT_EQ(steps.back()["call"], "export");
    EXPECT_EQ(steps.back()["print"], true);
    EXPECT_EQ(steps.back()["args"]["out"], "out");
}

TEST(CliPlan, MissingOrUnknownFlagsAreNamed) {
    try {
        cliPlan({{"model", "a.ply"}, {"markers", "m.json"}, {"out", "o"}});
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--volume-cm3"), std::string::npos);
    }
    try {
        cliPlan({{"model", "a.ply"}, {"markers", "m.json"}, {"out", "o"}, {"volume-cm3", "1"}, {"colour", "red"}});
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--colour"), std::string::npos);
    }
    EXPECT_THROW(cliPlan({{"model", "a.ply"}, {"markers", "m"}, {"out", "o"}, {"volume-cm3", "1"}, {"scale", "big"}}),
                 std::invalid_argument);
}
