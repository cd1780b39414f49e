#include "logic/cli_plan.h"

#include <map>
#include <stdexcept>
#include <string>

namespace planner::fat_grafting {

Json cliPlan(const Json& flags) {
    if (!flags.is_object()) throw std::invalid_argument("cli.plan needs {\"flags\": {...}}");
    // flag -> params.set key
    static const std::map<std::string, std::string> paramFlags = {
        {"volume-cm3", "volume_cm3"},       {"closing", "closing"},
        {"solver", "solver"},               {"gravity", "gravity"},
        {"density", "density_kg_m3"},       {"stiffness", "stiffness_n_per_m"},
        {"damping", "damping"},             {"tolerance", "tolerance"},
        {"time-budget-s", "time_budget_s"}, {"target-edge-mm", "target_edge_mm"},
        {"snap-tolerance-mm", "snap_tolerance_mm"}, {"tissue-thickness-mm", "tissue_thickness_mm"},
        {"preset", "preset"},               {"bending-stiffness-n-m", "bending_stiffness_n_m"},
        {"clamped-rim", "clamped_rim"},     {"hydrostatic-load", "hydrostatic_load"},
        {"deep-layer", "deep_layer"},       {"deep-layer-stiffness-n-m3", "deep_layer_stiffness_n_m3"},
        {"outline", "outline"},             {"feather-mm", "feather_mm"}};
    auto text = [&](const char* key) -> std::string {
        if (!flags.contains(key)) return {};
        const Json& v = flags[key];
        return v.is_string() ? v.get<std::string>() : v.dump();
    };
    Json params = Json::object();
    for (auto it = flags.begin(); it != flags.end(); ++it) {
        const std::string& key = it.key();
        if (key == "model" || key == "units" || key == "scale" || key == "markers" || key == "out") continue;
        auto p = paramFlags.find(key);
        if (p == paramFlags.end())
            throw std::invalid_argument("unknown flag --" + key +
                                        " (fat-grafting takes --model --units --scale --markers --volume-cm3 --closing "
                                        "--solver --gravity --density --stiffness --damping --tolerance "
                                        "--time-budget-s --target-edge-mm --snap-tolerance-mm --tissue-thickness-mm --preset "
                                        "--bending-stiffness-n-m --clamped-rim --hydrostatic-load --deep-layer "
                                        "--deep-layer-stiffness-n-m3 --outline --feather-mm --out)");
        params[p->second] = it.value().is_string() ? it.value() : Json(it.value().dump());
    }
    for (const char* required : {"model", "markers", "volume-cm3", "out"})
        if (text(required).empty() || text(required) == "true")
            throw std::invalid_argument(std::string("fat-grafting needs --") + required);
    const std::string unitsText = text("units").empty() ? "dm" : text("units");
    double scale = 1.0;
    if (!text("scale").empty()) {
        try {
            std::size_t used = 0;
            scale = std::stod(text("scale"), &used);
            if (used != text("scale").size()) throw std::invalid_argument("");
        } catch (...) {
            throw std::invalid_argument("--scale must be a number, not \"" + text("scale") + "\"");
        }
        if (!(scale > 0)) throw std::invalid_argument("--scale must be positive");
    }
    const Json failOn = Json::array({"error"});
    Json steps = Json::array();
    steps.push_back({{"load_model", text("model")}, {"units", unitsText}, {"scale", scale}, {"as", "model"}});
    steps.push_back({{"call", "select_model"}, {"args", {{"model_id", "${model}"}}}});
    steps.push_back({{"call", "markers.load"}, {"args", {{"path", text("markers")}}}});
    steps.push_back({{"call", "params.set"}, {"args", params}});
    steps.push_back({{"call", "region.confirm"}, {"args", Json::object()}});
    steps.push_back({{"wait_for", "region.ready"}, {"timeout_s", 120}, {"fail_on", failOn}});
    steps.push_back({{"call", "simulate.start"}, {"args", Json::object()}});
    steps.push_back({{"wait_for", "completed"}, {"timeout_s", 600}, {"fail_on", failOn}});
    steps.push_back({{"call", "export"}, {"args", {{"out", text("out")}}}, {"print", true}});
    return Json{{"module", "fat-grafting"}, {"steps", steps}};
}

}  // namespace planner::fat_grafting
