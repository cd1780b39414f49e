#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace planner::cli {

using Args = std::vector<std::string>;

// planner-cli's exit codes (README, "Exit codes").
enum ExitCode : int {
    kExitOk = 0,
    kExitRefused = 1,       // the input or the request was refused (the message says why)
    kExitUsage = 2,         // the command line is wrong (unknown, repeated or malformed flag, bad number)
    kExitNotConverged = 3,  // the simulation stopped at a time or iteration limit
    kExitInternal = 4,      // a bug: "internal error in ...", details in the log on stderr
};

// A wrong command line: exits kExitUsage.
class UsageError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

class ChildChannel;

// The limit of a contained run (--timeout-s): above any time budget a module takes (fat-grafting's
// is at most 1 h), so that only a module that never returns meets it.
constexpr double kDefaultRunTimeoutSeconds = 7200;

// planner-cli's own flags of `run`, taken out of the module's (main.cpp).
struct RunOptions {
    std::string progress = "text";     // --progress text (stderr) | slicer (<filter-progress> on stdout) | none
    std::string returnParameterFile;   // --returnparameterfile FILE: Slicer's "name = value" results
};

std::string executableDir();
int listModules(const Args& args);
int probeLibrary(const Args& args);
// The work of `planner-cli run` (in the child of runContained): its printed values and the
// module's id go to `out`.
int run(const Args& args, const ChildChannel& out, const RunOptions& options = {});

}  // namespace planner::cli
