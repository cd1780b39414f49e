#include "test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace planner::test {

std::string sourceDir() { return PLANNER_SOURCE_DIR; }
std::string binaryDir() { return PLANNER_BINARY_DIR; }

std::optional<std::string> sharedHeadScan() {
    namespace fs = std::filesystem;
    std::vector<fs::path> candidates;
    if (const char* env = std::getenv("PLANNER_SHARED_DIR")) candidates.emplace_back(env);
    candidates.push_back(fs::path(PLANNER_SOURCE_DIR) / ".." / "shared");
    for (const auto& dir : candidates) {
        const fs::path scan = dir / "models" / "lee-perry-smith-head.ply";
        if (fs::exists(scan)) return fs::weakly_canonical(scan).string();
    }
    return std::nullopt;
}

std::string phantomHead() { return std::string(PLANNER_SOURCE_DIR) + "/resources/models/phantom-head.ply"; }

}  // namespace planner::test
