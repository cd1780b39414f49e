// planner-cli: drive modules without a window (automated module tests, batch jobs, CI).
#include <iostream>
#include <new>
#include <stdexcept>

#include "cli.h"

namespace {

void usage() {
    std::cout << "usage:\n"
                 "  planner-cli modules [--json]          list the modules found (and the refused ones)\n"
                 "  planner-cli probe LIBRARY.so          check one library out of process\n"
                 "  planner-cli run SCRIPT.json           run a script of module commands\n"
                 "  planner-cli run MODULE --flag value   run a module's own headless job (e.g. fat-grafting)\n"
                 "Flags: --name value or --name=value, each once.\n"
                 "Modules are searched in the modules folder beside this program and in $PLANNER_MODULE_PATH.\n"
                 "Exit codes: 0 done, 1 refused input, 2 usage error, 3 not converged, 4 internal error.\n";
}

}  // namespace

int main(int argc, char** argv) {
    const planner::cli::Args args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
        usage();
        return args.empty() ? 2 : 0;
    }
    const planner::cli::Args rest(args.begin() + 1, args.end());
    // The one error boundary of a command: our errors are messages for the user; anything else
    // (a JSON library's type error, bad_alloc, ...) is a bug, reported as such with its detail.
    using namespace planner::cli;
    try {
        if (args[0] == "modules") return listModules(rest);
        if (args[0] == "probe") return probeLibrary(rest);
        if (args[0] == "run") return run(rest);
    } catch (const UsageError& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        std::cerr << "[error] planner-cli " << args[0] << ": out of memory (std::bad_alloc)\n"
                  << "planner-cli: internal error in '" << args[0] << "': out of memory\n";
        return kExitInternal;
    } catch (const std::runtime_error& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return kExitRefused;
    } catch (const std::invalid_argument& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return kExitRefused;
    } catch (const std::exception& e) {
        std::cerr << "[error] planner-cli " << args[0] << ": " << e.what() << "\n"
                  << "planner-cli: internal error in '" << args[0] << "' (details above)\n";
        return kExitInternal;
    } catch (...) {
        std::cerr << "planner-cli: internal error in '" << args[0] << "'\n";
        return kExitInternal;
    }
    std::cerr << "planner-cli: unknown command '" << args[0] << "'\n";
    usage();
    return kExitUsage;
}
