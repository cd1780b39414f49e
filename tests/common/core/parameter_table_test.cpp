// The SDK's parameter table (planner/sdk/parameter_table.h) on a toy module: what it derives.
#include <gtest/gtest.h>

#include "planner/sdk/parameter_table.h"

namespace planner::sdk {
namespace {

struct ToyParameters {
    double lengthMm = 2.5;
    int count = 3;
    bool on = true;
    std::string mode = "a";
};

const ParameterTable<ToyParameters>& toyTable() {
    static const ParameterTable<ToyParameters> table({
        {{"length_mm", "length-mm", ParamKind::Number, "mm³", 0, 10, 0.5, {}, "Length", "a length", ParamGroup::Basic},
         [](const ToyParameters& p) { return Json(p.lengthMm); },
         [](ToyParameters& p, const Json& v) { p.lengthMm = v.get<double>(); }},
        {{"count", "count", ParamKind::Integer, "", 1, 9, 1, {}, "Count", "how many | or more", ParamGroup::Advanced},
         [](const ToyParameters& p) { return Json(p.count); },
         [](ToyParameters& p, const Json& v) { p.count = static_cast<int>(v.get<long long>()); }},
        {{"on", "on", ParamKind::OnOff, "", 0, 0, 0, {}, "On", "switched", ParamGroup::Region},
         [](const ToyParameters& p) { return Json(p.on); }, [](ToyParameters& p, const Json& v) { p.on = v.get<bool>(); }},
        {{"mode", "", ParamKind::Choice, "", 0, 0, 0, {"a", "b"}, "Mode", "resets the length", ParamGroup::Basic, false, true},
         [](const ToyParameters& p) { return Json(p.mode); },
         [](ToyParameters& p, const Json& v) {
             p.mode = v.get<std::string>();
             p.lengthMm = 1.0;
         }},
    });
    return table;
}

std::string toyRefusal(const Json& patch) {
    try {
        toyTable().apply(ToyParameters{}, patch);
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(SdkParameterTable, ChecksValuesWithTheirUnitAndReadsTheCliStrings) {
    EXPECT_EQ(toyRefusal({{"length_mm", 11}}), "length_mm must be between 0 and 10 mm³ (got 11)");
    EXPECT_EQ(toyRefusal({{"length_mm", "x"}}), "length_mm must be a decimal number between 0 and 10 mm³, not \"x\"");
    EXPECT_EQ(toyRefusal({{"length_mm", true}}), "length_mm must be a number (mm³)");
    EXPECT_EQ(toyRefusal({{"count", 2.5}}), "count must be a whole number between 1 and 9");
    EXPECT_EQ(toyRefusal({{"count", 10}}), "count must be a whole number between 1 and 9 (got 10)");
    EXPECT_EQ(toyRefusal({{"on", "perhaps"}}), "on must be on or off");
    EXPECT_EQ(toyRefusal({{"mode", "c"}}), "mode must be \"a\" or \"b\"");
    EXPECT_EQ(toyRefusal({{"colour", 1}}), "unknown parameter \"colour\" (the parameters: length_mm, count, on, mode)");
    const ToyParameters p = toyTable().apply(ToyParameters{}, {{"length_mm", "7.5"}, {"count", "4"}, {"on", "off"}});
    EXPECT_EQ(p.lengthMm, 7.5);
    EXPECT_EQ(p.count, 4);
    EXPECT_FALSE(p.on);
}

TEST(SdkParameterTable, AFirstEntryGoesBeforeTheOthersOfThePatch) {
    // "length_mm" sorts before "mode", but mode (first) is applied first and the length wins.
    const ToyParameters p = toyTable().apply(ToyParameters{}, {{"length_mm", 4}, {"mode", "b"}});
    EXPECT_EQ(p.mode, "b");
    EXPECT_EQ(p.lengthMm, 4.0);
}

TEST(SdkParameterTable, DerivesTheCliFlagsTheSchemaAndTheMarkdown) {
    const auto flags = toyTable().cliFlags();
    ASSERT_EQ(flags.size(), 3u);  // mode has no flag
    EXPECT_EQ(flags[0].unit, "mm3");
    EXPECT_EQ(flags[0].defaultValue, "2.5");
    EXPECT_EQ(flags[1].help, "advanced: how many | or more");
    EXPECT_EQ(flags[2].kind, CliFlagKind::Choice);
    EXPECT_EQ(flags[2].defaultValue, "on");
    EXPECT_TRUE(toyTable().differIn(ParamGroup::Region, ToyParameters{}, toyTable().apply(ToyParameters{}, {{"on", false}})));
    EXPECT_FALSE(toyTable().differIn(ParamGroup::Region, ToyParameters{}, toyTable().apply(ToyParameters{}, {{"count", 5}})));
    const Json d = toyTable().describe("toy");
    EXPECT_EQ(d["parameters"][0]["default"], 2.5);
    EXPECT_EQ(d["parameters"][3]["first"], true);
    EXPECT_EQ(toyTable().schema()["count"]["group"], "advanced");
    const std::string md = parameterTableMarkdown(d);
    EXPECT_NE(md.find("## toy"), std::string::npos);
    EXPECT_NE(md.find("| `length_mm` | `--length-mm` | mm³ | 0 .. 10 | 2.5 | basic |"), std::string::npos) << md;
    EXPECT_NE(md.find("how many \\| or more"), std::string::npos) << md;
    EXPECT_EQ(asciiUnit("N/m²"), "N/m2");
}

}  // namespace
}  // namespace planner::sdk
