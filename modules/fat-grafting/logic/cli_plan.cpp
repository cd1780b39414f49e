#include "logic/cli_plan.h"

#include <map>
#include <stdexcept>
#include <string>

#include "logic/parameters.h"
#include "planner/parse_number.h"
#include "planner/units.h"

namespace planner::fat_grafting {
namespace {

// flag -> params.set key
const std::map<std::string, std::string>& paramFlags() {
    static const std::map<std::string, std::string> flags = {
        {"volume-cm3", "volume_cm3"},       {"closing", "closing"},
        {"solver", "solver"},               {"gravity", "gravity"},
        {"density", "density_kg_m3"},       {"stiffness", "stiffness_n_per_m"},
        {"damping", "damping"},             {"tolerance", "tolerance"},
        {"time-budget-s", "time_budget_s"}, {"max-iterations", "max_iterations"},
        {"target-edge-mm", "target_edge_mm"},
        {"snap-tolerance-mm", "snap_tolerance_mm"}, {"tissue-thickness-mm", "tissue_thickness_mm"},
        {"preset", "preset"},               {"bending-stiffness-n-m", "bending_stiffness_n_m"},
        {"clamped-rim", "clamped_rim"},     {"hydrostatic-load", "hydrostatic_load"},
        {"deep-layer", "deep_layer"},       {"deep-layer-stiffness-n-m3", "deep_layer_stiffness_n_m3"},
        {"outline", "outline"},             {"feather-mm", "feather_mm"}};
    return flags;
}

const char* kFlagList =
    "fat-grafting takes --model --units --scale --markers --markup --volume-cm3 --closing --solver --gravity --density "
    "--stiffness --damping --tolerance --time-budget-s --max-iterations --target-edge-mm --snap-tolerance-mm "
    "--tissue-thickness-mm --preset --bending-stiffness-n-m --clamped-rim --hydrostatic-load --deep-layer "
    "--deep-layer-stiffness-n-m3 --outline --feather-mm --out --force";

// The parameter's own message, with its key replaced by the flag the user typed.
std::string asFlagMessage(const std::string& message, const std::string& key, const std::string& flag) {
    if (message.rfind(key, 0) == 0) return "--" + flag + message.substr(key.size());
    return "--" + flag + ": " + message;
}

}  // namespace

Json cliPlan(const Json& flags) {
    if (!flags.is_object()) throw std::invalid_argument("cli.plan needs {\"flags\": {...}}");
    auto text = [&](const char* key) -> std::string {
        if (!flags.contains(key)) return {};
        const Json& v = flags[key];
        return v.is_string() ? v.get<std::string>() : v.dump();
    };
    Json params = Json::object();
    for (auto it = flags.begin(); it != flags.end(); ++it) {
        const std::string& key = it.key();
        if (key == "model" || key == "units" || key == "scale" || key == "markers" || key == "markup" || key == "out" ||
            key == "force")
            continue;
        auto p = paramFlags().find(key);
        if (p == paramFlags().end()) throw std::invalid_argument("unknown flag --" + key + " (" + kFlagList + ")");
        const Json value = it.value().is_string() ? it.value() : Json(it.value().dump());
        // Every value is checked now, before any work, each on its own (decimal, whole, in range).
        try {
            applyParameters(Parameters{}, Json{{p->second, value}});
        } catch (const ParameterError& e) {
            throw std::invalid_argument(asFlagMessage(e.what(), p->second, key));
        }
        params[p->second] = value;
    }
    for (const char* required : {"model", "markers", "volume-cm3", "out"})
        if (text(required).empty() || text(required) == "true")
            throw std::invalid_argument(std::string("fat-grafting needs --") + required + " VALUE");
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
    steps.push_back({{"call", "export"}, {"args", outArgs}, {"print", true}});
    return Json{{"module", "fat-grafting"}, {"steps", steps}};
}

}  // namespace planner::fat_grafting
