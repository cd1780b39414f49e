#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>

#include "cli.h"
#include "cli_args.h"
#include "contained_run.h"
#include "module_help.h"
#include "module_sem.h"
#include "planner/host/blocking_queue.h"
#include "planner/host/module_instance.h"
#include "planner/host/module_library.h"
#include "planner/host/script_file.h"
#include "planner/host/script_runner.h"
#include "planner/sdk/parameter_table.h"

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

namespace {

// Progress of the whole script: the wait_for steps in turn, each job's fraction within its share.
class ProgressReporter {
public:
    ProgressReporter(const Json& steps, const std::string& mode, const ChildChannel& out) : mode_(mode), out_(out) {
        for (const auto& step : steps)
            if (step.is_object() && step.contains("wait_for") && step["wait_for"].is_string())
                waits_.push_back(step["wait_for"].get<std::string>());
    }
    void start(const std::string& module) {
        if (mode_ == "slicer")
            out_.printText("<filter-start>\n<filter-name>" + module + "</filter-name>\n<filter-comment>planner-cli run " +
                           module + "</filter-comment>\n</filter-start>\n");
    }
    void event(const Json& e) {
        const std::string type = e.is_object() ? e.value("type", std::string()) : std::string();
        if (done_ < waits_.size() && type == waits_[done_]) {
            ++done_;
            show(1.0 * static_cast<double>(done_) / static_cast<double>(waits_.size()), type);
        } else if (type == "progress" && !waits_.empty()) {
            const double f = e.contains("fraction") && e["fraction"].is_number() ? e["fraction"].get<double>() : 0.0;
            show((static_cast<double>(done_) + std::clamp(f, 0.0, 1.0)) / static_cast<double>(waits_.size()),
                 e.value("stage", e.value("job", std::string())));
        }
    }
    void end() {
        show(1.0, "done");
        if (mode_ == "slicer") out_.printText("<filter-end>\n<filter-name>planner-cli</filter-name>\n</filter-end>\n");
    }

private:
    void show(double fraction, const std::string& stage) {
        // Monotonic, and only steps of 1 % (a solver reports far more often than anyone reads).
        if (fraction < shown_ + 0.01 && !(fraction >= 1.0 && shown_ < 1.0)) return;
        shown_ = fraction;
        char text[64];
        if (mode_ == "slicer") {
            std::snprintf(text, sizeof text, "<filter-progress>%.4f</filter-progress>\n", fraction);
            out_.printText(text);
        } else if (mode_ == "text") {
            std::snprintf(text, sizeof text, "[progress] %3.0f %%", 100.0 * fraction);
            std::cerr << text << (stage.empty() ? "" : " " + stage) << "\n";
        }
    }

    std::string mode_;
    const ChildChannel& out_;
    std::vector<std::string> waits_;
    std::size_t done_ = 0;
    double shown_ = -1.0;
};

}  // namespace

int run(const Args& args, const ChildChannel& out, const RunOptions& options) {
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

    Json description;  // the module's cli.flags, when needed
    if (!isScript) {
        const Args flagArgs(args.begin() + 1, args.end());
        const bool help = std::find(flagArgs.begin(), flagArgs.end(), "--help") != flagArgs.end() ||
                          std::find(flagArgs.begin(), flagArgs.end(), "-h") != flagArgs.end();
        const bool xml = std::find(flagArgs.begin(), flagArgs.end(), "--xml") != flagArgs.end();
        if (std::find(flagArgs.begin(), flagArgs.end(), "--parameters-md") != flagArgs.end()) {
            // The module's parameter table as docs/PARAMETERS.md gives it (its params.table).
            const host::CallResult table = module.call("params.table", Json::object());
            if (!table.ok || !table.value.is_object() || !table.value.contains("parameters")) {
                std::cerr << "planner-cli: module '" << id << "' has no parameter table (no params.table)\n";
                return kExitUsage;
            }
            out.printText(sdk::parameterTableMarkdown(table.value));
            return kExitOk;
        }
        if (help || xml || !options.returnParameterFile.empty()) {
            const host::CallResult flags = module.call("cli.flags", Json::object());
            if (!flags.ok || !flags.value.is_object() || !flags.value.contains("flags")) {
                std::cerr << "planner-cli: module '" << id << "' does not describe its flags (no cli.flags)\n";
                return kExitUsage;
            }
            description = flags.value;
        }
        if (help) {
            out.printText(moduleHelpText(description));
            return kExitOk;
        }
        if (xml) {
            out.printText(moduleSemXml(description, PLANNER_VERSION));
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
    ProgressReporter progress(script["steps"], options.progress, out);
    const int progressToken = module.subscribe([&progress](const Json& event) { progress.event(event); });
    progress.start(id);
    host::ScriptRunner runner(module, store, [&queue](double seconds) { queue.pump(seconds); });
    Json lastPrinted;
    const host::ScriptOutcome outcome = runner.run(script["steps"], [&out, &lastPrinted](const Json& printed) {
        lastPrinted = printed;
        out.print(printed);
    });
    module.unsubscribe(progressToken);
    if (outcome.ok) progress.end();
    if (!options.returnParameterFile.empty() && lastPrinted.is_object() && lastPrinted.contains("report")) {
        std::ofstream file(options.returnParameterFile, std::ios::trunc);
        file << returnParameters(description, lastPrinted["report"]);
        if (!file) std::cerr << "planner-cli: cannot write " << options.returnParameterFile << "\n";
    }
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
