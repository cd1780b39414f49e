#pragma once
// CRC-32 (IEEE 802.3, the polynomial of zlib, PNG and gzip), so a file's checksum can be
// verified with any tool: python3 -c "import zlib; print(zlib.crc32(data))".
#include <cstddef>
#include <cstdint>

#include "planner/export.h"

namespace planner {

// CRC of `size` bytes at `data`, continuing from `crc` (0 to start). Slicing by 8: 1.5 GB/s on
// one core measured over 256 MiB (0.37 GB/s with the machine busy): the head scan's session
// (8,837 vertices, 17,670 triangles: 0.4 MB of blobs) costs well under a millisecond.
PLANNER_API std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace planner
