#include "probe_cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "planner/checksum.h"
#include "planner/files/write_file_atomically.h"
#include "planner/read_file.h"

namespace planner::host {
namespace fs = std::filesystem;
namespace {

constexpr int kCacheFormat = 1;
constexpr std::uint64_t kMaxLibraryBytes = 1ull << 30;

std::int64_t mtimeNs(const struct stat& st) {
    return static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
}

// What the verdicts depend on besides the library: the ABI this host speaks and the probe.
std::string hostStamp() {
    std::string stamp = "abi " + std::to_string(PLANNER_MODULE_ABI_VERSION);
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    const char* env = std::getenv("PLANNER_MODULE_PROBE");
    const std::string probe = env ? std::string(env) : (self.parent_path() / "planner-module-probe").string();
    struct stat st {};
    if (::stat(probe.c_str(), &st) == 0)
        stamp += "; probe " + probe + " " + std::to_string(st.st_size) + " " + std::to_string(mtimeNs(st));
    return stamp;
}

Json toJson(const LibraryStamp& stamp, const ProbeResult& r) {
    const ModuleDescriptor& d = r.descriptor;
    return Json{{"size", stamp.size}, {"mtime_ns", stamp.mtimeNs}, {"crc32", stamp.crc},
                {"ok", r.ok}, {"message", r.message}, {"timed_out", r.timedOut}, {"output", r.output},
                {"descriptor", {{"id", d.id}, {"name", d.name}, {"version", d.version},
                                {"description", d.description}, {"abi_version", d.abiVersion},
                                {"panel_dir", d.panelDir}}}};
}

}  // namespace

std::optional<LibraryStamp> stampLibrary(const std::string& path) {
    try {
        // Read first, stat the same file after: a library replaced in between is caught by its CRC.
        const std::string bytes = readRegularFile(path, kMaxLibraryBytes, "module library");
        struct stat st {};
        if (::stat(path.c_str(), &st) != 0) return std::nullopt;
        return LibraryStamp{static_cast<std::uint64_t>(st.st_size), mtimeNs(st), crc32(bytes.data(), bytes.size())};
    } catch (const FileReadError&) {
        return std::nullopt;
    }
}

std::string probeCachePath() {
    if (const char* env = std::getenv("PLANNER_PROBE_CACHE")) return std::string(env) == "off" ? std::string() : env;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
        return (fs::path(xdg) / "planner" / "module-probes.json").string();
    if (const char* home = std::getenv("HOME"); home && *home)
        return (fs::path(home) / ".cache" / "planner" / "module-probes.json").string();
    return {};
}

ProbeCache::ProbeCache(std::string file) : file_(std::move(file)), host_(hostStamp()) {
    if (file_.empty()) return;
    try {
        const Json doc = Json::parse(readRegularFile(file_, 64ull << 20, "probe cache"), nullptr, false);
        if (doc.is_object() && doc.value("format", 0) == kCacheFormat && doc.value("host", "") == host_ &&
            doc.contains("entries") && doc["entries"].is_object())
            entries_ = doc["entries"];
    } catch (const std::exception&) {
        // no cache yet, or not one of ours: start afresh
    }
}

std::optional<ProbeResult> ProbeCache::find(const std::string& path, const LibraryStamp& stamp) const {
    const auto it = entries_.find(path);
    if (it == entries_.end() || !it->is_object()) return std::nullopt;
    const Json& e = *it;
    try {
        if (e.at("size").get<std::uint64_t>() != stamp.size || e.at("mtime_ns").get<std::int64_t>() != stamp.mtimeNs ||
            e.at("crc32").get<std::uint32_t>() != stamp.crc)
            return std::nullopt;
        ProbeResult r;
        r.ok = e.at("ok").get<bool>();
        r.message = e.at("message").get<std::string>();
        r.timedOut = e.value("timed_out", false);
        r.output = e.value("output", "");
        const Json& d = e.at("descriptor");
        r.descriptor.path = path;
        r.descriptor.id = d.at("id").get<std::string>();
        r.descriptor.name = d.at("name").get<std::string>();
        r.descriptor.version = d.at("version").get<std::string>();
        r.descriptor.description = d.at("description").get<std::string>();
        r.descriptor.abiVersion = d.at("abi_version").get<unsigned>();
        r.descriptor.panelDir = d.at("panel_dir").get<std::string>();
        r.fromCache = true;
        return r;
    } catch (const std::exception&) {
        return std::nullopt;  // an entry of another shape: probe again
    }
}

void ProbeCache::put(const std::string& path, const LibraryStamp& stamp, const ProbeResult& result) {
    entries_[path] = toJson(stamp, result);
    changed_ = true;
}

void ProbeCache::save() {
    if (file_.empty() || !changed_) return;
    std::error_code ec;
    const fs::path target(file_);
    fs::create_directories(target.parent_path(), ec);
    const std::string text =
        Json{{"format", kCacheFormat}, {"host", host_}, {"entries", entries_}}.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
    try {
        files::writeFileAtomically(file_, text);
    } catch (const files::FileWriteError&) {
        // A cache: the next run probes again.
    }
    changed_ = false;
}

}  // namespace planner::host
