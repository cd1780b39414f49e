#pragma once
// Why a file is not a shared library this host can load, from its ELF header, or "" when it
// looks like one. dlopen says "No such file or directory" for an ELF file with damaged headers,
// which sends a person looking for a missing file.
#include <string>

namespace planner::host {

std::string whyNotALoadableLibrary(const std::string& path);

}  // namespace planner::host
