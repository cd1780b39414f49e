#include "logic/export_folder.h"

#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "logic/export_writer.h"
#include "planner/json.h"

namespace planner::fat_grafting::export_folder {
namespace fs = std::filesystem;
namespace {

// A temporary without a readable marker is only swept once it is this old: the writer creates
// the folder a moment before its marker, and another export may be in that moment right now.
constexpr auto kUnmarkedTemporaryAge = std::chrono::minutes(10);

bool isKnown(const std::string& name) {
    const auto& known = knownFiles();
    return std::find(known.begin(), known.end(), name) != known.end();
}

bool isRegularFile(const fs::path& p) {
    std::error_code ec;
    return fs::symlink_status(p, ec).type() == fs::file_type::regular;
}

Json readJsonFile(const fs::path& p) {
    if (!isRegularFile(p)) return Json();
    std::error_code ec;
    if (fs::file_size(p, ec) > (1u << 20) || ec) return Json();  // ours are small
    std::ifstream in(p, std::ios::binary);
    return Json::parse(in, nullptr, false);
}

// The files an earlier export in `dir` wrote: its manifest's list (limited to names this module
// writes, so that an edited manifest cannot make us delete anything else), or for an export
// from before manifests the known names beside its report.json.
std::set<std::string> ownedNames(const fs::path& dir) {
    std::set<std::string> own;
    const Json manifest = readJsonFile(dir / kManifestName);
    if (manifest.is_object() && manifest.value("module", "") == "fat-grafting" && manifest.contains("files") &&
        manifest["files"].is_array()) {
        for (const auto& f : manifest["files"])
            if (f.is_string() && isKnown(f.get<std::string>())) own.insert(f.get<std::string>());
        own.insert(kManifestName);
        return own;
    }
    const Json report = readJsonFile(dir / "report.json");
    if (report.is_object() && report.value("module", "") == "fat-grafting")
        for (const auto& name : knownFiles())
            if (isRegularFile(dir / name)) own.insert(name);
    return own;
}

// The start time of process `pid` (clock ticks since boot, field 22 of /proc/PID/stat), or -1.
long long processStartTime(long long pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string stat;
    if (!in || !std::getline(in, stat)) return -1;
    const auto close = stat.rfind(')');  // the command name may hold spaces and parentheses
    if (close == std::string::npos) return -1;
    std::istringstream fields(stat.substr(close + 1));
    std::string field;
    for (int k = 3; k <= 22; ++k)
        if (!(fields >> field)) return -1;
    try {
        return std::stoll(field);
    } catch (...) {
        return -1;
    }
}

bool markerOwnerIsAlive(const Json& marker) {
    if (!marker.is_object() || !marker.contains("pid") || !marker["pid"].is_number_integer()) return false;
    const long long pid = marker["pid"].get<long long>();
    if (pid <= 0) return false;
    if (marker.contains("start") && marker["start"].is_number_integer()) {
        const long long start = processStartTime(pid);
        if (start >= 0) return start == marker["start"].get<long long>();  // a reused pid is another process
    }
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

bool isTemporaryOf(const fs::path& candidate, const std::string& base) {
    const std::string name = candidate.filename().string();
    const std::string prefix = base + ".tmp-";
    return name.size() == prefix.size() + 6 && name.compare(0, prefix.size(), prefix) == 0;
}

// True when `tmp` can go: its writer is gone and it holds nothing but files of ours.
bool isStale(const fs::path& tmp) {
    std::error_code ec;
    if (fs::symlink_status(tmp, ec).type() != fs::file_type::directory) return false;
    const fs::path marker = tmp / kTempMarkerName;
    if (isRegularFile(marker)) {
        if (markerOwnerIsAlive(readJsonFile(marker))) return false;
    } else {
        // Unmarked: the older writer's temporaries (it wrote no marker and no manifest). A folder
        // holding a manifest is a finished export under a name that looks like a temporary (a
        // copy named "plan.tmp-backup"), or ours caught between dropping its marker and its
        // rename: never swept.
        if (fs::exists(fs::symlink_status(tmp / kManifestName, ec))) return false;
        const auto age = fs::file_time_type::clock::now() - fs::last_write_time(tmp, ec);
        if (ec || age < kUnmarkedTemporaryAge) return false;
    }
    for (fs::directory_iterator it(tmp, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!isRegularFile(it->path()) || (name != kTempMarkerName && !isKnown(name))) return false;
    }
    return !ec;
}

void checkWritableFolder(const fs::path& folder) {
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw ExportError("cannot write into " + folder.string() + ": " + std::strerror(errno));
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

}  // namespace

const std::vector<std::string>& knownFiles() {
    static const std::vector<std::string> names = {"result.ply",  "result.stl", "result.obj", "result.vtk", "result.vtp",
                                                   "region-before.ply", "region-after.ply",
                                                   "region.json", "markers.mrk.json",  "report.json",
                                                   kManifestName};
    return names;
}

Inspection inspect(const fs::path& dir) {
    Inspection out;
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (!fs::exists(status)) return out;
    if (!fs::is_directory(status)) throw ExportError(dir.string() + " exists and is not a folder");
    out.exists = true;
    const std::set<std::string> own = ownedNames(dir);
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        (own.count(name) ? out.own : out.foreign).push_back(name);
    }
    if (ec) throw ExportError("cannot read the folder " + dir.string() + ": " + ec.message());
    std::sort(out.own.begin(), out.own.end());
    std::sort(out.foreign.begin(), out.foreign.end());
    return out;
}

Inspection checkTarget(const fs::path& dir, bool force) {
    if (dir.empty() || dir.filename().empty()) throw ExportError("export needs an output folder (\"out\")");
    sweepStaleTemporaries(dir);
    const Inspection found = inspect(dir);
    if (!found.foreign.empty() && !force)
        throw ExportError(dir.string() + " holds files this export did not write (for example \"" + found.foreign.front() +
                          "\"): not touching them. Choose another output folder, or pass --force (\"force\": true) "
                          "to replace only the export's own files (" + joinNames(knownFiles()) + ") and keep the rest");
    if (found.exists) {
        for (const auto& name : knownFiles()) {
            std::error_code ec;
            const auto type = fs::symlink_status(dir / name, ec).type();
            if (type != fs::file_type::not_found && type != fs::file_type::regular)
                throw ExportError("cannot replace " + (dir / name).string() + ": it is not a regular file");
        }
        checkWritableFolder(dir);
    }
    // The temporary goes beside DIR: the nearest existing folder above it must be writable.
    fs::path parent = dir.parent_path();
    std::error_code ec;
    while (!parent.empty() && !fs::exists(fs::symlink_status(parent, ec)) && parent != parent.parent_path())
        parent = parent.parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec)) throw ExportError(parent.string() + " is not a folder: cannot create " + dir.string());
    checkWritableFolder(parent);
    if (parent == dir.parent_path()) {
        // access() says yes to root everywhere: try what the export will do, beside DIR.
        const fs::path probe = makeTemporary(dir);
        fs::remove(probe / kTempMarkerName, ec);
        fs::remove(probe, ec);
    }
    return found;
}

