#pragma once
// An export folder that a module replaces whole and that never loses a file the module did not
// write (the user's notes, a signed consent, scans beside the results).
//
// Every export writes DIR/export-manifest.json naming its module and the files it wrote. A later
// export into the same DIR replaces only those files (or, for an export written before
// manifests, the module's names beside a report.json whose "module" is this one). Any other
// entry of DIR is the user's ("foreign"): a folder with foreign entries is refused, and with
// `force` the export still replaces only its own names and leaves everything else untouched.
//
// The files are written into DIR.tmp-XXXXXX beside DIR, which holds a marker naming the writing
// process (pid and start time). Then:
// - no DIR: the temporary is renamed to DIR (the whole export appears at once);
// - a DIR of nothing but this module's files: the two folders are exchanged in one rename
//   (renameat2 RENAME_EXCHANGE) and the old one removed: a reader sees the old export or the new;
// - a DIR with foreign entries (force), or a file system without the exchange: each file is
//   renamed in, the old manifest removed first and the new one written last, so a folder whose
//   replacement stopped half-way has no manifest claiming a whole export.
// Each file is flushed to disk before it is renamed, and the folders after.
//
// Temporaries of a process that no longer runs (kill -9, power loss) are swept at the start of
// the next export, and only when every entry in them is a regular file with one of this
// module's names; a temporary of another module or with anything else in it is left alone.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/export.h"

namespace planner::files {

class PLANNER_API ExportFolderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr const char* kExportManifestName = "export-manifest.json";

// Whose export, and which names it may write.
struct ExportKind {
    std::string module;              // "fat-grafting": in the manifest and the temporary's marker
    std::vector<std::string> files;  // every name an export may write, the manifest not included
};

// ".fat-grafting-export-in-progress": the marker inside a temporary of `kind`.
PLANNER_API std::string temporaryMarkerName(const ExportKind& kind);

struct ExportInspection {
    bool exists = false;
    std::vector<std::string> own;      // entries an earlier export of the kind wrote (may be replaced)
    std::vector<std::string> foreign;  // everything else, sorted
};

// "out", "out/", "./a/../out": the absolute, normal folder. Throws on "" and on "/".
PLANNER_API std::filesystem::path exportFolderPath(const std::string& text);

// What DIR holds. Throws ExportFolderError when DIR exists and is not a folder.
PLANNER_API ExportInspection inspectExportFolder(const std::filesystem::path& dir, const ExportKind& kind);

// Everything that can be checked before any work: DIR is not a file, DIR (or the folder that
// will hold it) can be written, and DIR holds no foreign entries unless `force`. Sweeps stale
// temporaries of DIR first. Creates nothing. Throws ExportFolderError naming the problem.
PLANNER_API ExportInspection checkExportTarget(const std::filesystem::path& dir, const ExportKind& kind, bool force);

// Removes DIR.tmp-XXXXXX folders of `kind` left by processes that are gone; returns their paths.
PLANNER_API std::vector<std::filesystem::path> sweepStaleTemporaries(const std::filesystem::path& dir, const ExportKind& kind);

// The writer's steps, for callers that need them apart (tests; writeExportFolder does all):
// a fresh DIR.tmp-XXXXXX holding this process's marker;
PLANNER_API std::filesystem::path makeExportTemporary(const std::filesystem::path& dir, const ExportKind& kind);
// `files` (names inside `tmp`, in the order they should reach DIR) and the manifest into DIR;
// `tmp` is gone afterwards;
PLANNER_API void commitExport(const std::filesystem::path& tmp, const std::filesystem::path& dir, const ExportKind& kind,
                              const std::vector<std::string>& files, bool force);
// removes `tmp`, and in it only the kind's names and the marker.
PLANNER_API void discardExportTemporary(const std::filesystem::path& tmp, const ExportKind& kind);

// The whole export: check DIR, make the temporary, `write(tmp)` puts the files in it and returns
// their names (each one of kind.files), commit. Any throw leaves DIR as it was (but for a
// replacement stopped half-way by a full disk, see above) and no temporary; it is rethrown as
// ExportFolderError "export to DIR failed: ...". Returns the paths written, the manifest last.
PLANNER_API std::vector<std::filesystem::path> writeExportFolder(
    const std::filesystem::path& dir, const ExportKind& kind, bool force,
    const std::function<std::vector<std::string>(const std::filesystem::path& tmp)>& write);

}  // namespace planner::files
