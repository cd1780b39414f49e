#pragma once
// PNG files from pixels (zlib's deflate), so that headless tools write pictures without a
// display, VTK's rendering or Qt.
#include <cstdint>
#include <string>
#include <vector>

#include "planner/export.h"

namespace planner::io {

// An 8-bit RGB image: rgb has width x height x 3 bytes, rows top to bottom.
struct RgbImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;
};

// The PNG file's bytes (colour type 2, bit depth 8, no interlace, filter 0 on every row).
// Throws std::invalid_argument for a size that does not match `rgb`, or beyond 16384 pixels a side.
PLANNER_API std::string encodePng(const RgbImage& image);
// encodePng written atomically (planner/files/write_file_atomically.h). Throws files::FileWriteError too.
PLANNER_API void writePng(const std::string& path, const RgbImage& image);

}  // namespace planner::io
