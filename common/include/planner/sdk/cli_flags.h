#pragma once
// A module's `planner-cli run MODULE` flags, written once: the module's cli.plan checks flag
// names against the table and maps them to its params.set keys, and its `cli.flags` command
// returns the table (cliFlagsJson) for planner-cli's `--help` and `--xml` (Slicer's Execution
// Model). The values themselves are checked by the module's applyParameters; a test of each
// module holds the table's range and default to what applyParameters and Parameters{} say.
#include <string>
#include <vector>

#include "planner/json.h"

namespace planner::sdk {

enum class CliFlagKind { InputFile, OutputDir, Number, Integer, Choice, Switch, Text };

struct CliFlag {
    std::string name;          // without "--"
    std::string param;         // the params.set key it fills, or "" (handled by cli.plan itself)
    CliFlagKind kind = CliFlagKind::Text;
    std::string unit;          // "mm", "cm3", "kg/m3", ... or ""
    double min = 0, max = 0;   // Number/Integer: the accepted range (inclusive)
    std::vector<std::string> choices;  // Choice: the accepted values
    std::string defaultValue;  // as typed on the command line; "" = none
    bool required = false;
    std::string help;          // one line for the user
    std::string fileTypes;     // InputFile: extensions, e.g. "ply,stl,obj"
};

// A value the run returns (Slicer's return parameters, `--returnparameterfile`): taken from the
// export's report, `reportKey` with dots for nesting ("follow_up.retention_percent").
struct CliReturn {
    std::string name;
    std::string reportKey;
    std::string unit;
    std::string help;
};

inline const char* cliFlagKindName(CliFlagKind k) {
    switch (k) {
    case CliFlagKind::InputFile: return "input-file";
    case CliFlagKind::OutputDir: return "output-dir";
    case CliFlagKind::Number: return "number";
    case CliFlagKind::Integer: return "integer";
    case CliFlagKind::Choice: return "choice";
    case CliFlagKind::Switch: return "switch";
    case CliFlagKind::Text: return "text";
    }
    return "text";
}

// {module, title, description, flags: [{name, kind, unit, min, max, choices, default, required,
// help, file_types}], returns: [{name, report_key, unit, help}]} — what `cli.flags` returns.
inline Json cliFlagsJson(const std::string& module, const std::string& title, const std::string& description,
                         const std::vector<CliFlag>& flags, const std::vector<CliReturn>& returns = {}) {
    Json list = Json::array();
    for (const auto& f : flags) {
        Json j{{"name", f.name}, {"kind", cliFlagKindName(f.kind)}, {"required", f.required}, {"help", f.help}};
        if (!f.unit.empty()) j["unit"] = f.unit;
        if (f.kind == CliFlagKind::Number || f.kind == CliFlagKind::Integer) {
            j["min"] = f.min;
            j["max"] = f.max;
        }
        if (!f.choices.empty()) j["choices"] = f.choices;
        if (!f.defaultValue.empty()) j["default"] = f.defaultValue;
        if (!f.fileTypes.empty()) j["file_types"] = f.fileTypes;
        list.push_back(std::move(j));
    }
    Json values = Json::array();
    for (const auto& r : returns)
        values.push_back({{"name", r.name}, {"report_key", r.reportKey}, {"unit", r.unit}, {"help", r.help}});
    return Json{{"module", module}, {"title", title}, {"description", description}, {"flags", list}, {"returns", values}};
}

// The flag of `flags` named `name`, or nullptr.
inline const CliFlag* findCliFlag(const std::vector<CliFlag>& flags, const std::string& name) {
    for (const auto& f : flags)
        if (f.name == name) return &f;
    return nullptr;
}

}  // namespace planner::sdk
