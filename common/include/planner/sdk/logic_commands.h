#pragma once
// What every module logic's commands() and call() share: an entry of the command table, the
// arguments every module reads the same way, models.list, and call()'s error boundary. A failure is sdk::CommandError
// (a logic's UserError), whose message the user reads.
#include <optional>
#include <string>

#include "planner/sdk/error_boundary.h"

#include "planner/json.h"
#include "planner/sdk/logic_host.h"
#include "planner/sdk/module.h"

namespace planner::sdk {

// One entry of commands(): {name, description, args}.
inline Json commandEntry(const char* name, const char* description, Json args = Json::object()) {
    return Json{{"name", name}, {"description", description}, {"args", std::move(args)}};
}

// args[key], a non-empty string.
inline std::string requiredStringArg(const Json& args, const char* key) {
    if (!args.contains(key) || !args[key].is_string() || args[key].get<std::string>().empty())
        throw CommandError(std::string("\"") + key + "\" is required (a string)");
    return args[key].get<std::string>();
}

// args[key], a boolean; false when it is absent.
inline bool optionalBoolArg(const Json& args, const char* key) {
    if (!args.contains(key)) return false;
    if (!args[key].is_boolean()) throw CommandError(std::string("\"") + key + "\" must be true or false");
    return args[key].get<bool>();
}

// models.list's answer: the store's models, [{id, name, vertex_count, triangle_count}].
inline Json modelListJson(LogicHost& host) {
    Json out = Json::array();
    for (const auto& m : host.listModels())
        out.push_back({{"id", m.id}, {"name", m.name}, {"vertex_count", m.vertexCount}, {"triangle_count", m.triangleCount}});
    return out;
}

// A logic's call() behind the module call's error boundary: `dispatch()` answers the command,
// or std::nullopt for one the logic does not know. A CommandError passes as it is; another
// exception becomes the message userMessageFor gives (the detail of an internal error to the
// host's log) about "MODULE METHOD".
template <class Dispatch>
Json callBehindErrorBoundary(const std::string& moduleId, const std::string& method, LogicHost& host, Dispatch&& dispatch) {
    std::optional<Json> answer;
    try {
        answer = dispatch();
    } catch (const CommandError&) {
        throw;
    } catch (const std::exception& e) {
        throw CommandError(userMessageFor(e, moduleId + " " + method, [&host](const std::string& d) { host.logError(d); }));
    } catch (...) {
        host.logError("internal error in " + moduleId + " " + method + ": an unknown exception");
        throw CommandError("internal error in " + moduleId + " " + method + " (the details are in the log)");
    }
    if (!answer) throw CommandError("unknown command \"" + method + "\" (see the module's commands)");
    return std::move(*answer);
}

}  // namespace planner::sdk
