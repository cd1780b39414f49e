#include <filesystem>

#include "cli.h"

namespace planner::cli {

std::string executableDir() {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(".") : self.parent_path().string();
}

}  // namespace planner::cli
