#pragma once
// How the out-of-process probe reports back: one line per stage reached ("stage create"), then
// one line "result <json>", on a pipe of its own (fd kVerdictFd in the probe, passed as
// --verdict-fd), never on stdout: the module's stdout and stderr are captured apart, so what a
// module prints is never read as a verdict. A child that dies leaves the last stage as the
// place it died.
#include <functional>
#include <string>

#include "planner/host/module_library.h"

namespace planner::host {

std::string checkEntry(const PlannerModuleEntry* entry, ModuleDescriptor& out);

// Runs the whole lifecycle (open, check, create, list commands, destroy, create again, destroy)
// in this process, reporting each stage through `line`. Returns the process exit code to use.
constexpr int kVerdictFd = 3;

int probeInThisProcess(const std::string& libraryPath, const std::function<void(const std::string&)>& line);

}  // namespace planner::host
