#pragma once
// Holds a module's CLI flag table (planner/sdk/cli_flags.h) to its parameters: every range end
// is accepted and one step past it refused by the module's own applyParameters, every choice
// accepted and a made-up one refused, and every default is what Parameters{} holds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/sdk/cli_flags.h"

namespace planner::test {

// `apply` applies a patch {key: value} to default parameters (throws when refused);
// `defaults` is toJson(Parameters{}).
inline void expectFlagTableAgreesWithParameters(const std::vector<sdk::CliFlag>& flags,
                                                const std::function<void(const Json&)>& apply, const Json& defaults) {
    auto accepted = [&](const std::string& key, const Json& v) {
        try {
            apply(Json{{key, v}});
            return true;
        } catch (const std::exception&) {
            return false;
        }
    };
    for (const auto& f : flags) {
        if (f.param.empty()) continue;
        SCOPED_TRACE("--" + f.name);
        const Json d = defaults.at(f.param);
        if (f.kind == sdk::CliFlagKind::Number || f.kind == sdk::CliFlagKind::Integer) {
            const bool whole = f.kind == sdk::CliFlagKind::Integer;
            const double below = whole ? f.min - 1 : f.min - std::max(std::abs(f.min) * 0.01, 1e-300);
            const double above = whole ? f.max + 1 : f.max + std::max(std::abs(f.max) * 0.01, 1e-300);
            EXPECT_TRUE(accepted(f.param, whole ? Json(static_cast<long long>(f.min)) : Json(f.min)));
            EXPECT_TRUE(accepted(f.param, whole ? Json(static_cast<long long>(f.max)) : Json(f.max)));
            EXPECT_FALSE(accepted(f.param, whole ? Json(static_cast<long long>(below)) : Json(below)));
            EXPECT_FALSE(accepted(f.param, whole ? Json(static_cast<long long>(above)) : Json(above)));
            ASSERT_TRUE(d.is_number());
            EXPECT_NEAR(std::stod(f.defaultValue), d.get<double>(), 1e-12 * std::abs(d.get<double>()));
        } else if (f.kind == sdk::CliFlagKind::Choice) {
            for (const auto& c : f.choices) EXPECT_TRUE(accepted(f.param, c)) << c;
            EXPECT_FALSE(accepted(f.param, "no-such-choice"));
            const std::string shown = d.is_boolean() ? (d.get<bool>() ? "on" : "off") : d.get<std::string>();
            EXPECT_EQ(f.defaultValue, shown);
        } else if (f.kind == sdk::CliFlagKind::Switch) {
            EXPECT_TRUE(accepted(f.param, true));
            EXPECT_TRUE(d.is_boolean() && !d.get<bool>()) << "a switch is off unless given";
        }
    }
}

}  // namespace planner::test
