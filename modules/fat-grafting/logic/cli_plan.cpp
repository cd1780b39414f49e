#include "logic/cli_plan.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "logic/cli_flags.h"
#include "logic/parameters.h"
#include "planner/parse_number.h"
#include "planner/units.h"

namespace planner::fat_grafting {
namespace {

// "fat-grafting takes --model --units ...": the table's names, for an unknown flag's message.
std::string flagList() {
    std::string list = "fat-grafting takes";
    for (const auto& f : cliFlags()) list += " --" + f.name;
    return list;
}

// The parameter's own message, with its key replaced by the flag the user typed.
std::string asFlagMessage(const std::string& message, const std::string& key, const std::string& flag) {
    if (message.rfind(key, 0) == 0) return "--" + flag + message.substr(key.size());
    return "--" + flag + ": " + message;
}

}  // namespace

Json cliParameters(const Json& flags) {
    Json params = Json::object();
    for (auto it = flags.begin(); it != flags.end(); ++it) {
        const std::string& key = it.key();
        const sdk::CliFlag* flag = sdk::findCliFlag(cliFlags(), key);
        if (!flag) throw std::invalid_argument("unknown flag --" + key + " (" + flagList() + ")");
        if (flag->param.empty()) continue;  // read below
        const std::string& param = flag->param;
        const Json value = it.value().is_string() ? it.value() : Json(it.value().dump());
        // Every value is checked now, before any work, each on its own (decimal, whole, in range).
        try {
            applyParameters(Parameters{}, Json{{param, value}});
        } catch (const ParameterError& e) {
            throw std::invalid_argument(asFlagMessage(e.what(), param, key));
        }
        params[param] = value;
    }
    return params;
}

Json cliPlan(const Json& flags) {
    if (!flags.is_object()) throw std::invalid_argument("cli.plan needs {\"flags\": {...}}");
    auto text = [&](const char* key) -> std::string {
        if (!flags.contains(key)) return {};
        const Json& v = flags[key];
        return v.is_string() ? v.get<std::string>() : v.dump();
    };
    const Json params = cliParameters(flags);
    for (const auto& f : cliFlags())  // the required ones: the table says which
        if (f.required && (text(f.name.c_str()).empty() || text(f.name.c_str()) == "true"))
            throw std::invalid_argument("fat-grafting needs --" + f.name + " VALUE");
    const std::string unitsText = text("units").empty() ? "dm" : text("units");
    if (!parseLengthUnit(unitsText)) throw std::invalid_argument("--units must be mm, cm, dm or m, not \"" + unitsText + "\"");
    const double scale = text("scale").empty() ? 1.0 : parseDecimal(text("scale"), "--scale", 1e-9, 1e9);
    if (!(scale > 0)) throw std::invalid_argument("--scale must be positive");
    bool force = false;
    if (flags.contains("force")) {
        const std::string f = text("force");
        if (f == "true" || f == "on" || f == "yes") force = true;
        else if (f == "false" || f == "off" || f == "no") force = false;
        else throw std::invalid_argument("--force takes no value (got \"" + f + "\")");
    }
    const Json failOn = Json::array({"error"});
    const Json outArgs{{"out", text("out")}, {"force", force}};
    Json exportArgs = outArgs;
    if (flags.contains("out-format")) {
        const std::string f = text("out-format");
        const auto& choices = sdk::findCliFlag(cliFlags(), "out-format")->choices;
        if (std::find(choices.begin(), choices.end(), f) == choices.end()) {
            std::string list;
            for (std::size_t i = 0; i < choices.size(); ++i)
                list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
            throw std::invalid_argument("--out-format must be " + list + ", not \"" + f + "\"");
        }
        if (f != "input") exportArgs["format"] = f;
    }
    Json steps = Json::array();
    // The output folder first: a folder that export would refuse fails now, not after the run.
    steps.push_back({{"call", "export.check"}, {"args", outArgs}});
    steps.push_back({{"load_model", text("model")}, {"units", unitsText}, {"scale", scale}, {"as", "model"}});
    steps.push_back({{"call", "select_model"}, {"args", {{"model_id", "${model}"}}}});
    Json markersArgs{{"path", text("markers")}};
    if (flags.contains("markup")) {
        if (text("markup").empty() || text("markup") == "true") throw std::invalid_argument("--markup needs a NAME or NUMBER");
        markersArgs["markup"] = text("markup");  // which markup of the file: its name or number
    }
    steps.push_back({{"call", "markers.load"}, {"args", markersArgs}});
    steps.push_back({{"call", "params.set"}, {"args", params}});
    steps.push_back({{"call", "region.confirm"}, {"args", Json::object()}});
    steps.push_back({{"wait_for", "region.ready"}, {"timeout_s", 120}, {"fail_on", failOn}});
    steps.push_back({{"call", "simulate.start"}, {"args", Json::object()}});
    steps.push_back({{"wait_for", "completed"}, {"timeout_s", 3700}, {"fail_on", failOn}});
    steps.push_back({{"call", "export"}, {"args", exportArgs}, {"print", true}});
    return Json{{"module", "fat-grafting"}, {"steps", steps}};
}

}  // namespace planner::fat_grafting
