#pragma once
// A module's parameters, each written once: its params.set key, CLI flag, kind, unit, range,
// choices, panel label, one-line help and group, with a getter and a setter into the module's
// own Parameters struct. From the table come the check of params.set (applyParameters), toJson,
// the command schema, the panel's form (params.table), the CLI flags (and so --help, --xml and
// the Python keywords) and docs/PARAMETERS.md. The defaults are read from Parameters{}, never
// written here.
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "planner/export.h"
#include "planner/json.h"
#include "planner/sdk/cli_flags.h"

namespace planner::sdk {

// A value the table refuses; the message names the key, the accepted values and the unit.
class PLANNER_API ParameterError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// How a value is written. OnOff takes on/off on the CLI, Switch is a bare CLI flag (--mirror);
// both are booleans in params.set.
enum class ParamKind { Number, Integer, Choice, OnOff, Switch, Vector3, Text };
// Basic: the panel shows it; Advanced: folded away; Region: changing it needs region.confirm again.
enum class ParamGroup { Basic, Advanced, Region };

struct ParamSpec {
    std::string key{};      // the params.set / toJson name
    std::string flag{};     // the CLI flag without "--"; "" = not on the command line
    ParamKind kind = ParamKind::Number;
    std::string unit{};     // as a person reads it: "cm³", "kg/m³", "N m"; "" = none
    double min = 0, max = 0;  // Number, Integer: the accepted range (inclusive)
    double step = 0;        // the panel's step; 0 = any
    std::vector<std::string> choices{};  // Choice: the accepted values
    std::string label{};    // the panel's label
    std::string help{};     // one line
    ParamGroup group = ParamGroup::Basic;
    bool required = false;  // the CLI must give it
    bool first = false;     // applied before the other keys of the same patch (a preset)
    std::vector<std::string> choiceLabels{};  // Choice: what the panel shows for each (optional)
};

PLANNER_API const char* paramKindName(ParamKind kind);
PLANNER_API const char* paramGroupName(ParamGroup group);

// `value` checked against `spec` and normalised: Number a double, Integer an integer, Choice the
// string, OnOff/Switch a boolean, Vector3 [x, y, z], Text a string. Strings as the CLI passes
// them ("12.5", "on") are read strictly (planner/parse_number.h). Throws ParameterError.
PLANNER_API Json checkParameterValue(const ParamSpec& spec, const Json& value);

// {key, kind, unit, min, max, step, choices, choice_labels, label, help, group, flag, required,
// first, default}
PLANNER_API Json paramSpecJson(const ParamSpec& spec, const Json& defaultValue);
// The CLI's spelling of a unit ("cm³" -> "cm3"): --help and Slicer's XML are ASCII.
PLANNER_API std::string asciiUnit(const std::string& unit);
// The flag of `spec` (which has one), its default as typed on the command line.
PLANNER_API CliFlag cliFlagFor(const ParamSpec& spec, const Json& defaultValue);
// The reference of docs/PARAMETERS.md for one module: `table` is what params.table returns.
PLANNER_API std::string parameterTableMarkdown(const Json& table);

template <class P>
struct Parameter {
    ParamSpec spec;
    std::function<Json(const P&)> get;                  // the value as toJson writes it
    std::function<void(P&, const Json& checked)> set;   // `checked` as checkParameterValue gives it; may throw ParameterError
};

template <class P>
class ParameterTable {
public:
    explicit ParameterTable(std::vector<Parameter<P>> entries) : entries_(std::move(entries)) {}

    const std::vector<Parameter<P>>& entries() const { return entries_; }

    const Parameter<P>* find(const std::string& key) const {
        for (const auto& e : entries_)
            if (e.spec.key == key) return &e;
        return nullptr;
    }

    // `base` with the keys of `patch` applied: the `first` ones (a preset), then the others.
    // Unknown keys and refused values throw ParameterError; `base` is never half changed.
    P apply(const P& base, const Json& patch) const {
        if (!patch.is_object()) throw ParameterError("the parameters must be a JSON object");
        for (auto it = patch.begin(); it != patch.end(); ++it)
            if (!find(it.key())) throw ParameterError("unknown parameter \"" + it.key() + "\" (the parameters: " + keyList() + ")");
        P p = base;
        for (const bool firstPass : {true, false})
            for (const auto& e : entries_)
                if (e.spec.first == firstPass && patch.contains(e.spec.key))
                    e.set(p, checkParameterValue(e.spec, patch.at(e.spec.key)));
        return p;
    }

    Json toJson(const P& p) const {
        Json out = Json::object();
        for (const auto& e : entries_) out[e.spec.key] = e.get(p);
        return out;
    }

    // True when a parameter of `group` differs between `a` and `b`.
    bool differIn(ParamGroup group, const P& a, const P& b) const {
        for (const auto& e : entries_)
            if (e.spec.group == group && e.get(a) != e.get(b)) return true;
        return false;
    }

    // params.table: {module, parameters: [paramSpecJson ...]} in the table's order, defaults from P{}.
    Json describe(const std::string& module) const {
        const P defaults{};
        Json list = Json::array();
        for (const auto& e : entries_) list.push_back(paramSpecJson(e.spec, e.get(defaults)));
        return Json{{"module", module}, {"parameters", list}};
    }

    // The params.set entry of commands(): {key: paramSpecJson}.
    Json schema() const {
        const P defaults{};
        Json out = Json::object();
        for (const auto& e : entries_) out[e.spec.key] = paramSpecJson(e.spec, e.get(defaults));
        return out;
    }

    // The CLI flags of the entries that have one, in the table's order.
    std::vector<CliFlag> cliFlags() const {
        const P defaults{};
        std::vector<CliFlag> flags;
        for (const auto& e : entries_)
            if (!e.spec.flag.empty()) flags.push_back(cliFlagFor(e.spec, e.get(defaults)));
        return flags;
    }

private:
    std::string keyList() const {
        std::string list;
        for (const auto& e : entries_) list += (list.empty() ? "" : ", ") + e.spec.key;
        return list;
    }

    std::vector<Parameter<P>> entries_;
};

}  // namespace planner::sdk
