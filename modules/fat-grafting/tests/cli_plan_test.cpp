#include <gtest/gtest.h>

#include "cli_flag_table_check.h"
#include "logic/cli_flags.h"
#include "logic/cli_plan.h"
#include "logic/parameters.h"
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

// Numbers are read strictly, before any work, and the message names the flag (issue 12).
TEST(CliPlan, NumbersAreDecimalWholeFiniteAndInRange) {
    const Json base = {{"model", "a.ply"}, {"markers", "m.json"}, {"out", "o"}};
    auto refused = [&](const char* flag, const char* value) -> std::string {
        Json flags = base;
        flags["volume-cm3"] = "10";
        flags[flag] = value;
        try {
            cliPlan(flags);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    for (const char* bad : {"0x10", "10abc", "inf", "nan", "1e400", " 5", "", "1,5", "+-1", "1e"})
        EXPECT_NE(refused("volume-cm3", bad).find("--volume-cm3"), std::string::npos) << bad;
    EXPECT_NE(refused("volume-cm3", "1e12").find("between -5000 and 5000"), std::string::npos);
    EXPECT_NE(refused("max-iterations", "2.9").find("whole number"), std::string::npos);
    EXPECT_NE(refused("max-iterations", "1e12").find("between 1 and 100000000"), std::string::npos);
    EXPECT_NE(refused("scale", "inf").find("--scale"), std::string::npos);
    EXPECT_NE(refused("scale", "0x2").find("--scale"), std::string::npos);
    EXPECT_NE(refused("units", "furlong").find("--units"), std::string::npos);
    EXPECT_NE(refused("force", "maybe").find("--force"), std::string::npos);
    EXPECT_EQ(refused("volume-cm3", "-2.5e1"), "");
    EXPECT_EQ(refused("max-iterations", "500"), "");
}

TEST(CliPlan, ForceReachesTheCheckAndTheExport) {
    const Json script = cliPlan({{"model", "a.ply"}, {"markers", "m.json"}, {"out", "o"}, {"volume-cm3", "1"},
                                 {"force", "true"}});
    EXPECT_EQ(script["steps"][0]["args"]["force"], true);
    EXPECT_EQ(script["steps"].back()["args"]["force"], true);
}

// The one flag table (cli_flags.cpp) says what applyParameters and Parameters{} do.
TEST(CliFlags, TheTableAgreesWithTheParametersAndNamesEveryFlagCliPlanReads) {
    using namespace planner::fat_grafting;
    planner::test::expectFlagTableAgreesWithParameters(
        cliFlags(), [](const Json& patch) { applyParameters(Parameters{}, patch); }, toJson(Parameters{}));
    const Json d = cliFlagsDescription();
    EXPECT_EQ(d["flags"].size(), cliFlags().size());
    for (const char* name : {"model", "markers", "volume-cm3", "out"}) {
        const auto* f = planner::sdk::findCliFlag(cliFlags(), name);
        ASSERT_NE(f, nullptr) << name;
        EXPECT_TRUE(f->required) << name;
    }
    // A flag outside the table is refused, with the table's names in the message.
    try {
        cliPlan({{"model", "m.ply"}, {"markers", "m.mrk.json"}, {"volume-cm3", "5"}, {"out", "o"}, {"no-such", "1"}});
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("--feather-mm"), std::string::npos) << e.what();
    }
}
