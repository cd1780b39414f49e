#include "planner/files/export_folder.h"

#include <signal.h>
#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "planner/files/write_file_atomically.h"
#include "planner/json.h"

namespace planner::files {
namespace fs = std::filesystem;
namespace {

// The earlier export could not be put back after an exchange: it is in the temporary folder,
// which must then be left as it is.
struct ExportHeldAside : ExportFolderError {
    using ExportFolderError::ExportFolderError;
};


// A temporary without a readable marker is only swept once it is this old: the writer creates
// the folder a moment before its marker, and another export may be in that moment right now.
constexpr auto kUnmarkedTemporaryAge = std::chrono::minutes(10);

bool isKnown(const ExportKind& kind, const std::string& name) {
    return name == kExportManifestName || std::find(kind.files.begin(), kind.files.end(), name) != kind.files.end();
}

// NAME.tmp-XXXXXX: writeFileAtomically's temporary of a known name, left by a kill.
bool isKnownOrItsTemporary(const ExportKind& kind, const std::string& name) {
    if (isKnown(kind, name)) return true;
    const auto at = name.rfind(".tmp-");
    return at != std::string::npos && name.size() == at + 5 + 6 && isKnown(kind, name.substr(0, at));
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

// The files an earlier export of `kind` in `dir` wrote: its manifest's list (limited to the
// kind's names, so that an edited manifest cannot make us delete anything else), or for an
// export from before manifests the kind's names beside its report.json.
std::set<std::string> ownedNames(const fs::path& dir, const ExportKind& kind) {
    std::set<std::string> own;
    const Json manifest = readJsonFile(dir / kExportManifestName);
    if (manifest.is_object() && manifest.value("module", "") == kind.module && manifest.contains("files") &&
        manifest["files"].is_array()) {
        for (const auto& f : manifest["files"])
            if (f.is_string() && isKnown(kind, f.get<std::string>())) own.insert(f.get<std::string>());
        own.insert(kExportManifestName);
        return own;
    }
    const Json report = readJsonFile(dir / "report.json");
    if (report.is_object() && report.value("module", "") == kind.module)
        for (const auto& name : kind.files)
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

// True when `tmp` can go: its writer (of this kind) is gone and it holds nothing but our files.
bool isStale(const fs::path& tmp, const ExportKind& kind) {
    std::error_code ec;
    if (fs::symlink_status(tmp, ec).type() != fs::file_type::directory) return false;
    const std::string markerName = temporaryMarkerName(kind);
    const fs::path marker = tmp / markerName;
    if (isRegularFile(marker)) {
        const Json m = readJsonFile(marker);
        if (!m.is_object() || m.value("module", "") != kind.module || markerOwnerIsAlive(m)) return false;
    } else {
        // Unmarked: an older writer's temporaries (no marker, no manifest). A folder holding a
        // manifest is a finished export under a name that looks like a temporary (a copy named
        // "plan.tmp-backup"), or ours caught between dropping its marker and its rename: never
        // swept. Another module's temporary has another marker, which is "anything else" below.
        if (fs::exists(fs::symlink_status(tmp / kExportManifestName, ec))) return false;
        const auto age = fs::file_time_type::clock::now() - fs::last_write_time(tmp, ec);
        if (ec || age < kUnmarkedTemporaryAge) return false;
    }
    for (fs::directory_iterator it(tmp, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!isRegularFile(it->path()) || (name != markerName && !isKnownOrItsTemporary(kind, name))) return false;
    }
    return !ec;
}

void checkWritableFolder(const fs::path& folder) {
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw ExportFolderError("cannot write into " + folder.string() + ": " + std::strerror(errno));
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

// Removes the kind's names (and their temporaries) and the marker from `folder`, then the
// folder if that left it empty. Nothing else is ever deleted.
void removeOwnAndFolder(const fs::path& folder, const ExportKind& kind) {
    std::error_code ec;
    std::vector<fs::path> ours;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (isRegularFile(it->path()) && (name == temporaryMarkerName(kind) || isKnownOrItsTemporary(kind, name)))
            ours.push_back(it->path());
    }
    for (const auto& p : ours) fs::remove(p, ec);
    fs::remove(folder, ec);  // rmdir: only an empty folder goes
}

// The temporary and DIR exchanged in one rename; false where the file system cannot.
bool exchangeFolders(const fs::path& a, const fs::path& b) {
#ifdef RENAME_EXCHANGE
    return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
    (void)a;
    (void)b;
    return false;
#endif
}

std::string folderText(const fs::path& p) { return p.has_parent_path() ? p.parent_path().string() : "."; }

}  // namespace

std::string temporaryMarkerName(const ExportKind& kind) { return "." + kind.module + "-export-in-progress"; }

fs::path exportFolderPath(const std::string& text) {
    if (text.empty()) throw ExportFolderError("export needs an output folder (\"out\")");
    fs::path dir = fs::absolute(fs::path(text)).lexically_normal();
    if (dir.filename().empty() && dir.has_parent_path() && dir != dir.root_path()) dir = dir.parent_path();
    if (dir == dir.root_path()) throw ExportFolderError("cannot export into " + dir.string() + ": choose a folder of its own");
    return dir;
}

ExportInspection inspectExportFolder(const fs::path& dir, const ExportKind& kind) {
    ExportInspection out;
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (!fs::exists(status)) return out;
    if (!fs::is_directory(status)) throw ExportFolderError(dir.string() + " exists and is not a folder");
    out.exists = true;
    const std::set<std::string> own = ownedNames(dir, kind);
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        (own.count(name) ? out.own : out.foreign).push_back(name);
    }
    if (ec) throw ExportFolderError("cannot read the folder " + dir.string() + ": " + ec.message());
    std::sort(out.own.begin(), out.own.end());
    std::sort(out.foreign.begin(), out.foreign.end());
    return out;
}

ExportInspection checkExportTarget(const fs::path& dir, const ExportKind& kind, bool force) {
    if (dir.empty() || dir.filename().empty()) throw ExportFolderError("export needs an output folder (\"out\")");
    sweepStaleTemporaries(dir, kind);
    const ExportInspection found = inspectExportFolder(dir, kind);
    if (!found.foreign.empty() && !force) {
        std::vector<std::string> all = kind.files;
        all.push_back(kExportManifestName);
        throw ExportFolderError(dir.string() + " holds files this export did not write (for example \"" + found.foreign.front() +
                                "\"): not touching them. Choose another output folder, or pass --force (\"force\": true) "
                                "to replace only the export's own files (" + joinNames(all) + ") and keep the rest");
    }
    if (found.exists) {
        for (const auto& name : kind.files) {
            std::error_code ec;
            const auto type = fs::symlink_status(dir / name, ec).type();
            if (type != fs::file_type::not_found && type != fs::file_type::regular)
                throw ExportFolderError("cannot replace " + (dir / name).string() + ": it is not a regular file");
        }
        checkWritableFolder(dir);
    }
    // The temporary goes beside DIR: the nearest existing folder above it must be writable.
    fs::path parent = dir.parent_path();
    std::error_code ec;
    while (!parent.empty() && !fs::exists(fs::symlink_status(parent, ec)) && parent != parent.parent_path())
        parent = parent.parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec))
        throw ExportFolderError(parent.string() + " is not a folder: cannot create " + dir.string());
    checkWritableFolder(parent);
    if (parent == dir.parent_path()) {
        // access() says yes to root everywhere: try what the export will do, beside DIR.
        const fs::path probe = makeExportTemporary(dir, kind);
        discardExportTemporary(probe, kind);
    }
    return found;
}

