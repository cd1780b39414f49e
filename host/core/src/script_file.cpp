#include "planner/host/script_file.h"

#include <stdexcept>

#include "planner/read_file.h"

namespace planner::host {

Json parseScript(const std::string& text, const std::string& name) {
    Json script = Json::parse(text, nullptr, false);
    if (script.is_discarded()) throw std::runtime_error(name + ": a script is JSON, and this is not");
    if (!script.is_object() || !script.contains("module") || !script.contains("steps"))
        throw std::runtime_error(name + ": a script is a JSON object with \"module\" and \"steps\"");
    if (!script["module"].is_string() || script["module"].get<std::string>().empty())
        throw std::runtime_error(name + ": the script's \"module\" is a module id (a string)");
    if (!script["steps"].is_array()) throw std::runtime_error(name + ": the script's \"steps\" is a list");
    return script;
}

Json readScriptFile(const std::string& path) {
    try {
        return parseScript(readRegularFile(path, kMaxScriptFileBytes, "script"), path);
    } catch (const FileReadError& e) {
        throw std::runtime_error(std::string("cannot open the script ") + e.what());
    }
}

}  // namespace planner::host
