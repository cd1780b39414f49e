// The one parameter table (logic/parameter_table.cpp) against Parameters, the messages a surgeon
// reads, and what it feeds: the CLI flags and the panel's params.table.
#include <gtest/gtest.h>

#include "logic/cli_flags.h"
#include "logic/parameter_table.h"
#include "logic/parameters.h"
#include "parameter_table_check.h"

namespace planner::fat_grafting {
namespace {

std::string parameterRefusal(const Json& patch) {
    try {
        applyParameters(Parameters{}, patch);
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "";
}

TEST(ParameterTable, EveryEntryRoundTripsIsRangeCheckedAndDefaultsToParameters) {
    planner::test::expectParameterTableHoldsToParameters<Parameters>(
        parameterTable(), [](const Parameters& p, const Json& j) { return applyParameters(p, j); },
        [](const Parameters& p) { return toJson(p); });
}

TEST(ParameterTable, MessagesNameTheKeyTheRangeAndTheUnit) {
    EXPECT_EQ(parameterRefusal({{"volume_cm3", 6000}}), "volume_cm3 must be between -5000 and 5000 cm³ (got 6000)");
    EXPECT_EQ(parameterRefusal({{"volume_cm3", -1e9}}), "volume_cm3 must be between -5000 and 5000 cm³ (got -1e+09)");
    EXPECT_EQ(parameterRefusal({{"feather_mm", 31}}), "feather_mm must be between 0 and 30 mm (got 31)");
    EXPECT_EQ(parameterRefusal({{"damping", 2}}), "damping must be between 0 and 1 (got 2)");
    // The CLI's strings are read strictly, with the same range and unit.
    EXPECT_NE(parameterRefusal({{"density_kg_m3", "0x10"}}).find("density_kg_m3 must be a decimal number between 0 and 5000 kg/m³"),
              std::string::npos);
    EXPECT_EQ(parameterRefusal({{"density_kg_m3", "950"}}), "");
    EXPECT_EQ(applyParameters(Parameters{}, {{"density_kg_m3", "950"}}).densityKgM3, 950.0);
    EXPECT_EQ(parameterRefusal({{"max_iterations", 2.5}}), "max_iterations must be a whole number between 1 and 100000000");
    EXPECT_EQ(applyParameters(Parameters{}, {{"max_iterations", 500.0}}).maxIterations, 500);  // a panel's number
    EXPECT_EQ(parameterRefusal({{"solver", "rk4"}}), "solver must be \"equilibrium\", \"xpbd\" or \"pbd-thesis\"");
    EXPECT_EQ(parameterRefusal({{"gravity", "maybe"}}), "gravity must be on or off");
    EXPECT_EQ(parameterRefusal({{"gravity_direction", {0, 0, 0}}}), "gravity_direction must be a non-zero vector");
    EXPECT_EQ(parameterRefusal({{"gravity_direction", {0, 1}}}), "gravity_direction must be [x, y, z]");
    EXPECT_NE(parameterRefusal({{"volume", 5}}).find("unknown parameter \"volume\""), std::string::npos);
    EXPECT_EQ(parameterRefusal(Json::array()), "the parameters must be a JSON object");
    // A refused patch leaves nothing half applied: the base is a value, the result never made.
    EXPECT_NEAR(applyParameters(Parameters{}, {{"gravity_direction", {0, 0, -2}}}).gravityDirection.z(), -1.0, 1e-15);
}

TEST(ParameterTable, ThePresetComesFirstAndTheRegionGroupIsWhatNeedsTheRegionAgain) {
    // The keys of a JSON object come sorted ("bending..." before "preset"): the preset still goes first.
    const Parameters p = applyParameters(Parameters{}, {{"bending_stiffness_n_m", 3e-3}, {"preset", "thesis"}});
    EXPECT_EQ(p.bendingStiffnessNm, 3e-3);
    EXPECT_EQ(p.solver, physics::SolverKind::PbdThesis);
    Parameters a, b;
    b.featherMm = 5;
    EXPECT_TRUE(regionParametersDiffer(a, b));
    b = a;
    b.outline = geometry::OutlineShape::Polygon;
    EXPECT_TRUE(regionParametersDiffer(a, b));
    b = a;
    b.volumeCm3 = 3;
    b.stiffnessNPerM = 7;
    EXPECT_FALSE(regionParametersDiffer(a, b));
    for (const auto& e : parameterTable().entries()) {
        if (e.spec.group != sdk::ParamGroup::Region) continue;
        EXPECT_TRUE(e.spec.key == "target_edge_mm" || e.spec.key == "outline" || e.spec.key == "feather_mm") << e.spec.key;
    }
}

TEST(ParameterTable, FeedsTheCliFlagsAndThePanelsTable) {
    std::size_t withFlag = 0;
    for (const auto& e : parameterTable().entries()) {
        if (e.spec.flag.empty()) continue;
        ++withFlag;
        const auto* f = sdk::findCliFlag(cliFlags(), e.spec.flag);
        ASSERT_NE(f, nullptr) << e.spec.flag;
        EXPECT_EQ(f->param, e.spec.key);
        EXPECT_EQ(f->unit, sdk::asciiUnit(e.spec.unit));
    }
    std::size_t parameterFlags = 0;
    for (const auto& f : cliFlags()) parameterFlags += f.param.empty() ? 0 : 1;
    EXPECT_EQ(parameterFlags, withFlag) << "a CLI flag fills a parameter the table does not know";
    EXPECT_EQ(sdk::findCliFlag(cliFlags(), "volume-cm3")->defaultValue, "10");
    EXPECT_EQ(sdk::findCliFlag(cliFlags(), "tolerance")->defaultValue, "1e-08");
    EXPECT_EQ(sdk::findCliFlag(cliFlags(), "gravity")->defaultValue, "on");
    EXPECT_TRUE(sdk::findCliFlag(cliFlags(), "volume-cm3")->required);
    const Json table = parameterTable().describe("fat-grafting");
    EXPECT_EQ(table["parameters"][0]["key"], "volume_cm3");
    EXPECT_EQ(table["parameters"][0]["unit"], "cm³");
    EXPECT_EQ(table["parameters"][0]["step"], 0.5);
    EXPECT_EQ(parameterSchema()["feather_mm"]["group"], "region");
}

}  // namespace
}  // namespace planner::fat_grafting
