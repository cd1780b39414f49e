#pragma once
// A module's code runs in the host's process; a crash in it takes the host down (planner-cli
// runs its modules in a child process for that: host/cli/contained_run.h). It is reported: "planner: module 'X' crashed (segmentation fault) in its
// command 'Y'" on stderr, before the crash goes on as it would have (core dump, a sanitizer's
// report). A crash on a module's own thread names the library the faulting code is in.
#include <string>

namespace planner::host {

// While alive, a crash on this thread is reported as happening in `what` of module `moduleId`.
class ModuleCallScope {
public:
    ModuleCallScope(const std::string& moduleId, const std::string& what);
    ~ModuleCallScope();
    ModuleCallScope(const ModuleCallScope&) = delete;
    ModuleCallScope& operator=(const ModuleCallScope&) = delete;

private:
    std::string module_, what_;
    const ModuleCallScope* outer_;
};

// Remembers a module library's path, so a crash in its code on any thread names it.
void registerModuleLibrary(const std::string& path);

// Installs the reporting handlers once per process (SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT),
// chaining to whatever handlers were there before.
void installModuleCrashReport();

}  // namespace planner::host
