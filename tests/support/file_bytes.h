#pragma once
// A file's whole content, as the tests compare files byte for byte.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace planner::test {

// "" when the file cannot be opened.
inline std::string fileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace planner::test
