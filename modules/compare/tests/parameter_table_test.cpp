// compare's one parameter table (logic/parameter_table.cpp) against its Parameters and CLI flags.
#include <gtest/gtest.h>

#include "logic/cli_flags.h"
#include "logic/parameter_table.h"
#include "logic/parameters.h"
#include "parameter_table_check.h"

namespace planner::compare {
namespace {

TEST(CompareParameterTable, EveryEntryRoundTripsIsRangeCheckedAndDefaultsToParameters) {
    planner::test::expectParameterTableHoldsToParameters<Parameters>(
        parameterTable(), [](const Parameters& p, const Json& j) { return applyParameters(p, j); },
        [](const Parameters& p) { return toJson(p); });
}

TEST(CompareParameterTable, MessagesAndFlags) {
    auto refusal = [](const Json& patch) -> std::string {
        try {
            applyParameters(Parameters{}, patch);
        } catch (const std::invalid_argument& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(refusal({{"exclude_margin_mm", 101}}), "exclude_margin_mm must be between 0 and 100 mm (got 101)");
    EXPECT_EQ(refusal({{"align", "best"}}), "align must be \"icp\", \"landmarks\", \"landmarks+icp\" or \"none\"");
    EXPECT_EQ(refusal({{"mirror", "sometimes"}}), "mirror must be on or off");
    EXPECT_EQ(applyParameters(Parameters{}, {{"max_iterations", "80"}}).maxIterations, 80);
    EXPECT_EQ(sdk::findCliFlag(cliFlags(), "mirror")->kind, sdk::CliFlagKind::Switch);
    EXPECT_EQ(sdk::findCliFlag(cliFlags(), "injected-cm3")->unit, "cm3");
    EXPECT_EQ(sdk::findCliFlag(cliFlags(), "keep-fraction")->defaultValue, "0.9");
}

}  // namespace
}  // namespace planner::compare
