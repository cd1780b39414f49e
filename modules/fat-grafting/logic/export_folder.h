#pragma once
// Who owns what in an export folder, so that an export never deletes a file it did not write.
//
// Every export writes DIR/export-manifest.json listing the files it wrote. A later export into
// the same DIR replaces only those files (or, for an export written before manifests, the known
// names beside a fat-grafting report.json). Any other entry of DIR is the user's ("foreign"): a
// folder with foreign entries is refused, and with `force` the export still replaces only its
// own known names and leaves everything else untouched.
//
// The files are first written into DIR.tmp-XXXXXX beside DIR, which holds a marker naming the
// writing process; temporaries of a process that no longer runs (kill -9, power loss) are swept
// at the start of the next export, and only when every entry in them is one this module writes.
#include <filesystem>
#include <string>
#include <vector>

namespace planner::fat_grafting::export_folder {

inline constexpr const char* kManifestName = "export-manifest.json";
inline constexpr const char* kTempMarkerName = ".fat-grafting-export-in-progress";

// The names of every file an export of this module writes (the manifest included).
const std::vector<std::string>& knownFiles();

struct Inspection {
    bool exists = false;
    std::vector<std::string> own;      // entries an earlier export wrote (may be replaced)
    std::vector<std::string> foreign;  // everything else, sorted
};

// What DIR holds. Throws ExportError when DIR exists and is not a folder.
Inspection inspect(const std::filesystem::path& dir);

// Everything that can be checked before any work: DIR is not a file, DIR (or the folder that
// will hold it) can be written, and DIR holds no foreign entries unless `force`. Sweeps stale
// temporaries of DIR first. Throws ExportError with a message naming the problem.
Inspection checkTarget(const std::filesystem::path& dir, bool force);

// Removes DIR.tmp-XXXXXX folders left by export processes that are gone; returns their paths.
// A temporary is removed only if every entry in it is a regular file with a name this module
// writes (or the marker); anything else is left alone.
std::vector<std::filesystem::path> sweepStaleTemporaries(const std::filesystem::path& dir);

// A fresh DIR.tmp-XXXXXX (beside DIR) holding the marker of this process.
std::filesystem::path makeTemporary(const std::filesystem::path& dir);

// Moves `files` (names inside `tmp`) into DIR and writes the manifest; `files` in the order
// they should appear (the last one marks a whole export). A missing DIR is created by renaming
// `tmp` (atomic); an existing one gets each file renamed in, then loses the files of the
// earlier export that this one did not write again. `tmp` is gone afterwards.
void commit(const std::filesystem::path& tmp, const std::filesystem::path& dir, const std::vector<std::string>& files,
            bool force);

}  // namespace planner::fat_grafting::export_folder
