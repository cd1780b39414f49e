#pragma once
// Replacing a file so that a crash, a kill or a full disk leaves the old file or the new one,
// never half of one: the bytes go to PATH.tmp-XXXXXX in the same folder (same file system, so
// the rename is atomic), are flushed to disk, renamed over PATH, and the folder is flushed so
// the rename itself survives a power loss. On any failure the temporary is removed and PATH is
// untouched.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "planner/export.h"

namespace planner::files {

// what() names the file, the step and the system's reason, e.g. "out/result.ply: cannot write:
// the disk is full (No space left on device); the previous file is untouched". `error()` is
// the errno of the failed step (ENOSPC, EACCES, ...), for callers that decide on it.
class PLANNER_API FileWriteError : public std::runtime_error {
public:
    FileWriteError(const std::string& what, int error) : std::runtime_error(what), error_(error) {}
    int error() const noexcept { return error_; }

private:
    int error_;
};

struct AtomicWriteOptions {
    // Permissions of the new file (mkstemp makes it 0600; a document is 0644 less the umask).
    unsigned mode = 0644;
    // write(2) as used for the bytes: returns the count written, or -1 with errno set. A seam
    // for tests (a full disk, a crash half-way); empty: ::write.
    std::function<long(int fd, const char* data, std::size_t size)> write;
};

// Throws FileWriteError; PATH is then as it was before the call, unless only the last step, the
// flush of its folder, failed (the new file is then in place, its rename perhaps not yet on disk).
PLANNER_API void writeFileAtomically(const std::string& path, std::string_view bytes, const AtomicWriteOptions& options = {});

// The process's umask, read without changing it (umask(2) would, for every thread at once).
PLANNER_API unsigned processUmask();

// fsync of a file and of a folder (after a rename into it). Throw FileWriteError.
PLANNER_API void syncFile(const std::string& path);
PLANNER_API void syncFolder(const std::string& folder);

// "the disk is full (No space left on device)" for ENOSPC/EDQUOT, else strerror's text.
PLANNER_API std::string describeWriteError(int error);

}  // namespace planner::files
