#pragma once
// Holds a module's parameter table (planner/sdk/parameter_table.h) to its Parameters: every
// entry round-trips (a value set through applyParameters comes back from toJson, and toJson read
// again gives the same parameters), a number past its range is refused with the entry's key and
// unit in the message, and the table's defaults are what Parameters{} holds.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "planner/json.h"
#include "planner/sdk/parameter_table.h"

namespace planner::test {

// Values of the entry other than the default (both range ends, every choice, on and off).
inline std::vector<Json> valuesOfEntry(const sdk::ParamSpec& s) {
    switch (s.kind) {
    case sdk::ParamKind::Number: return {s.min, s.max, 0.5 * (s.min + s.max)};
    case sdk::ParamKind::Integer: return {static_cast<long long>(s.min), static_cast<long long>(s.max)};
    case sdk::ParamKind::Choice: {
        std::vector<Json> out;
        for (const auto& c : s.choices) out.push_back(c);
        return out;
    }
    case sdk::ParamKind::OnOff:
    case sdk::ParamKind::Switch: return {true, false};
    case sdk::ParamKind::Vector3: return {Json::array({0.0, 0.0, 1.0}), Json::array({1.0, 0.0, 0.0})};
    case sdk::ParamKind::Text: return {"some text"};
    }
    return {};
}

template <class P>
void expectParameterTableHoldsToParameters(const sdk::ParameterTable<P>& table,
                                           const std::function<P(const P&, const Json&)>& apply,
                                           const std::function<Json(const P&)>& toJson) {
    const Json defaults = toJson(P{});
    const Json described = table.describe("m")["parameters"];
    ASSERT_EQ(described.size(), table.entries().size());
    ASSERT_EQ(defaults.size(), table.entries().size()) << "toJson writes a key the table does not have, or misses one";
    for (std::size_t i = 0; i < table.entries().size(); ++i) {
        const sdk::ParamSpec& s = table.entries()[i].spec;
        SCOPED_TRACE(s.key);
        EXPECT_EQ(described[i]["default"], defaults.at(s.key)) << "the table's default is not Parameters{}'s";
        EXPECT_FALSE(s.label.empty());
        EXPECT_FALSE(s.help.empty());
        for (const Json& v : valuesOfEntry(s)) {
            const Json once = toJson(apply(P{}, Json{{s.key, v}}));
            EXPECT_EQ(once.at(s.key), v);  // the test vectors are unit vectors: normalising keeps them
            EXPECT_EQ(toJson(apply(P{}, once)), once) << "toJson read again gives other parameters (" << v << ")";
            EXPECT_EQ(toJson(apply(apply(P{}, once), defaults)), defaults) << "back to the defaults";
        }
        if (s.kind == sdk::ParamKind::Number || s.kind == sdk::ParamKind::Integer) {
            const double past = s.max + std::max(std::abs(s.max), 1.0);
            const Json value = s.kind == sdk::ParamKind::Integer ? Json(static_cast<long long>(past)) : Json(past);
            try {
                apply(P{}, Json{{s.key, value}});
                ADD_FAILURE() << value << " was accepted";
            } catch (const std::invalid_argument& e) {
                const std::string m = e.what();
                EXPECT_EQ(m.rfind(s.key + " must be", 0), 0u) << m;
                if (!s.unit.empty()) {
                    EXPECT_NE(m.find(s.unit), std::string::npos) << m;
                }
            }
        }
    }
    try {
        apply(P{}, Json{{"no_such_parameter", 1}});
        ADD_FAILURE() << "an unknown key was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_parameter"), std::string::npos) << e.what();
    }
}

}  // namespace planner::test
