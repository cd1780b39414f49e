#pragma once
// Finding, checking and loading module libraries.
#include <memory>
#include <string>
#include <vector>

#include "planner/abi/module_abi.h"

namespace planner::host {

struct ModuleDescriptor {
    std::string path;        // the .so
    std::string id, name, version, description;
    unsigned abiVersion = 0;
    std::string panelDir;    // absolute folder of the panel's index.html, or empty
};

struct ProbeResult {
    bool ok = false;
    std::string message;     // why it was refused, for a person
    ModuleDescriptor descriptor;
    std::string output;      // what the library printed on stdout/stderr while probed (at most 64 kB)
    bool timedOut = false;
    bool fromCache = false;  // the verdict of an earlier probe of the same unchanged file
};

// "1.1" for an abi_version field.
std::string abiVersionText(unsigned version);
// What the host hands a module built for `moduleVersion` (of its major) in PlannerHostV1: the
// host's major and the lower of the two minors (see module_abi.h).
uint32_t negotiatedAbiVersion(uint32_t moduleVersion);

// Folders searched, in order: the modules folder beside the executable, then every entry of
// PLANNER_MODULE_PATH (colon-separated).
std::vector<std::string> moduleSearchPath(const std::string& executableDir);
// Every lib*.so in those folders (not recursive), sorted, duplicates by real path removed.
std::vector<std::string> findModuleLibraries(const std::vector<std::string>& folders);

// Loads the library in a child process (planner-module-probe, spawned in a process group of its
// own), checks the entry symbol and ABI version, and runs create/list/destroy there, so a
// library that crashes cannot take the host down. The verdict comes on a pipe of its own; the
// library's output is captured apart (ProbeResult::output). On a timeout, and after the probe
// exits, the whole process group is killed: nothing the library started keeps running.
ProbeResult probeOutOfProcess(const std::string& libraryPath, double timeoutSeconds = 20.0);

// An opened library (in this process). Refuses with a message what probeOutOfProcess refuses,
// except crashes (probe first).
class ModuleLibrary {
public:
    static std::shared_ptr<ModuleLibrary> open(const std::string& path, std::string& error);
    ~ModuleLibrary();
    const PlannerModuleEntry& entry() const { return *entry_; }
    const ModuleDescriptor& descriptor() const { return descriptor_; }

private:
    ModuleLibrary() = default;
    void* handle_ = nullptr;
    const PlannerModuleEntry* entry_ = nullptr;
    ModuleDescriptor descriptor_;
};

}  // namespace planner::host

namespace planner::host {

// Every library in `folders`, each probed out of process: the usable ones (ok) and the
// refused ones with their messages, in search order. A module id seen twice keeps the first.
// Verdicts are cached (see probe_cache.h): only new or changed libraries are probed. The one
// discovery of the CLI and of the desktop host.
std::vector<ProbeResult> discoverModules(const std::vector<std::string>& folders);

}  // namespace planner::host
