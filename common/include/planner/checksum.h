#pragma once
// CRC-32 (IEEE 802.3, the polynomial of zlib, PNG and gzip), so a file's checksum can be
// verified with any tool: python3 -c "import zlib; print(zlib.crc32(data))".
#include <cstddef>
#include <cstdint>

#include "planner/export.h"

namespace planner {

// CRC of `size` bytes at `data`, continuing from `crc` (0 to start). Slicing by 8 (0.37 GB/s
// measured on a 2-core machine busy with other work, 256 MiB; more when idle).
PLANNER_API std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace planner