std::vector<fs::path> sweepStaleTemporaries(const fs::path& dir, const ExportKind& kind) {
    std::vector<fs::path> swept;
    const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
    const std::string base = dir.filename().string();
    std::error_code ec;
    std::vector<fs::path> candidates;
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec))
        if (isTemporaryOf(it->path(), base)) candidates.push_back(it->path());
    for (const auto& tmp : candidates) {
        if (!isStale(tmp, kind)) continue;
        removeOwnAndFolder(tmp, kind);
        if (!fs::exists(fs::symlink_status(tmp, ec))) swept.push_back(tmp);
    }
    return swept;
}

fs::path makeExportTemporary(const fs::path& dir, const ExportKind& kind) {
    std::string pattern = dir.string() + ".tmp-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr)
        throw ExportFolderError("cannot create a folder beside " + dir.string() + ": " + describeWriteError(errno));
    const fs::path tmp(pattern);
    // mkdtemp makes it private (0700); the export is an ordinary folder.
    std::error_code ec;
    fs::permissions(tmp, static_cast<fs::perms>(0777u & ~processUmask()), ec);
    const Json marker{{"module", kind.module}, {"pid", static_cast<long long>(::getpid())},
                      {"start", processStartTime(::getpid())}};
    try {
        writeFileAtomically((tmp / temporaryMarkerName(kind)).string(), marker.dump() + "\n");
    } catch (const FileWriteError& e) {
        fs::remove(tmp, ec);
        throw ExportFolderError(e.what());
    }
    return tmp;
}

