// `planner-cli run compare --flags` -> the script: strict flags, checked before any work.
#include <gtest/gtest.h>

#include "cli_flag_table_check.h"
#include "logic/cli_flags.h"
#include "logic/cli_plan.h"
#include "logic/parameters.h"

namespace planner::compare {
namespace {

Json steps(const Json& flags) { return cliPlan(flags)["steps"]; }

std::string refusal(const Json& flags) {
    try {
        cliPlan(flags);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(CompareCliPlan, TwoModelsWithAnOutline) {
    const Json s = steps({{"a", "pre.ply"}, {"b", "post.ply"}, {"units", "mm"}, {"markers", "m.mrk.json"},
                          {"injected-cm3", "10"}, {"out", "OUT"}});
    EXPECT_EQ(s.front()["call"], "export.check");  // the folder first
    EXPECT_EQ(s[1]["load_model"], "pre.ply");
    EXPECT_EQ(s[2]["load_model"], "post.ply");
    EXPECT_EQ(s[2]["units"], "mm");
    EXPECT_EQ(s.back()["call"], "export");
    bool markers = false;
    for (const auto& step : s) markers = markers || step.value("call", "") == "markers.load";
    EXPECT_TRUE(markers);
}

TEST(CompareCliPlan, MirrorNeedsNoSecondModel) {
    const Json s = steps({{"a", "face.ply"}, {"mirror", "true"}, {"out", "OUT"}});
    int loads = 0;
    for (const auto& step : s) loads += step.contains("load_model");
    EXPECT_EQ(loads, 1);
    EXPECT_EQ(s[2]["call"], "select");
    EXPECT_FALSE(s[2]["args"].contains("b"));
}

TEST(CompareCliPlan, MirrorPlaneFromLandmarkPairs) {
    const Json s = steps({{"a", "face.ply"}, {"mirror", "true"}, {"mirror-plane", "landmarks"}, {"landmarks-a", "one.mrk.json"},
                          {"landmarks-b", "other.mrk.json"}, {"out", "OUT"}});
    std::vector<std::string> loaded;
    Json params;
    for (const auto& step : s) {
        if (step.value("call", "") == "landmarks.load") loaded.push_back(step["args"]["model"].get<std::string>() + ":" +
                                                                         step["args"]["path"].get<std::string>());
        if (step.value("call", "") == "params.set") params = step["args"];
    }
    EXPECT_EQ(loaded, (std::vector<std::string>{"a:one.mrk.json", "b:other.mrk.json"}));
    EXPECT_EQ(params["mirror_plane"], "landmarks");
    EXPECT_NE(refusal({{"a", "x"}, {"mirror", "true"}, {"mirror-plane", "landmarks"}, {"out", "o"}}).find("--landmarks-a"),
              std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"mirror-plane", "landmarks"}, {"out", "o"}}).find("--mirror"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"mirror", "true"}, {"mirror-plane", "pca"}, {"out", "o"}}).find("--mirror-plane"),
              std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"mirror", "true"}, {"landmarks-a", "l"}, {"out", "o"}}).find("--mirror-plane landmarks"),
              std::string::npos);
}

TEST(CompareCliPlan, StrictFlags) {
    EXPECT_NE(refusal({{"a", "x"}, {"out", "o"}}).find("--b"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"mirror", "true"}, {"out", "o"}}).find("--mirror"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"colour", "red"}}).find("unknown flag --colour"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"keep-fraction", "2"}}).find("--keep-fraction"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"max-iterations", "2.5"}}).find("max-iterations"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"align", "landmarks"}}).find("--landmarks-a"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"landmarks-a", "l"}}).find("--align"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"units", "inch"}}).find("--units"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"scale", "0x10"}}).find("--scale"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"injected-cm3", "5"}}).find("--markers"), std::string::npos);
    EXPECT_NE(refusal({{"b", "y"}, {"out", "o"}}).find("--a"), std::string::npos);
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}}).find("--out"), std::string::npos);
    EXPECT_EQ(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"align", "landmarks+icp"}, {"landmarks-a", "l"},
                       {"landmarks-b", "m"}}), "");
}

// The one flag table (cli_flags.cpp) says what applyParameters and Parameters{} do.
TEST(CompareCliFlags, TheTableAgreesWithTheParameters) {
    test::expectFlagTableAgreesWithParameters(
        cliFlags(), [](const Json& patch) { applyParameters(Parameters{}, patch); }, toJson(Parameters{}));
    EXPECT_EQ(cliFlagsDescription()["flags"].size(), cliFlags().size());
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"colour", "red"}}).find("--range-mm"), std::string::npos);
}

}  // namespace

TEST(CompareCliPlan, OutFormatGoesToTheExportOnly) {
    const Json s = steps({{"a", "pre.vtp"}, {"b", "post.ply"}, {"out", "OUT"}, {"out-format", "vtp"}});
    EXPECT_EQ(s.back()["call"], "export");
    EXPECT_EQ(s.back()["args"]["format"], "vtp");
    EXPECT_FALSE(s.front()["args"].contains("format"));  // export.check does not take it
    EXPECT_FALSE(steps({{"a", "pre.ply"}, {"b", "post.ply"}, {"out", "OUT"}}).back()["args"].contains("format"));
    EXPECT_NE(refusal({{"a", "x"}, {"b", "y"}, {"out", "o"}, {"out-format", "gltf"}}).find("--out-format"), std::string::npos);
}

}  // namespace planner::compare
