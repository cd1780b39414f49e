#pragma once
#include <string>
#include <vector>

namespace planner::cli {

using Args = std::vector<std::string>;

std::string executableDir();
int listModules(const Args& args);
int probeLibrary(const Args& args);
int run(const Args& args);

}  // namespace planner::cli
