#include "logic/cli_plan.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "logic/cli_flags.h"
#include "logic/compare_job.h"
#include "logic/parameters.h"
#include "planner/parse_number.h"
#include "planner/units.h"

namespace planner::compare {
namespace {

std::string flagList() {
    std::string list = "compare takes";
    for (const auto& f : cliFlags()) list += " --" + f.name;
    return list;
}

bool switchValue(const std::string& name, const std::string& v) {
    if (v == "true" || v == "on" || v == "yes") return true;
    if (v == "false" || v == "off" || v == "no") return false;
    throw std::invalid_argument("--" + name + " takes no value (got \"" + v + "\")");
}

}  // namespace

Json cliParameters(const Json& flags) {
    Json params = Json::object();
    for (const auto& f : cliFlags())
        if (!f.param.empty() && f.kind != sdk::CliFlagKind::Switch && flags.contains(f.name)) {
            const Json& v = flags[f.name];
            params[f.param] = v.is_string() ? v.get<std::string>() : v.dump();
        }
    try {
        applyParameters(Parameters{}, params);
    } catch (const std::invalid_argument& e) {
        // "keep_fraction must ..." -> "--keep-fraction must ..."
        std::string message = e.what();
        for (size_t i = 0; i < message.size() && message[i] != ' ' && message[i] != ':'; ++i)
            if (message[i] == '_') message[i] = '-';
        throw std::invalid_argument("--" + message);
    }
    return params;
}

Json cliPlan(const Json& flags) {
    if (!flags.is_object()) throw std::invalid_argument("cli.plan needs {\"flags\": {...}}");
    for (auto it = flags.begin(); it != flags.end(); ++it)
        if (!sdk::findCliFlag(cliFlags(), it.key()))
            throw std::invalid_argument("unknown flag --" + it.key() + " (" + flagList() + ")");
    auto text = [&](const char* key) -> std::string {
        if (!flags.contains(key)) return {};
        const Json& v = flags[key];
        return v.is_string() ? v.get<std::string>() : v.dump();
    };
    auto has = [&](const char* key) { return flags.contains(key); };
    auto required = [&](const char* key) {
        const std::string v = text(key);
        if (v.empty() || v == "true") throw std::invalid_argument(std::string("compare needs --") + key + " VALUE");
        return v;
    };
    const std::string a = required("a");
    const std::string out = required("out");
    const bool mirror = has("mirror") && switchValue("mirror", text("mirror"));
    const bool force = has("force") && switchValue("force", text("force"));
    if (mirror && has("b")) throw std::invalid_argument("--mirror compares --a with its own mirror image: leave out --b");
    if (!mirror && !has("b")) throw std::invalid_argument("compare needs --b FILE (or --mirror)");
    const std::string unitsText = text("units").empty() ? "dm" : text("units");
    if (!parseLengthUnit(unitsText)) throw std::invalid_argument("--units must be mm, cm, dm or m, not \"" + unitsText + "\"");
    const double scale = has("scale") ? parseDecimal(text("scale"), "--scale", 1e-9, 1e9) : 1.0;

    // Every parameter is checked now, before any work, by the same code the panel's params.set uses.
    Json params = cliParameters(flags);
    params["mirror"] = mirror;
    const Parameters checked = applyParameters(Parameters{}, params);  // cliParameters checked them
    if (checked.mirrorFromLandmarks && !mirror) throw std::invalid_argument("--mirror-plane is used with --mirror");
    const bool mirrorPairs = mirror && checked.mirrorFromLandmarks;
    if (mirrorPairs && (!has("landmarks-a") || !has("landmarks-b")))
        throw std::invalid_argument("--mirror-plane landmarks needs --landmarks-a FILE (one side of A) and --landmarks-b FILE "
                                    "(their partners on the other side)");
    const bool landmarks = (checked.align == Align::Landmarks || checked.align == Align::LandmarksThenIcp) && !mirror;
    if (landmarks && (!has("landmarks-a") || !has("landmarks-b")))
        throw std::invalid_argument("--align " + std::string(alignName(checked.align)) + " needs --landmarks-a FILE and --landmarks-b FILE");
    if (!landmarks && !mirrorPairs && (has("landmarks-a") || has("landmarks-b")))
        throw std::invalid_argument("--landmarks-a/--landmarks-b are used with --align landmarks or landmarks+icp, "
                                    "or with --mirror --mirror-plane landmarks");
    if (has("injected-cm3") && !has("markers"))
        throw std::invalid_argument("--injected-cm3 needs --markers (the graft's outline)");

    const Json failOn = Json::array({"error"});
    const Json outArgs{{"out", out}, {"force", force}};
    Json exportArgs = outArgs;
    if (has("out-format")) {
        const std::string f = text("out-format");
        const auto& choices = sdk::findCliFlag(cliFlags(), "out-format")->choices;
        if (std::find(choices.begin(), choices.end(), f) == choices.end())
            throw std::invalid_argument("--out-format must be input, ply, stl, obj, vtk or vtp, not \"" + f + "\"");
        exportArgs["format"] = f;
    }
    Json steps = Json::array();
    steps.push_back({{"call", "export.check"}, {"args", outArgs}});
    steps.push_back({{"load_model", a}, {"units", unitsText}, {"scale", scale}, {"as", "a"}});
    Json select{{"a", "${a}"}};
    if (!mirror) {
        steps.push_back({{"load_model", required("b")}, {"units", unitsText}, {"scale", scale}, {"as", "b"}});
        select["b"] = "${b}";
    }
    steps.push_back({{"call", "select"}, {"args", select}});
    if (has("markers")) {
        Json markersArgs{{"path", required("markers")}};
        if (has("markup")) markersArgs["markup"] = required("markup");  // which markup of a scene's file
        steps.push_back({{"call", "markers.load"}, {"args", markersArgs}});
    }
    if (landmarks || mirrorPairs) {
        steps.push_back({{"call", "landmarks.load"}, {"args", {{"model", "a"}, {"path", required("landmarks-a")}}}});
        steps.push_back({{"call", "landmarks.load"}, {"args", {{"model", "b"}, {"path", required("landmarks-b")}}}});
    }
    steps.push_back({{"call", "params.set"}, {"args", params}});
    steps.push_back({{"call", "compare.start"}, {"args", Json::object()}});
    steps.push_back({{"wait_for", "completed"}, {"timeout_s", 600}, {"fail_on", failOn}});
    steps.push_back({{"call", "export"}, {"args", exportArgs}, {"print", true}});
    return Json{{"module", "compare"}, {"steps", steps}};
}

}  // namespace planner::compare
