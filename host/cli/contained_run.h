#pragma once
// `planner-cli run` does its work in a child process, so that a module whose call crashes or
// never returns takes only the child down: the parent (which loads no module) says which module
// crashed in which call, or stops it at a time limit, and exits kExitInternal. The child sends
// what is to be printed on stdout through a pipe and the parent prints only whole values, so
// stdout stays valid JSON whatever happens (the child's own stdout goes to stderr).
#include <functional>
#include <string>

#include "planner/json.h"

namespace planner::cli {

// The child's end of the pipe to its parent.
class ChildChannel {
public:
    explicit ChildChannel(int fd) : fd_(fd) {}
    void print(const Json& value) const;           // a value for the parent's stdout
    void printText(const std::string& text) const;  // text for stdout, as it is (--help, --xml)
    void moduleOpened(const std::string& id) const;  // the module the run is for (for messages)

private:
    int fd_;
};

// Runs `job` in a forked child and returns its exit code; a crash of the child (a signal, or a
// module's crash report followed by an exit) or a run longer than `timeoutSeconds` (the child's
// whole process group is killed) is reported on stderr and returns kExitInternal.
// Call it while this process has one thread only.
int runContained(double timeoutSeconds, const std::function<int(const ChildChannel&)>& job);

}  // namespace planner::cli
