#pragma once
#include <optional>
#include <string>

namespace planner::test {

// The project's source folder (for resources/ and test fixtures).
std::string sourceDir();
std::string binaryDir();
// ../shared/models/lee-perry-smith-head.ply beside the checkout, or $PLANNER_SHARED_DIR/models/...;
// nullopt where ../shared is absent (tests that need it then skip).
std::optional<std::string> sharedHeadScan();
// The project's own default model (resources/models/phantom-head.ply).
std::string phantomHead();

}  // namespace planner::test
