#pragma once
// Probe verdicts remembered between runs, so a run probes only new or changed libraries (one
// looping library would otherwise cost every run its timeout).
//
// One JSON file, by default $XDG_CACHE_HOME/planner/module-probes.json (~/.cache/... without
// XDG_CACHE_HOME); PLANNER_PROBE_CACHE=FILE puts it elsewhere, PLANNER_PROBE_CACHE=off turns
// it off. An entry is keyed by the library's path and holds its size, mtime (ns) and CRC-32:
// any difference re-probes it. The file names the host it was written by (module ABI version
// and the probe executable's size and mtime); another host starts afresh. Written to a
// temporary file and renamed, so readers never see half a file.
#include <cstdint>
#include <optional>
#include <string>

#include "planner/host/module_library.h"
#include "planner/json.h"

namespace planner::host {

struct LibraryStamp {
    std::uint64_t size = 0;
    std::int64_t mtimeNs = 0;
    std::uint32_t crc = 0;
};

// nullopt when the file cannot be read (it is then probed, and the probe says why).
std::optional<LibraryStamp> stampLibrary(const std::string& path);

// Where the cache lives, or "" when it is off (or there is no home folder).
std::string probeCachePath();

class ProbeCache {
public:
    explicit ProbeCache(std::string file);  // loads it; a missing or unreadable file is empty
    std::optional<ProbeResult> find(const std::string& path, const LibraryStamp& stamp) const;
    void put(const std::string& path, const LibraryStamp& stamp, const ProbeResult& result);
    // Writes the file if anything was put; failures are ignored (it is only a cache).
    void save();

private:
    std::string file_;
    std::string host_;
    Json entries_ = Json::object();
    bool changed_ = false;
};

}  // namespace planner::host
