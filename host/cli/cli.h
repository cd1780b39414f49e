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

std::string executableDir();
int listModules(const Args& args);
int probeLibrary(const Args& args);
int run(const Args& args);

}  // namespace planner::cli