std::vector<fs::path> sweepStaleTemporaries(const fs::path& dir) {
    std::vector<fs::path> swept;
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    const std::string base = dir.filename().string();
    std::error_code ec;
    std::vector<fs::path> candidates;
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec))
        if (isTemporaryOf(it->path(), base)) candidates.push_back(it->path());
    for (const auto& tmp : candidates) {
        if (!isStale(tmp)) continue;
        bool emptied = true;
        for (const auto& name : knownFiles()) fs::remove(tmp / name, ec);
        fs::remove(tmp / kTempMarkerName, ec);
        if (!fs::remove(tmp, ec) || ec) emptied = false;  // rmdir: only an empty folder goes
        if (emptied) swept.push_back(tmp);
    }
    return swept;
}

fs::path makeTemporary(const fs::path& dir) {
    std::string pattern = dir.string() + ".tmp-XXXXXX";
    std::vector<char> buf(pattern.begin(), pattern.end());
    buf.push_back('\0');
    if (::mkdtemp(buf.data()) == nullptr)
        throw ExportError("cannot create a folder beside " + dir.string() + ": " + std::strerror(errno));
    const fs::path tmp(buf.data());
    // mkdtemp makes it private (0700); the export is an ordinary folder.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    std::error_code ec;
    fs::permissions(tmp, static_cast<fs::perms>(0777 & ~mask), ec);
    const Json marker{{"module", "fat-grafting"}, {"pid", static_cast<long long>(::getpid())},
                      {"start", processStartTime(::getpid())}};
    std::ofstream out(tmp / kTempMarkerName, std::ios::binary | std::ios::trunc);
    out << marker.dump() << "\n";
    out.close();
    if (!out) {
        fs::remove(tmp / kTempMarkerName, ec);
        fs::remove(tmp, ec);
        throw ExportError("cannot write into " + tmp.string());
    }
    return tmp;
}

void commit(const fs::path& tmp, const fs::path& dir, const std::vector<std::string>& files, bool force) {
    std::vector<std::string> written = files;
    written.erase(std::remove(written.begin(), written.end(), std::string(kManifestName)), written.end());
    Json manifest{{"module", "fat-grafting"}, {"manifest_version", 1}, {"files", written}};
    {
        std::ofstream out(tmp / kManifestName, std::ios::binary | std::ios::trunc);
        out << manifest.dump(2) << "\n";
        out.close();
        if (!out) throw ExportError("cannot write " + (tmp / kManifestName).string());
    }
    written.push_back(kManifestName);  // last: a manifest means a whole export

    std::error_code ec;
    const Inspection before = checkTarget(dir, force);  // again: DIR may have changed during the run
    if (!before.exists) {
        if (dir.has_parent_path()) {
            fs::create_directories(dir.parent_path(), ec);
            if (ec) throw ExportError("cannot create " + dir.parent_path().string() + ": " + ec.message());
        }
        fs::remove(tmp / kTempMarkerName, ec);
        fs::rename(tmp, dir, ec);
        if (ec) throw ExportError("cannot create " + dir.string() + ": " + ec.message());
        return;
    }
    // The old manifest goes first and the new one comes last: a folder whose replacement stopped
    // half-way (disk full) has no manifest saying it is one whole export.
    fs::remove(dir / kManifestName, ec);
    for (const auto& name : written) {
        fs::rename(tmp / name, dir / name, ec);
        if (ec) throw ExportError("cannot write " + (dir / name).string() + ": " + ec.message());
    }
    // The earlier export's own files that this one did not write again are stale results.
    for (const auto& name : before.own)
        if (std::find(written.begin(), written.end(), name) == written.end()) fs::remove(dir / name, ec);
    fs::remove(tmp / kTempMarkerName, ec);
    fs::remove(tmp, ec);
}

}  // namespace planner::fat_grafting::export_folder
