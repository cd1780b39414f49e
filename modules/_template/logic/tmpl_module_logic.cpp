#include "tmpl_module_logic.h"

#include <optional>
#include <vector>

#include "planner/parse_number.h"
#include "planner/sdk/cli_flags.h"
#include "planner/sdk/logic_commands.h"
#include "planner/sdk/module_state.h"

namespace planner::tmpl_module {

double compute(const Parameters& p, double x) { return p.scale * x; }

namespace {

// planner-cli run tmpl-module --x X [--scale S]: the parameter's flag comes from the table.
std::vector<sdk::CliFlag> tmplModuleCliFlags() {
    std::vector<sdk::CliFlag> flags = parameterTable().cliFlags();
    sdk::CliFlag x;
    x.name = "x";
    x.kind = sdk::CliFlagKind::Number;
    x.min = -1e9;
    x.max = 1e9;
    x.required = true;
    x.help = "the number compute takes";
    flags.insert(flags.begin(), x);
    return flags;
}

// The script planner-cli runs: the same commands the panel calls.
Json tmplModuleCliPlan(const Json& flags) {
    if (!flags.is_object()) throw sdk::CommandError("cli.plan needs {\"flags\": {...}}");
    Json patch = Json::object();
    for (auto it = flags.begin(); it != flags.end(); ++it)
        if (it.key() != "x") {
            if (!parameterTable().find(it.key())) throw sdk::CommandError("unknown flag --" + it.key() + " (see --help)");
            patch[it.key()] = it.value();
        }
    if (!flags.contains("x") || !flags["x"].is_string()) throw sdk::CommandError("--x is required (a number)");
    double x = 0;
    try {
        x = parseDecimal(flags["x"].get<std::string>(), "--x", -1e9, 1e9);
        parameterTable().apply(Parameters{}, patch);  // every value checked before any work (exit 2)
    } catch (const NumberError& e) {
        throw sdk::CommandError(e.what());
    } catch (const sdk::ParameterError& e) {
        throw sdk::CommandError(e.what());
    }
    return Json{{"steps", Json::array({
                              {{"call", "params.set"}, {"args", patch}},
                              {{"call", "compute"}, {"args", {{"x", x}}}, {"print", true}},
                          })}};
}

}  // namespace

Json TmplModuleLogic::commands() const {
    return Json::array({
        sdk::commandEntry("state", "READY, the parameters and the last answer of compute"),
        sdk::commandEntry("params.table", "the parameters: key, unit, range, label, help, default"),
        sdk::commandEntry("params.set", "changes parameters: {key: value}", parameterTable().schema()),
        sdk::commandEntry("compute", "y = scale * x", Json{{"x", "a number"}}),
        sdk::commandEntry("cli.flags", "the flags of `planner-cli run tmpl-module` (for --help, --xml)"),
        sdk::commandEntry("cli.plan", "the script `planner-cli run tmpl-module --x X [--scale S]` runs"),
    });
}

Json TmplModuleLogic::call(const std::string& method, const Json& args) {
    return sdk::callBehindErrorBoundary(kModuleId, method, host_, [&]() -> std::optional<Json> { return dispatch(method, args); });
}

Json TmplModuleLogic::dispatch(const std::string& method, const Json& args) {
    if (method == "state") return sdk::toJson(state());
    if (method == "params.table") return parameterTable().describe(kModuleId);
    if (method == "params.set") {
        try {
            params_ = parameterTable().apply(params_, args);
        } catch (const sdk::ParameterError& e) {
            throw sdk::CommandError(e.what());
        }
        host_.postEvent(sdk::stateEvent(state()));
        return parameterTable().toJson(params_);
    }
    if (method == "compute") {
        const Json x = args.value("x", Json());
        if (!x.is_number()) throw sdk::CommandError("\"x\" is required (a number)");
        last_ = Json{{"x", x.get<double>()}, {"scale", params_.scale}, {"y", compute(params_, x.get<double>())}};
        host_.postEvent(sdk::stateEvent(state()));
        return last_;
    }
    if (method == "cli.flags")
        return sdk::cliFlagsJson(kModuleId, "Tmpl module", "y = scale * x", tmplModuleCliFlags());
    if (method == "cli.plan") return tmplModuleCliPlan(args.value("flags", Json::object()));
    throw sdk::CommandError("unknown command \"" + method + "\" (see the module's commands)");
}

// The panel redraws from this alone: the `state` command's answer and the `state` event.
sdk::ModuleState TmplModuleLogic::state() const {
    return sdk::ModuleState{"READY", Json{{"parameters", parameterTable().toJson(params_)}, {"last", last_}}};
}

}  // namespace planner::tmpl_module
