#include <set>

#include "planner/host/module_library.h"
#include "probe_cache.h"

namespace planner::host {

std::vector<ProbeResult> discoverModules(const std::vector<std::string>& folders) {
    std::vector<ProbeResult> results;
    std::set<std::string> ids;
    ProbeCache cache(probeCachePath());
    for (const auto& path : findModuleLibraries(folders)) {
        const std::optional<LibraryStamp> stamp = stampLibrary(path);
        std::optional<ProbeResult> cached = stamp ? cache.find(path, *stamp) : std::nullopt;
        ProbeResult probe = cached ? *cached : probeOutOfProcess(path);
        // "Was not checked" (no pipe, no process) says nothing about the library: not kept.
        const bool verdict = probe.ok || probe.message.find("was not checked") == std::string::npos;
        if (!cached && stamp && verdict) cache.put(path, *stamp, probe);
        if (probe.ok && !ids.insert(probe.descriptor.id).second) {
            probe.ok = false;
            probe.message = path + " was refused: module id '" + probe.descriptor.id + "' is already provided by another library";
        }
        results.push_back(std::move(probe));
    }
    cache.save();
    return results;
}

}  // namespace planner::host
