// planner-cli: drive modules without a window (automated module tests, batch jobs, CI).
#include <iostream>

#include "cli.h"

namespace {

void usage() {
    std::cout << "usage:\n"
                 "  planner-cli modules [--json]          list the modules found (and the refused ones)\n"
                 "  planner-cli probe LIBRARY.so          check one library out of process\n"
                 "  planner-cli run SCRIPT.json           run a script of module commands\n"
                 "  planner-cli run MODULE --flag value   run a module's own headless job (e.g. fat-grafting)\n"
                 "Modules are searched in the modules folder beside this program and in $PLANNER_MODULE_PATH.\n";
}

}  // namespace

int main(int argc, char** argv) {
    const planner::cli::Args args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
        usage();
        return args.empty() ? 2 : 0;
    }
    const planner::cli::Args rest(args.begin() + 1, args.end());
    try {
        if (args[0] == "modules") return planner::cli::listModules(rest);
        if (args[0] == "probe") return planner::cli::probeLibrary(rest);
        if (args[0] == "run") return planner::cli::run(rest);
    } catch (const std::exception& e) {
        std::cerr << "planner-cli: " << e.what() << "\n";
        return 1;
    }
    std::cerr << "planner-cli: unknown command '" << args[0] << "'\n";
    usage();
    return 2;
}
