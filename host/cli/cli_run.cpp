#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "cli.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"
#include "planner/host/script_runner.h"

namespace planner::cli {
namespace {

Json readScript(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open the script");
    std::stringstream text;
    text << in.rdbuf();
    Json script = Json::parse(text.str(), nullptr, false);
    if (!script.is_object() || !script.contains("module") || !script.contains("steps"))
        throw std::runtime_error(path + ": a script is a JSON object with \"module\" and \"steps\"");
    return script;
}

// --key value pairs; a --key followed by another --key (or nothing) is "true".
Json parseFlags(const Args& args) {
    Json flags = Json::object();
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i].rfind("--", 0) != 0) throw std::runtime_error("unexpected argument '" + args[i] + "'");
        const std::string key = args[i].substr(2);
        if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
            flags[key] = args[++i];
        else
            flags[key] = "true";
    }
    return flags;
}

std::shared_ptr<host::ModuleLibrary> openModule(const std::string& id) {
    std::string refused;
    for (const auto& probe : host::discoverModules(host::moduleSearchPath(executableDir()))) {
        if (probe.descriptor.id != id) continue;
        if (!probe.ok) {
            refused = probe.message;
            continue;
        }
        std::string error;
        auto library = host::ModuleLibrary::open(probe.descriptor.path, error);
        if (!library) throw std::runtime_error(error);
        return library;
    }
    throw std::runtime_error(refused.empty() ? "no module '" + id + "' (see planner-cli modules)" : refused);
}

}  // namespace

int run(const Args& args) {
    if (args.empty()) {
        std::cerr << "usage: planner-cli run SCRIPT.json | planner-cli run MODULE --flag value ...\n";
        return 2;
    }
    const bool isScript = std::filesystem::path(args[0]).extension() == ".json" && std::filesystem::exists(args[0]);
    Json script = isScript ? readScript(args[0]) : Json{{"module", args[0]}};

    host::ModelStore store;
    host::BlockingMainThreadQueue queue;
    std::mutex logMutex;
    auto log = [&logMutex](int level, const std::string& message) {
        static const char* names[] = {"debug", "info", "warning", "error"};
        std::lock_guard<std::mutex> lock(logMutex);
        std::cerr << "[" << names[std::clamp(level, 0, 3)] << "] " << message << "\n";
    };
    host::ModuleInstance module(openModule(script["module"].get<std::string>()), store, queue, log);

    if (!isScript) {
        const Args flagArgs(args.begin() + 1, args.end());
        const host::CallResult plan = module.call("cli.plan", Json{{"flags", parseFlags(flagArgs)}});
        if (!plan.ok) {
            std::cerr << "planner-cli: " << plan.value.value("error", "the module cannot run headless") << "\n";
            return 1;
        }
        script["steps"] = plan.value.is_object() ? plan.value.value("steps", Json::array()) : plan.value;
    }
    host::ScriptRunner runner(module, store, [&queue](double seconds) { queue.pump(seconds); });
    const host::ScriptOutcome outcome =
        runner.run(script["steps"], [](const Json& printed) { std::cout << printed.dump(2) << std::endl; });
    if (!outcome.ok) {
        std::cerr << "planner-cli: " << outcome.message << "\n";
        return 1;
    }
    return 0;
}

}  // namespace planner::cli
