#pragma once
// What a report says about where it came from: the tool's version (CMake's project version)
// and the SHA-256 of each input file, so a result can be traced to the exact scan and markers
// (`sha256sum FILE` gives the same hex).
#include <cstddef>
#include <string>

#include "planner/export.h"

namespace planner::io {

PLANNER_API const char* plannerVersion();

// Lower-case hex SHA-256 (FIPS 180-4) of `size` bytes at `data`.
PLANNER_API std::string sha256Hex(const void* data, std::size_t size);
// Of a file's whole content, read in chunks; "" when the file cannot be read.
PLANNER_API std::string fileSha256Hex(const std::string& path);

}  // namespace planner::io

#include "planner/json.h"

namespace planner::io {

// The report's schema version (docs/REPORT.md): raised when a key changes meaning or goes away.
constexpr int kReportSchemaVersion = 1;

// {path (absolute), sha256} of an input file; with a model's metadata "source" ({path, unit,
// scale, format, frame, sha256}) also {format, unit, scale, frame}, and the sha256 the source
// recorded when the file was read (the file is hashed now only when it recorded none). Null
// when `source` names no path.
PLANNER_API Json describeInputFile(const std::string& path);
PLANNER_API Json describeInputModel(const Json& source);

}  // namespace planner::io
