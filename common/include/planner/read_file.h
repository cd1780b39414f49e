#pragma once
// Reading a whole input file safely: only a regular file, and only up to a size limit checked
// before anything is allocated. A FIFO would block for ever, /dev/zero would fill the memory.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "planner/export.h"

namespace planner {

// what() names the file and the problem, e.g. "m.mrk.json: is a named pipe (FIFO), not a
// regular file". Readers turn it into their own error type.
class FileReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Size limits per kind of input. Far above any real file of the kind, far below the memory a
// runaway read would take.
constexpr std::uint64_t kMaxMarkupsFileBytes = 16ull << 20;  // a markups file is a few kB
constexpr std::uint64_t kMaxScriptFileBytes = 16ull << 20;   // a script of commands
constexpr std::uint64_t kMaxSessionFileBytes = 4ull << 30;   // models as raw doubles
constexpr std::uint64_t kMaxMeshFileBytes = 2ull << 30;      // ~40 M binary STL triangles

// Reads all of `path`, which must be a regular file of at most `maxBytes` bytes; `kind`
// ("markups file", "script", ...) names the limit in the message. Opens with O_NONBLOCK, so a
// FIFO is refused, not waited on. Throws FileReadError.
PLANNER_API std::string readRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& kind);

// The same checks without reading: throws FileReadError unless `path` is a regular file of at
// most `maxBytes` bytes (for files another library opens itself).
PLANNER_API void checkRegularFile(const std::string& path, std::uint64_t maxBytes, const std::string& kind);

}  // namespace planner
