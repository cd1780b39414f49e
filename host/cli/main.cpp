// planner-cli: drive modules without a window (automated module tests, batch jobs, CI).
#include <functional>
#include <iostream>
#include <new>
#include <stdexcept>

#include "cli.h"
#include "cli_args.h"
#include "contained_run.h"
#include "module_help.h"
#include "planner/parse_number.h"

namespace {

// On stdout when asked for (--help), on stderr after a usage error.
void usage(std::ostream& out) {
    out << "usage:\n"
                 "  planner-cli --version                 the version (" PLANNER_VERSION ")\n"
                 "  planner-cli modules [--json]          list the modules found (and the refused ones)\n"
                 "  planner-cli probe LIBRARY.so          check one library out of process\n"
                 "  planner-cli run SCRIPT.json           run a script of module commands\n"
                 "  planner-cli run MODULE --flag value   run a module's own headless job (e.g. fat-grafting)\n"
                 "  planner-cli run MODULE --help         the module's flags with units, ranges and defaults\n"
                 "  planner-cli run MODULE --xml          its 3D Slicer Execution Model description (a Slicer CLI module)\n"
                 "  planner-cli run MODULE --parameters-md  its parameters in Markdown (docs/PARAMETERS.md)\n"
                 "    run ... --timeout-s S                stop a run that takes longer (default 7200 s)\n"
                 "    run ... --progress text|slicer|none  progress on stderr (default), as Slicer's <filter-progress>\n"
                 "                                         lines on stdout, or none\n"
                 "    run ... --returnparameterfile FILE   the module's results as \"name = value\" lines (Slicer)\n"
                 "Flags: --name value or --name=value, each once.\n"
                 "Modules are searched in the modules folder beside this program and in $PLANNER_MODULE_PATH.\n"
                 "stdout carries only JSON (and --help, --version); messages go to stderr.\n"
        << planner::cli::kExitCodesText;
}

// The one error boundary of a command: our errors are messages for the user; anything else
// (a JSON library's type error, bad_alloc, ...) is a bug, reported as such with its detail.
int guarded(const std::string& command, const std::function<int()>& body) {
    using namespace planner::cli;
    try {
        return body();
    } catch (const UsageError& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        std::cerr << "[error] planner-cli " << command << ": out of memory (std::bad_alloc)\n"
                  << "planner-cli: internal error in '" << command << "': out of memory\n";
        return kExitInternal;
    } catch (const std::runtime_error& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return kExitRefused;
    } catch (const std::invalid_argument& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return kExitRefused;
    } catch (const std::exception& e) {
        std::cerr << "[error] planner-cli " << command << ": " << e.what() << "\n"
                  << "planner-cli: internal error in '" << command << "' (details above)\n";
        return kExitInternal;
    } catch (...) {
        std::cerr << "planner-cli: internal error in '" << command << "'\n";
        return kExitInternal;
    }
}

// `run`: the module's work in a child process (contained_run.h), with planner-cli's own flag
// --timeout-s taken out of the module's flags.
int containedRun(const planner::cli::Args& rest) {
    using namespace planner::cli;
    double timeout = kDefaultRunTimeoutSeconds;
    RunOptions options;
    Args runArgs;
    const int usage = guarded("run", [&] {
        HostFlag flag = takeHostFlag(rest, "timeout-s");
        if (!flag.ok) throw UsageError(flag.error);
        try {
            if (!flag.value.empty()) timeout = planner::parseDecimal(flag.value, "--timeout-s", 1, 1e6, "s");
        } catch (const planner::NumberError& e) {
            throw UsageError(e.what());
        }
        HostFlag progress = takeHostFlag(flag.rest, "progress");
        if (!progress.ok) throw UsageError(progress.error);
        if (!progress.value.empty()) options.progress = progress.value;
        if (options.progress != "text" && options.progress != "slicer" && options.progress != "none")
            throw UsageError("--progress must be text, slicer or none, not \"" + options.progress + "\"");
        HostFlag returns = takeHostFlag(progress.rest, "returnparameterfile");
        if (!returns.ok) throw UsageError(returns.error);
        options.returnParameterFile = returns.value;
        runArgs = std::move(returns.rest);
        return kExitOk;
    });
    if (usage != kExitOk) return usage;
    return guarded("run", [&] {
        return runContained(timeout, [&](const ChildChannel& out) {
            return guarded("run", [&] { return run(runArgs, out, options); });
        });
    });
}

}  // namespace

int main(int argc, char** argv) {
    const planner::cli::Args args(argv + 1, argv + argc);
    if (args.empty()) {
        usage(std::cerr);
        return planner::cli::kExitUsage;
    }
    if (args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
        usage(std::cout);
        return planner::cli::kExitOk;
    }
    if (args[0] == "--version" || args[0] == "version") {
        std::cout << "planner-cli " PLANNER_VERSION "\n";
        return planner::cli::kExitOk;
    }
    const planner::cli::Args rest(args.begin() + 1, args.end());
    using namespace planner::cli;
    if (args[0] == "modules") return guarded(args[0], [&] { return listModules(rest); });
    if (args[0] == "probe") return guarded(args[0], [&] { return probeLibrary(rest); });
    if (args[0] == "run") return containedRun(rest);
    std::cerr << "planner-cli: unknown command '" << args[0] << "'\n";
    usage(std::cerr);
    return kExitUsage;
}