void discardExportTemporary(const fs::path& tmp, const ExportKind& kind) { removeOwnAndFolder(tmp, kind); }

void commitExport(const fs::path& tmp, const fs::path& dir, const ExportKind& kind, const std::vector<std::string>& files,
                  bool force) {
    std::vector<std::string> written;
    for (const auto& name : files) {
        if (name == kExportManifestName) continue;
        if (!isKnown(kind, name)) throw ExportFolderError("\"" + name + "\" is not a file the " + kind.module + " export writes");
        syncFile((tmp / name).string());  // on disk before any rename makes it the export
        written.push_back(name);
    }
    const Json manifest{{"module", kind.module}, {"manifest_version", 1}, {"files", written}};
    writeFileAtomically((tmp / kExportManifestName).string(), manifest.dump(2) + "\n");
    written.push_back(kExportManifestName);  // last: a manifest means a whole export

    std::error_code ec;
    const ExportInspection before = checkExportTarget(dir, kind, force);  // again: DIR may have changed meanwhile
    fs::remove(tmp / temporaryMarkerName(kind), ec);
    if (!before.exists) {
        fs::create_directories(dir.parent_path(), ec);
        if (ec) throw ExportFolderError("cannot create " + dir.parent_path().string() + ": " + ec.message());
        fs::rename(tmp, dir, ec);
        if (ec) throw ExportFolderError("cannot create " + dir.string() + ": " + ec.message());
        syncFolder(folderText(dir));
        return;
    }
    // Not through a symbolic link: the exchange would replace the link, not the folder it names.
    const bool realFolder = fs::symlink_status(dir, ec).type() == fs::file_type::directory;
    if (before.foreign.empty() && realFolder && exchangeFolders(tmp, dir)) {
        // `tmp` now holds the earlier export. Something may have been put there since the check:
        // then give it back and go file by file, which leaves foreign entries where they are.
        const ExportInspection old = inspectExportFolder(tmp, kind);
        if (old.foreign.empty()) {
            syncFolder(folderText(dir));
            removeOwnAndFolder(tmp, kind);
            return;
        }
        if (!exchangeFolders(tmp, dir)) throw ExportHeldAside("cannot put back " + dir.string() + " (it is at " + tmp.string() + ")");
        if (!force) throw ExportFolderError(dir.string() + " changed during the export (\"" + old.foreign.front() + "\" appeared): not touching it");
    }
    // The old manifest goes first and the new one comes last: a folder whose replacement stopped
    // half-way (disk full) has no manifest saying it is one whole export.
    fs::remove(dir / kExportManifestName, ec);
    for (const auto& name : written) {
        fs::rename(tmp / name, dir / name, ec);
        if (ec) throw ExportFolderError("cannot write " + (dir / name).string() + ": " + ec.message());
    }
    // The earlier export's own files that this one did not write again are stale results.
    for (const auto& name : before.own)
        if (std::find(written.begin(), written.end(), name) == written.end()) fs::remove(dir / name, ec);
    syncFolder(dir.string());
    removeOwnAndFolder(tmp, kind);
}

std::vector<fs::path> writeExportFolder(const fs::path& dir, const ExportKind& kind, bool force,
                                        const std::function<std::vector<std::string>(const fs::path& tmp)>& write) {
    checkExportTarget(dir, kind, force);
    std::error_code ec;
    fs::create_directories(dir.parent_path(), ec);  // the temporary goes beside DIR
    if (ec) throw ExportFolderError("cannot create " + dir.parent_path().string() + ": " + ec.message());
    const fs::path tmp = makeExportTemporary(dir, kind);
    std::vector<std::string> files;
    try {
        files = write(tmp);
        commitExport(tmp, dir, kind, files, force);
    } catch (const ExportHeldAside&) {
        throw;  // `tmp` holds the earlier export now: nothing of it may go
    } catch (const std::exception& e) {
        discardExportTemporary(tmp, kind);  // only what this export put there
        throw ExportFolderError("export to " + dir.string() + " failed: " + e.what());
    } catch (...) {
        discardExportTemporary(tmp, kind);
        throw;
    }
    std::vector<fs::path> paths;
    for (const auto& f : files)
        if (f != kExportManifestName) paths.push_back(dir / f);
    paths.push_back(dir / kExportManifestName);
    return paths;
}

}  // namespace planner::files
