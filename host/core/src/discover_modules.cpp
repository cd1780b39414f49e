#include <set>

#include "planner/host/module_library.h"

namespace planner::host {

std::vector<ProbeResult> discoverModules(const std::vector<std::string>& folders) {
    std::vector<ProbeResult> results;
    std::set<std::string> ids;
    for (const auto& path : findModuleLibraries(folders)) {
        ProbeResult probe = probeOutOfProcess(path);
        if (probe.ok && !ids.insert(probe.descriptor.id).second) {
            probe.ok = false;
            probe.message = path + " was refused: module id '" + probe.descriptor.id + "' is already provided by another library";
        }
        results.push_back(std::move(probe));
    }
    return results;
}

}  // namespace planner::host
