#include <algorithm>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "cli.h"
#include "cli_args.h"
#include "contained_run.h"
#include "module_help.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"
#include "planner/host/script_file.h"
#include "planner/host/script_runner.h"

namespace planner::cli {
namespace {

Json parseFlags(const Args& args) {
    const FlagParse parsed = parseFlagArgs(args);
    if (!parsed.ok) throw UsageError(parsed.error);
    Json flags = Json::object();
    for (const auto& [name, value] : parsed.flags) flags[name] = value;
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

int run(const Args& args, const ChildChannel& out) {
    if (args.empty()) {
        std::cerr << "usage: planner-cli run SCRIPT.json | planner-cli run MODULE --flag value ...\n";
        return kExitUsage;
    }
    const bool isScript = std::filesystem::path(args[0]).extension() == ".json" && std::filesystem::exists(args[0]);
    Json script = isScript ? host::readScriptFile(args[0]) : Json{{"module", args[0]}};

    host::ModelStore store;
    host::BlockingMainThreadQueue queue;
    std::mutex logMutex;
    auto log = [&logMutex](int level, const std::string& message) {
        static const char* names[] = {"debug", "info", "warning", "error"};
        std::lock_guard<std::mutex> lock(logMutex);
        std::cerr << "[" << names[std::clamp(level, 0, 3)] << "] " << message << "\n";
    };
    const std::string id = script["module"].get<std::string>();
    out.moduleOpened(id);
    host::ModuleInstance module(openModule(id), store, queue, log);

    if (!isScript) {
        const Args flagArgs(args.begin() + 1, args.end());
        if (std::find(flagArgs.begin(), flagArgs.end(), "--help") != flagArgs.end() ||
            std::find(flagArgs.begin(), flagArgs.end(), "-h") != flagArgs.end()) {
            const host::CallResult flags = module.call("cli.flags", Json::object());
            if (!flags.ok || !flags.value.is_object() || !flags.value.contains("flags")) {
                std::cerr << "planner-cli: module '" << id << "' does not describe its flags (no cli.flags)\n";
                return kExitUsage;
            }
            out.printText(moduleHelpText(flags.value));
            return kExitOk;
        }
        const host::CallResult plan = module.call("cli.plan", Json{{"flags", parseFlags(flagArgs)}});
        if (!plan.ok) {
            // The module read the flags and refused them: a usage error.
            const Json error = plan.value.is_object() ? plan.value.value("error", Json()) : Json();
            std::cerr << "planner-cli: " << (error.is_string() ? error.get<std::string>() : "the module cannot run headless")
                      << "\n";
            return kExitUsage;
        }
        script["steps"] = plan.value.is_object() ? plan.value.value("steps", Json::array()) : plan.value;
    }
    host::ScriptRunner runner(module, store, [&queue](double seconds) { queue.pump(seconds); });
    const host::ScriptOutcome outcome =
        runner.run(script["steps"], [&out](const Json& printed) { out.print(printed); });
    if (!outcome.ok) {
        std::cerr << "planner-cli: " << outcome.message << "\n";
        return outcome.exitCode != 0 ? outcome.exitCode : kExitRefused;
    }
    if (outcome.exitCode != 0) {
        std::cerr << "planner-cli: "
                  << (outcome.exitReason.empty() ? "the module reported exit code " + std::to_string(outcome.exitCode)
                                                 : outcome.exitReason)
                  << "\n";
        return outcome.exitCode;
    }
    return kExitOk;
}

}  // namespace planner::cli
